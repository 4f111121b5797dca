#include "tests/studio/window_test.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QLineEdit>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTableView>
#include <QtTest>
#include <fstream>

#include "app/studio/grid_model.h"
#include "app/studio/grid_page.h"
#include "app/studio/main_window.h"
#include "app/studio/participant_dialog.h"
#include "app/studio/participant_model.h"
#include "app/studio/participants_page.h"
#include "app/studio/recent_files.h"
#include "app/studio/screenshot.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/study_document.h"
#include "app/studio/take_model.h"
#include "app/studio/takes_page.h"
#include "app/studio/timeline.h"
#include "dataset/plan.h"
#include "sim/performer.h"
#include "tests/studio/pixels.h"
#include "tests/studio/study_fixture.h"

namespace pairlab::studio::testing {
namespace {
constexpr int kWaitMs = 20000;

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

QMessageBox* errorBox(QWidget* root) {
  return root->findChild<QMessageBox*>(QStringLiteral("errorBox"));
}

void selectData(QComboBox* box, const QVariant& data) {
  const int index = box->findData(data);
  QVERIFY2(index >= 0, "no such filter entry");
  box->setCurrentIndex(index);
}

int handsIndex(const char* code) {
  const auto all = HandCombination::all();
  return static_cast<int>(std::find(all.begin(), all.end(), HandCombination::from_code(code)) -
                          all.begin());
}
}  // namespace

void WindowTest::init() {
  fixture_ = std::make_unique<FixtureStudy>();
  build_fixture(*fixture_);
  window_ = std::make_unique<MainWindow>();
  window_->resize(1200, 760);
  window_->show();
}

void WindowTest::cleanup() {
  window_.reset();
  fixture_.reset();
}

void WindowTest::openFixture() {
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(fixture_->path.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  QVERIFY(window_->document());
}

void WindowTest::participantsPageShowsTheStudysParticipants() {
  openFixture();
  auto* page = window_->page<ParticipantsPage>("participants");
  QVERIFY(page);
  ParticipantModel* model = page->model();
  QCOMPARE(model->rowCount(), 4);
  QCOMPARE(page->view()->model()->rowCount(), 4);
  QCOMPARE(model->index(0, ParticipantModel::Code).data().toString(), QStringLiteral("P01"));
  QCOMPARE(model->index(0, ParticipantModel::HeightM).data().toString(), QStringLiteral("1.62"));
  QCOMPARE(model->index(1, ParticipantModel::Handedness).data().toString(), QStringLiteral("left"));
  QCOMPARE(model->index(0, ParticipantModel::ConsentDate).data().toString(),
           QStringLiteral("2026-11-02"));
  QCOMPARE(model->index(3, ParticipantModel::ConsentDate).data().toString(),
           QStringLiteral("not recorded"));
  QCOMPARE(model->index(0, ParticipantModel::Note).data().toString(),
           QStringLiteral("first session"));
}

void WindowTest::gridPageShowsCountsPerStatusHandsAndHeight() {
  openFixture();
  auto* page = window_->page<GridPage>("grid");
  QVERIFY(page);
  GridModel* grid = page->gridModel();
  QCOMPARE(grid->rowCount(), 2);
  QCOMPARE(grid->columnCount(), 15);
  QCOMPARE(grid->headerData(0, Qt::Vertical).toString(), QStringLiteral("P01–P02"));
  QCOMPARE(grid->headerData(0, Qt::Horizontal).toString(), QStringLiteral("RR\nhigh"));
  // RR-high accepted (1 take), RR-middle recorded (2), RL-low rejected (1), P03–P04 BB-middle.
  auto cell = [&](int row, int column) { return grid->index(row, column); };
  QCOMPARE(cell(0, 0).data(GridModel::StatusRole).toInt(), int(CellStatus::Accepted));
  QCOMPARE(cell(0, 0).data().toString(), QStringLiteral("1"));
  QCOMPARE(cell(0, 1).data(GridModel::StatusRole).toInt(), int(CellStatus::Recorded));
  QCOMPARE(cell(0, 1).data().toString(), QStringLiteral("2"));
  QCOMPARE(cell(0, 5).data(GridModel::StatusRole).toInt(), int(CellStatus::Rejected));
  QCOMPARE(cell(1, 13).data(GridModel::StatusRole).toInt(), int(CellStatus::Recorded));
  QCOMPARE(cell(0, 2).data(GridModel::StatusRole).toInt(), int(CellStatus::Pending));
  QCOMPARE(cell(0, 0).data(Qt::BackgroundRole).value<QColor>(), statusColor(CellStatus::Accepted));
  QCOMPARE(cell(0, 5).data(Qt::BackgroundRole).value<QColor>(), statusColor(CellStatus::Rejected));

  GridTotalsModel* totals = page->totalsModel();
  QCOMPARE(totals->rowCount(), 5 + 3 + 1);
  auto total = [&](int row, GridTotalsModel::Column column) {
    return totals->index(row, column).data().toInt();
  };
  const int rr = 0, rl = 1, bb = 4, high = 5, middle = 6, low = 7, all = 8;
  QCOMPARE(totals->headerData(rr, Qt::Vertical).toString(), QStringLiteral("RR"));
  QCOMPARE(totals->headerData(middle, Qt::Vertical).toString(), QStringLiteral("middle"));
  QCOMPARE(total(all, GridTotalsModel::Cells), 30);
  QCOMPARE(total(all, GridTotalsModel::Pending), 26);
  QCOMPARE(total(all, GridTotalsModel::Recorded), 2);
  QCOMPARE(total(all, GridTotalsModel::Accepted), 1);
  QCOMPARE(total(all, GridTotalsModel::Rejected), 1);
  QCOMPARE(total(all, GridTotalsModel::Takes), 5);
  QCOMPARE(total(rr, GridTotalsModel::Cells), 6);
  QCOMPARE(total(rr, GridTotalsModel::Accepted), 1);
  QCOMPARE(total(rr, GridTotalsModel::Recorded), 1);
  QCOMPARE(total(rr, GridTotalsModel::Takes), 3);
  QCOMPARE(total(rl, GridTotalsModel::Rejected), 1);
  QCOMPARE(total(bb, GridTotalsModel::Recorded), 1);
  QCOMPARE(total(high, GridTotalsModel::Cells), 10);
  QCOMPARE(total(high, GridTotalsModel::Takes), 1);
  QCOMPARE(total(middle, GridTotalsModel::Recorded), 2);
  QCOMPARE(total(middle, GridTotalsModel::Takes), 3);
  QCOMPARE(total(low, GridTotalsModel::Rejected), 1);
  QCOMPARE(total(low, GridTotalsModel::Pending), 9);
}

void WindowTest::gridPageShowsAPlanWrittenByTheDatasetPlanner() {
  const std::filesystem::path path = fixture_->path.parent_path() / "planned.pairlab";
  {
    Study study = Study::create(path, {});
    std::vector<Id> ids;
    for (int i = 0; i < 5; ++i) {
      Participant p;
      p.code = "S" + std::to_string(i + 1);
      ids.push_back(study.add_participant(p));
    }
    PlanRule rule;
    rule.participants = 5;
    rule.pairing = PairingRule::Ring;
    rule.repetitions = 2;
    rule.total = 100;  // fewer than 5 x 15 x 2: the planner balances the first 100
    write_plan(study, ids, rule);
  }
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(path.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  auto* page = window_->page<GridPage>("grid");
  QCOMPARE(page->gridModel()->rowCount(), 5);  // ring: S1–S2 ... S5–S1
  QCOMPARE(page->gridModel()->headerData(4, Qt::Vertical).toString(), QStringLiteral("S5–S1"));
  GridTotalsModel* totals = page->totalsModel();
  QCOMPARE(totals->index(8, GridTotalsModel::Cells).data().toInt(), 100);
  QCOMPARE(totals->index(8, GridTotalsModel::Pending).data().toInt(), 100);
  QCOMPARE(totals->index(8, GridTotalsModel::Takes).data().toInt(), 0);
  int by_hands = 0;
  for (int row = 0; row < 5; ++row) {
    const int cells = totals->index(row, GridTotalsModel::Cells).data().toInt();
    QCOMPARE(cells, 20);  // balanced over the hand combinations
    by_hands += cells;
  }
  QCOMPARE(by_hands, 100);
}

void WindowTest::paperPlanWithSimulatedTakesShowsItsNumbers() {
  // The demo study's shape: the paper's 22 participants and 636-cell plan, with the first 15
  // cells (one per condition, the planner balances every prefix) recorded by the simulator.
  const std::filesystem::path path = fixture_->path.parent_path() / "paper.pairlab";
  constexpr int kRecorded = 15;
  {
    Study study = Study::create(path, {});
    std::vector<Id> ids;
    for (int i = 0; i < 22; ++i) {
      Participant p;
      p.code = (i < 9 ? "P0" : "P") + std::to_string(i + 1);
      p.height_m = 1.55 + 0.017 * i;
      ids.push_back(study.add_participant(p));
    }
    write_plan(study, ids, PlanRule{});
    const auto cells = study.plan_cells();
    for (int i = 0; i < kRecorded; ++i) {
      const PlanCell& cell = cells[i];
      const Pairing pairing = study.pairing(cell.pairing_id);
      const Condition condition = study.condition(cell.condition_id);
      const Participant a = study.participant(pairing.participant_a);
      const Participant b = study.participant(pairing.participant_b);
      const auto simulated =
          sim::simulate_cell(a, b, condition.hands, condition.height, cell.repetition, 1);
      Take take;
      take.key = "sim-" + std::to_string(i);
      take.plan_cell_id = cell.id;
      take.participant_a = a.id;
      take.participant_b = b.id;
      take.hands = condition.hands;
      take.height = condition.height;
      const Id id = study.add_take(take, simulated.frames);
      Annotation truth = sim::truth_annotation(simulated);
      truth.take_id = id;
      study.add_annotation(truth, true);
      study.set_cell_status(cell.id, CellStatus::Recorded);
    }
  }
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(path.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  QCOMPARE(window_->page<ParticipantsPage>("participants")->model()->rowCount(), 22);
  auto* grid = window_->page<GridPage>("grid");
  QCOMPARE(grid->gridModel()->rowCount(), 22);
  QCOMPARE(grid->gridModel()->columnCount(), 15);
  GridTotalsModel* totals = grid->totalsModel();
  QCOMPARE(totals->index(8, GridTotalsModel::Cells).data().toInt(), 636);
  QCOMPARE(totals->index(8, GridTotalsModel::Recorded).data().toInt(), kRecorded);
  QCOMPARE(totals->index(8, GridTotalsModel::Pending).data().toInt(), 636 - kRecorded);
  for (int row = 0; row < 5; ++row)  // 3 recorded cells per hand combination
    QCOMPARE(totals->index(row, GridTotalsModel::Recorded).data().toInt(), 3);
  for (int row = 5; row < 8; ++row)  // 5 per height
    QCOMPARE(totals->index(row, GridTotalsModel::Takes).data().toInt(), 5);
  auto* takes = window_->page<TakesPage>("takes");
  QCOMPARE(takes->filterModel()->rowCount(), kRecorded);
  QTRY_VERIFY_WITH_TIMEOUT(takes->shownTakeId() != 0 && !takes->loading(), kWaitMs);
  QCOMPARE(takes->timeline()->markers().size(), std::size_t{1});  // the simulator's contact
  const QImage image = takes->skeletonView()->render({640, 480});
  using V = SkeletonView;
  QVERIFY(pixels_of(image, V::color(V::Set::Primary, V::Person::A)) > 40);
  QVERIFY(pixels_of(image, V::color(V::Set::Primary, V::Person::B)) > 40);
}

void WindowTest::takesPageListsTakesAndFilters() {
  openFixture();
  auto* page = window_->page<TakesPage>("takes");
  QVERIFY(page);
  QCOMPARE(page->takeModel()->rowCount(), 5);
  QCOMPARE(page->tableView()->model()->rowCount(), 5);
  selectData(page->handsFilter(), handsIndex("RR"));
  QCOMPARE(page->filterModel()->rowCount(), 3);
  selectData(page->heightFilter(), int(Height::Middle));
  QCOMPARE(page->filterModel()->rowCount(), 2);
  page->handsFilter()->setCurrentIndex(0);
  QCOMPARE(page->filterModel()->rowCount(), 3);  // RR-middle x2, BB-middle
  page->heightFilter()->setCurrentIndex(0);
  selectData(page->participantFilter(), QVariant::fromValue(fixture_->p03));
  QCOMPARE(page->filterModel()->rowCount(), 1);
  page->participantFilter()->setCurrentIndex(0);
  selectData(page->sourceFilter(), int(TakeSource::Import));
  QCOMPARE(page->filterModel()->rowCount(), 1);
  QCOMPARE(page->filterModel()->index(0, 0).data(TakeModel::TakeIdRole).toLongLong(),
           fixture_->import_take);
  selectData(page->statusFilter(), int(TakeStatus::Interrupted));
  QCOMPARE(page->filterModel()->rowCount(), 0);
}

void WindowTest::takesPageViewerDrawsBothPersonsOfTheSelectedTake() {
  openFixture();
  window_->showPage("takes");
  auto* page = window_->page<TakesPage>("takes");
  QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() != 0 && !page->loading(), kWaitMs);
  QCOMPARE(int(page->frames().size()), kFramesPerTake);
  QCOMPARE(page->timeline()->frameCount(), kFramesPerTake);
  const QImage image = page->skeletonView()->render({640, 480});
  using V = SkeletonView;
  QVERIFY(pixels_of(image, V::color(V::Set::Primary, V::Person::A)) > 40);
  QVERIFY(pixels_of(image, V::color(V::Set::Primary, V::Person::B)) > 40);
  // The on-screen widget paints the same way.
  const QImage on_screen = page->skeletonView()->grab().toImage();
  QVERIFY(pixels_of(on_screen, V::color(V::Set::Primary, V::Person::A)) > 40);

  // Another take, chosen in the table, is loaded in its place.
  QSignalSpy shown(page, &TakesPage::takeShown);
  QVERIFY(page->selectTake(fixture_->import_take));
  QTRY_COMPARE_WITH_TIMEOUT(page->shownTakeId(), fixture_->import_take, kWaitMs);
  QVERIFY(shown.count() >= 1);
}

void WindowTest::steppingTheTimelineChangesFrameAndPicture() {
  openFixture();
  window_->showPage("takes");
  auto* page = window_->page<TakesPage>("takes");
  QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() != 0 && !page->loading(), kWaitMs);
  Timeline* timeline = page->timeline();
  QCOMPARE(timeline->frame(), 0);
  const QImage first = page->skeletonView()->render({640, 480});
  timeline->step(Timeline::kBigStep);
  QCOMPARE(timeline->frame(), 10);
  QVERIFY(timeline->frameText().startsWith("frame 10 / 39"));
  const QImage tenth = page->skeletonView()->render({640, 480});
  QVERIFY(first != tenth);  // the right hands moved towards each other
  // Keys reach the timeline from the page too (e.g. while the viewer has focus).
  QTest::keyClick(page->skeletonView(), Qt::Key_Right);
  QCOMPARE(timeline->frame(), 11);
  QTest::keyClick(page->skeletonView(), Qt::Key_Left, Qt::ShiftModifier);
  QCOMPARE(timeline->frame(), 1);
  timeline->step(-1);
  QCOMPARE(page->skeletonView()->render({640, 480}), first);
}

void WindowTest::contactAnnotationAppearsAsTimelineMarker() {
  openFixture();
  auto* page = window_->page<TakesPage>("takes");
  QVERIFY(page->selectTake(fixture_->first_take));
  QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() == fixture_->first_take && !page->loading(),
                           kWaitMs);
  const auto& markers = page->timeline()->markers();
  QCOMPARE(markers.size(), std::size_t{1});
  QCOMPARE(markers[0].frame, kContactFrame);
  QVERIFY(markers[0].label.contains("simulator"));
}

void WindowTest::duplicateParticipantCodeIsRefusedAndFileUnchanged() {
  openFixture();
  auto* page = window_->page<ParticipantsPage>("participants");
  ParticipantDialog* dialog = page->openAddDialog();
  QVERIFY(dialog);
  QCOMPARE(dialog->codeEdit()->text(), QStringLiteral("P05"));  // next free code suggested
  dialog->codeEdit()->setText("p02");
  dialog->heightEdit()->setValue(1.71);
  dialog->accept();  // what OK does
  QVERIFY(dialog->isVisible());
  QVERIFY(dialog->problemText().contains("already used"));
  QCOMPARE(page->model()->rowCount(), 4);
  dialog->reject();
  window_->closeStudy();
  const Study study = Study::open(fixture_->path);
  QCOMPARE(study.participants().size(), std::size_t{4});
  QVERIFY(!study.find_participant("p02"));
}

void WindowTest::codeAddedElsewhereMeanwhileShowsErrorDialog() {
  openFixture();
  {
    // Another program (the CLI, a second studio) adds P05 while this window is open.
    Study other = Study::open(fixture_->path);
    Participant p;
    p.code = "P05";
    other.add_participant(p);
  }
  auto* page = window_->page<ParticipantsPage>("participants");
  QCOMPARE(page->model()->rowCount(), 4);  // not yet seen
  Participant same;
  same.code = "P05";
  same.height_m = 1.90;
  QVERIFY(!page->store(same));
  QMessageBox* box = errorBox(window_.get());
  QVERIFY(box);
  QVERIFY(box->isVisible());
  QVERIFY2(box->text().contains("P05"), qPrintable(box->text()));
  box->accept();
  QCOMPARE(page->model()->rowCount(), 5);  // now showing what the file holds
  const Study study = Study::open(fixture_->path);
  QCOMPARE(study.participants().size(), std::size_t{5});
  QCOMPARE(study.find_participant("P05")->height_m, 1.70);  // the other program's, untouched
}

void WindowTest::newParticipantIsWrittenToTheFile() {
  openFixture();
  auto* page = window_->page<ParticipantsPage>("participants");
  ParticipantDialog* dialog = page->openAddDialog();
  dialog->codeEdit()->setText("P09");
  dialog->heightEdit()->setValue(1.83);
  dialog->noteEdit()->setText("added in the studio");
  dialog->consentRecordedEdit()->setChecked(true);
  dialog->consentDateEdit()->setDate(QDate(2026, 12, 13));
  dialog->accept();
  QCOMPARE(page->model()->rowCount(), 5);
  const Study study = Study::open(fixture_->path);
  const auto stored = study.find_participant("P09");
  QVERIFY(stored);
  QCOMPARE(stored->height_m, 1.83);
  QCOMPARE(QString::fromStdString(stored->note), QStringLiteral("added in the studio"));
  QCOMPARE(QString::fromStdString(stored->consent_date), QStringLiteral("2026-12-13"));

  // Editing keeps the row and changes the file.
  const int row = page->model()->rowOf(stored->id);
  ParticipantDialog* edit = page->openEditDialog(row);
  edit->heightEdit()->setValue(1.84);
  edit->accept();
  QCOMPARE(Study::open(fixture_->path).find_participant("P09")->height_m, 1.84);
  QCOMPARE(page->model()->rowCount(), 5);
}

void WindowTest::openingATextFileShowsErrorAndLeavesItAlone() {
  const std::filesystem::path text = fixture_->path.parent_path() / "notes.pairlab";
  {
    std::ofstream out(text);
    out << "this is not a study\n";
  }
  const std::string before = file_bytes(text);
  QSignalSpy failed(window_.get(), &MainWindow::studyFailed);
  window_->openStudy(QString::fromStdString(text.string()));
  QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, kWaitMs);
  QVERIFY(!window_->document());
  QMessageBox* box = errorBox(window_.get());
  QVERIFY(box);
  QVERIFY(box->text().contains("notes.pairlab"));
  box->accept();
  QCOMPARE(file_bytes(text), before);
  QVERIFY(!std::filesystem::exists(text.string() + "-wal"));
  // The window still works.
  openFixture();
}

void WindowTest::openedStudyIsRemembered() {
  RecentFiles::clear();
  openFixture();
  const QStringList recent = RecentFiles::list();
  QCOMPARE(recent.size(), 1);
  QCOMPARE(recent.first(), QString::fromStdString(fixture_->path.string()));
}

void WindowTest::newStudyCreatesAnEmptyStudyFile() {
  const std::filesystem::path path = fixture_->path.parent_path() / "fresh.pairlab";
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->newStudy(QString::fromStdString(path.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  QVERIFY(std::filesystem::exists(path));
  QCOMPARE(window_->document()->snapshot().conditions.size(), std::size_t{15});
  QCOMPARE(window_->page<ParticipantsPage>("participants")->model()->rowCount(), 0);
  QCOMPARE(window_->page<GridPage>("grid")->gridModel()->columnCount(), 15);
  // A second "new" on the same path is refused: the existing file is kept.
  window_->closeStudy();
  QSignalSpy failed(window_.get(), &MainWindow::studyFailed);
  window_->newStudy(QString::fromStdString(path.string()));
  QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, kWaitMs);
  QVERIFY(errorBox(window_.get()));
}

void WindowTest::screenshotWritesThePngOfTheTakesPage() {
  window_.reset();
  MainWindow window;
  ScreenshotOptions options;
  options.output = QString::fromStdString((fixture_->path.parent_path() / "shot.png").string());
  options.study = QString::fromStdString(fixture_->path.string());
  options.size = QSize(1100, 700);
  QCOMPARE(takeScreenshot(window, options), QString());
  QCOMPARE(window.currentPageId(), QStringLiteral("takes"));
  auto* page = window.page<TakesPage>("takes");
  QCOMPARE(page->timeline()->frame(), kContactFrame);  // the contact marker of the first take
  QImage image(options.output);
  QVERIFY(!image.isNull());
  QCOMPARE(image.size(), QSize(1100, 700));
  using V = SkeletonView;
  QVERIFY(pixels_of(image, V::color(V::Set::Primary, V::Person::A)) > 40);

  options.page = "nowhere";
  QVERIFY(takeScreenshot(window, options).contains("nowhere"));
}

}  // namespace pairlab::studio::testing
