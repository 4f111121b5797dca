#include "tests/studio/plan_test.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTimer>
#include <QtTest>
#include <fstream>

#include "app/studio/grid_model.h"
#include "app/studio/grid_page.h"
#include "app/studio/participant_model.h"
#include "app/studio/participants_page.h"
#include "app/studio/study_document.h"
#include "dataset/plan.h"
#include "tests/studio/modal.h"

namespace pairlab::studio::testing {
namespace {
constexpr int kWaitMs = 20000;

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A study with `people` participants P01, P02, ..., a ring plan of `repetitions`, and one
// complete take in the plan cell `cell_index` (plan order).
std::filesystem::path make_study(const QTemporaryDir& dir, int people, int repetitions,
                                 std::size_t cell_index) {
  const std::filesystem::path path = dir.filePath(QStringLiteral("s.pairlab")).toStdString();
  Study study = Study::create(path, {});
  for (int i = 1; i <= people; ++i) {
    Participant p;
    p.code = "P0" + std::to_string(i);
    study.add_participant(p);
  }
  write_study_plan(study, PairingRule::Ring, repetitions);
  const PlanCell cell = study.plan_cells().at(cell_index);
  const Pairing pairing = study.pairing(cell.pairing_id);
  Take take;
  take.key = "recorded-" + std::to_string(cell.id);
  take.plan_cell_id = cell.id;
  take.participant_a = pairing.participant_a;
  take.participant_b = pairing.participant_b;
  std::vector<Frame> frames(2);
  for (int i = 0; i < 2; ++i) {
    frames[i].index = i;
    frames[i].a = Pose(25);
    frames[i].b = Pose(25);
  }
  study.add_take(take, frames);
  return path;
}

// The question box Delete… asks (not the error box that may follow).
bool isQuestion(QWidget* w) {
  return qobject_cast<QMessageBox*>(w) && w->objectName() != QStringLiteral("errorBox");
}

void answerYes(QWidget* w) {
  qobject_cast<QMessageBox*>(w)->button(QMessageBox::Yes)->click();
}

int rowOf(ParticipantsPage* page, const QString& code) {
  for (int row = 0; row < page->model()->rowCount(); ++row) {
    if (page->model()->index(row, ParticipantModel::Code).data().toString() == code) return row;
  }
  return -1;
}
}  // namespace

void PlanTest::init() {
  dir_ = std::make_unique<QTemporaryDir>();
  window_ = std::make_unique<MainWindow>();
  window_->resize(1200, 760);
  window_->show();
}

void PlanTest::cleanup() {
  window_.reset();
  dir_.reset();
}

void PlanTest::open(const std::filesystem::path& path) {
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(path.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  QVERIFY(window_->document());
}

void PlanTest::extendPlanAddsTheNewcomersPairingsAndKeepsTheRecordedCells() {
  const auto path = make_study(*dir_, 2, 1, 0);
  std::vector<PlanCell> before;
  {
    Study study = Study::open(path);
    Participant p;
    p.code = "P03";  // joins in week two
    study.add_participant(p);
    before = study.plan_cells();
  }
  open(path);
  auto* people = window_->page<ParticipantsPage>(QStringLiteral("participants"));
  auto* grid = window_->page<GridPage>(QStringLiteral("grid"));
  QVERIFY(window_->showPage(QStringLiteral("grid")));
  QCOMPARE(grid->planButton()->text(), QStringLiteral("Extend plan…"));
  QVERIFY(grid->planButton()->isVisible() && grid->planButton()->isEnabled());
  auto* hint = grid->findChild<QLabel*>(QStringLiteral("gridHint"));
  QVERIFY2(hint->isVisible() && hint->text().contains(QStringLiteral("Not in the plan yet: P03")),
           qPrintable(hint->text()));

  QVERIFY(window_->showPage(QStringLiteral("participants")));
  QCOMPARE(people->planButton()->text(), QStringLiteral("Extend plan…"));
  QVERIFY(people->planButton()->isVisible());
  QString title, joining, preview;
  whenDialog(QStringLiteral("planDialog"), [&](QDialog* d) {
    title = d->windowTitle();
    joining = d->findChild<QLabel*>(QStringLiteral("joining"))->text();
    preview = d->findChild<QLabel*>(QStringLiteral("preview"))->text();
  });
  QTest::mouseClick(people->planButton(), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(!title.isEmpty(), kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(!window_->busy(), kWaitMs);
  QCOMPARE(title, QStringLiteral("Extend plan"));
  QCOMPARE(joining, QStringLiteral("P03"));
  QVERIFY2(preview.contains(QStringLiteral("P03 joins with 2 new pairings (ring), 30 cells "
                                           "appended at positions 30-59")),
           qPrintable(preview));

  // The grid shows the new pairings, and the file holds the old cells as they were.
  QTRY_COMPARE_WITH_TIMEOUT(grid->gridModel()->rowCount(), 4, kWaitMs);
  QCOMPARE(grid->gridModel()->headerData(2, Qt::Vertical).toString(), QStringLiteral("P02–P03"));
  QCOMPARE(grid->gridModel()->headerData(3, Qt::Vertical).toString(), QStringLiteral("P03–P01"));
  QVERIFY(!hint->isVisible());
  const Study study = Study::open(path, StudyAccess::ReadOnly);
  const auto after = study.plan_cells();
  QCOMPARE(after.size(), std::size_t{60});
  for (std::size_t i = 0; i < before.size(); ++i) {
    QCOMPARE(after[i].id, before[i].id);
    QCOMPARE(after[i].position, before[i].position);
    QCOMPARE(after[i].status, before[i].status);
  }
  QCOMPARE(after[0].status, CellStatus::Recorded);
  QCOMPARE(*study.takes()[0].plan_cell_id, before[0].id);
}

void PlanTest::replanThatWouldRemoveACellWithATakeIsRefusedInTheDialog() {
  // Two repetitions planned; the take is in a repetition-2 cell (position 30).
  const auto path = make_study(*dir_, 2, 2, 30);
  open(path);
  auto* grid = window_->page<GridPage>(QStringLiteral("grid"));
  QVERIFY(window_->showPage(QStringLiteral("grid")));
  const std::string bytes = file_bytes(path);

  // Down to one repetition: the dialog says which cell has a take and offers no OK.
  QString preview;
  bool ok_enabled = true;
  QString change;
  // Answered once: the matcher lets go after the answer, so it cannot answer the next dialog.
  bool answered = false;
  whenModal(
      [&](QWidget* w) { return !answered && w->objectName() == QStringLiteral("planDialog"); },
      [&](QWidget* w) {
        answered = true;
        auto* d = qobject_cast<QDialog*>(w);
        change = d->findChild<QComboBox*>(QStringLiteral("change"))->currentData().toString();
        d->findChild<QSpinBox*>(QStringLiteral("repetitions"))->setValue(1);
        preview = d->findChild<QLabel*>(QStringLiteral("preview"))->text();
        ok_enabled = d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->isEnabled();
        d->reject();
      });
  QTest::mouseClick(grid->planButton(), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(!preview.isEmpty(), kWaitMs);
  QCOMPARE(change, QStringLiteral("replan"));  // nobody outside the plan
  QVERIFY2(preview.contains(QStringLiteral("1 cell it would remove has takes")) &&
               preview.contains(QStringLiteral("take recorded-")),
           qPrintable(preview));
  QVERIFY(!ok_enabled);
  QTRY_VERIFY_WITH_TIMEOUT(!window_->busy(), kWaitMs);
  QCOMPARE(file_bytes(path), bytes);

  // Up to three: appended, the take's cell untouched.
  whenDialog(QStringLiteral("planDialog"), [](QDialog* d) {
    d->findChild<QSpinBox*>(QStringLiteral("repetitions"))->setValue(3);
  });
  QTest::mouseClick(grid->planButton(), Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(window_->document()->snapshot().cells.size(), std::size_t{90}, kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(!window_->busy(), kWaitMs);
  const Study study = Study::open(path, StudyAccess::ReadOnly);
  QCOMPARE(study.plan_cells().size(), std::size_t{90});
  QCOMPARE(study.plan_cell(*study.takes()[0].plan_cell_id).position, 30);
}

void PlanTest::participantsPageDeletesAnUnusedParticipantAndRefusesOneWithTakes() {
  const auto path = make_study(*dir_, 3, 1, 0);  // the take: P01–P02
  open(path);
  auto* people = window_->page<ParticipantsPage>(QStringLiteral("participants"));
  auto* grid = window_->page<GridPage>(QStringLiteral("grid"));
  QVERIFY(window_->showPage(QStringLiteral("participants")));
  QCOMPARE(grid->gridModel()->rowCount(), 3);
  const std::string bytes = file_bytes(path);

  // P02 has a take: asked, then refused naming it; nothing changes.
  people->view()->selectRow(rowOf(people, QStringLiteral("P02")));
  QString question;
  // Withdrawn once the refusal is shown: left armed it took the next question (P03's) and then
  // nobody answered a later test's question (a hang in DraftsTest).
  QPointer<QTimer> asked = whenModal(isQuestion, [&](QWidget* w) {
    question = qobject_cast<QMessageBox*>(w)->text();
    answerYes(w);
  });
  QTest::mouseClick(people->deleteButton(), Qt::LeftButton);
  QMessageBox* error = nullptr;
  QTRY_VERIFY_WITH_TIMEOUT(
      (error = window_->findChild<QMessageBox*>(QStringLiteral("errorBox"))) != nullptr, kWaitMs);
  QCOMPARE(question, QStringLiteral("Delete participant P02 and their 30 plan cells?"));
  QVERIFY2(error->text().contains(QStringLiteral("participant P02 cannot be deleted: 1 take names "
                                                 "them (recorded-")),
           qPrintable(error->text()));
  delete asked.data();
  error->close();
  QTRY_VERIFY_WITH_TIMEOUT(window_->findChild<QMessageBox*>(QStringLiteral("errorBox")) == nullptr,
                           kWaitMs);
  QCOMPARE(people->model()->rowCount(), 3);
  QCOMPARE(file_bytes(path), bytes);

  // P03 has none: deleted with their two pairings' cells, on the page and the Grid.
  windowManagerReactivates(window_.get());
  people->view()->selectRow(rowOf(people, QStringLiteral("P03")));
  whenModal(isQuestion, answerYes);
  QTest::mouseClick(people->deleteButton(), Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(people->model()->rowCount(), 2, kWaitMs);
  QCOMPARE(rowOf(people, QStringLiteral("P03")), -1);
  QTRY_COMPARE_WITH_TIMEOUT(grid->gridModel()->rowCount(), 1, kWaitMs);
  const Study study = Study::open(path, StudyAccess::ReadOnly);
  QVERIFY(!study.find_participant("P03"));
  QCOMPARE(study.plan_cells().size(), std::size_t{15});
  QCOMPARE(study.takes().size(), std::size_t{1});
}

void PlanTest::participantButtonsStayPutWhenThePlanButtonComesAndChanges() {
  const std::filesystem::path path = dir_->filePath(QStringLiteral("one.pairlab")).toStdString();
  {
    Study study = Study::create(path, {});
    Participant p;
    p.code = "P01";
    study.add_participant(p);
  }
  open(path);
  auto* people = window_->page<ParticipantsPage>(QStringLiteral("participants"));
  QVERIFY(window_->showPage(QStringLiteral("participants")));
  auto places = [&] {
    QList<QPoint> at;
    for (QWidget* b : std::initializer_list<QWidget*>{people->addButton(), people->deleteButton()})
      at << b->mapTo(window_.get(), QPoint(0, 0));
    return at;
  };
  QTRY_VERIFY_WITH_TIMEOUT(people->addButton()->isVisible(), kWaitMs);
  QVERIFY(!people->planButton()->isVisible());
  const QList<QPoint> before = places();
  const auto everything = StudyWatcher::Participants | StudyWatcher::Plan | StudyWatcher::Takes;
  {
    Study study = Study::open(path);  // a second participant: Make plan… appears
    Participant p;
    p.code = "P02";
    study.add_participant(p);
  }
  window_->reloadStudy(everything);
  QTRY_VERIFY_WITH_TIMEOUT(people->planButton()->isVisible(), kWaitMs);
  QCoreApplication::processEvents();
  QCOMPARE(places(), before);
  {
    Study study = Study::open(path);  // the plan made elsewhere: the button says Extend plan…
    write_study_plan(study, PairingRule::Ring, 1);
  }
  window_->reloadStudy(everything);
  QTRY_COMPARE_WITH_TIMEOUT(people->planButton()->text(), QStringLiteral("Extend plan…"), kWaitMs);
  QCoreApplication::processEvents();
  QCOMPARE(places(), before);
}

}  // namespace pairlab::studio::testing
