#include "tests/studio/workflow_test.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableView>
#include <QTableWidget>
#include <QTimer>
#include <QtTest>
#include <filesystem>
#include <functional>
#include <map>

#include "annotate/cleaning.h"
#include "app/studio/background_task.h"
#include "app/studio/clips_page.h"
#include "app/studio/grid_model.h"
#include "app/studio/grid_page.h"
#include "app/studio/pages.h"
#include "app/studio/shortcuts.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/study_actions.h"
#include "app/studio/study_document.h"
#include "app/studio/study_settings.h"
#include "app/studio/take_model.h"
#include "app/studio/takes_page.h"
#include "app/studio/timeline.h"
#include "dataset/study.h"
#include "tests/studio/modal.h"

namespace pairlab::studio::testing {
namespace {

constexpr int kWaitMs = 20000;

QAction* action(MainWindow& window, const char* name) {
  return window.findChild<QAction*>(QString::fromLatin1(name));
}

int suggestions(const std::filesystem::path& path) {
  const Study study = Study::open(path);
  int n = 0;
  for (const Take& t : study.takes())
    n += study.current_annotation(t.id, kSuggestionAnnotator) ? 1 : 0;
  return n;
}

ClipsPage* clipsShowing(MainWindow& window) {
  auto* page = window.page<ClipsPage>(QStringLiteral("clips"));
  window.showPage(QStringLiteral("clips"));
  if (!QTest::qWaitFor([&] { return page->shownTakeId() != 0 && !page->loading(); }, kWaitMs))
    return nullptr;
  return page;
}

bool columnVisible(QTableView* table, int column) {
  const int x = table->columnViewportPosition(column);
  return x >= 0 && x + table->columnWidth(column) <= table->viewport()->width() &&
         !table->isColumnHidden(column);
}

}  // namespace

void WorkflowTest::init() {
  fixture_ = std::make_unique<FixtureStudy>();
  build_fixture(*fixture_);
  ClipsPage::setRememberedAnnotator(QStringLiteral("tester"));
  window_ = std::make_unique<MainWindow>();
  window_->resize(1280, 800);
  window_->show();
  window_->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(window_.get()));
}

void WorkflowTest::cleanup() {
  window_.reset();
  fixture_.reset();
}

void WorkflowTest::openFixture() {
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(fixture_->path.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(!window_->document()->reviewsLoading(), kWaitMs);
}

void WorkflowTest::cancelledSuggestionsKeepWhatIsDoneAndSayCancelled() {
  openFixture();
  const int takes = static_cast<int>(window_->document()->snapshot().takes.size());
  QSignalSpy cancelled(window_->actions(), &StudyActions::cancelled);
  QSignalSpy done(window_->actions(), &StudyActions::done);
  QVERIFY(window_->actions()->suggestAll());
  window_->actions()->cancel();
  QTRY_VERIFY_WITH_TIMEOUT(!window_->busy(), kWaitMs);
  QCOMPARE(cancelled.count(), 1);
  QCOMPARE(done.count(), 0);
  QVERIFY(suggestions(fixture_->path) < takes);
  // And the same again, not cancelled, does them all.
  QVERIFY(window_->actions()->suggestAll());
  QTRY_VERIFY_WITH_TIMEOUT(!window_->busy(), kWaitMs);
  QCOMPARE(suggestions(fixture_->path), 5);  // the fixture's five complete takes
}

void WorkflowTest::cleanEveryTakeAddsTheStepToEveryRecipeAndKeepsTheFrames() {
  openFixture();
  std::map<Id, std::size_t> recorded;  // frames of every take with frames
  {
    const Study study = Study::open(fixture_->path);
    for (const Take& t : study.takes())
      if (const auto n = study.frames(t.id).size(); n > 0) recorded[t.id] = n;
  }
  QVERIFY(recorded.size() >= 2);
  // Without an annotator's name nothing is written.
  QVERIFY(!window_->actions()->cleanEveryTake(annotate::fill_gaps_step(200), QString()));
  QVERIFY(window_->findChild<QMessageBox*>(QStringLiteral("errorBox")));
  QSignalSpy done(window_->actions(), &StudyActions::done);
  // Study > Clean every take…: fill the gaps up to 200 frames, then smooth over 15.
  whenDialog(QStringLiteral("cleanEveryTakeDialog"), [](QDialog* d) {
    d->findChild<QComboBox*>(QStringLiteral("operation"))->setCurrentIndex(0);
    d->findChild<QSpinBox*>(QStringLiteral("maxGap"))->setValue(200);
    d->findChild<QLineEdit*>(QStringLiteral("annotator"))->setText(QStringLiteral("ana"));
  });
  action(*window_, "cleanEveryTakeAction")->trigger();
  QTRY_VERIFY_WITH_TIMEOUT(!window_->busy(), kWaitMs);
  whenDialog(QStringLiteral("cleanEveryTakeDialog"), [](QDialog* d) {
    auto* operation = d->findChild<QComboBox*>(QStringLiteral("operation"));
    operation->setCurrentIndex(operation->findData(QStringLiteral("smooth")));
    QVERIFY(!d->findChild<QSpinBox*>(QStringLiteral("maxGap"))->isEnabled());
    d->findChild<QSpinBox*>(QStringLiteral("window"))->setValue(15);
    d->findChild<QLineEdit*>(QStringLiteral("annotator"))->setText(QStringLiteral("ana"));
  });
  action(*window_, "cleanEveryTakeAction")->trigger();
  QTRY_VERIFY_WITH_TIMEOUT(!window_->busy(), kWaitMs);
  QCOMPARE(done.count(), 2);
  QVERIFY2(done.at(0).at(0).toString().contains(
               QStringLiteral("added to %1 takes").arg(recorded.size())),
           qPrintable(done.at(0).at(0).toString()));

  const Study study = Study::open(fixture_->path);
  for (const auto& [take, frames] : recorded) {
    const std::vector<CleaningStep> steps = study.cleaning_steps(take);
    QCOMPARE(steps.size(), std::size_t{2});
    QCOMPARE(steps[0].operation, std::string("fill-gaps"));
    QVERIFY2(steps[0].parameters.find("200") != std::string::npos, steps[0].parameters.c_str());
    QCOMPARE(steps[1].operation, std::string("smooth"));
    QVERIFY2(steps[1].parameters.find("15") != std::string::npos, steps[1].parameters.c_str());
    QCOMPARE(steps[1].annotator, std::string("ana"));
    QCOMPARE(study.frames(take).size(), frames);  // the recorded frames never change
  }
}

void WorkflowTest::exportAndImportRunFromTheFileMenu() {
  openFixture();
  const std::filesystem::path out = fixture_->path.parent_path() / "export-csv";
  whenDialog(QStringLiteral("exportDialog"), [&](QDialog* d) {
    d->findChild<QLineEdit*>(QStringLiteral("path"))->setText(QString::fromStdString(out.string()));
  });
  action(*window_, "exportAction")->trigger();
  QTRY_VERIFY_WITH_TIMEOUT(!window_->busy(), kWaitMs);
  QVERIFY(std::filesystem::exists(out / "takes.csv"));
  // Another format into the same folder is refused before anything is written.
  ExportRequest again;
  again.format = QStringLiteral("bvh");
  again.folder = QString::fromStdString(out.string());
  QVERIFY(!window_->actions()->exportTo(again));
  QVERIFY(window_->findChild<QMessageBox*>(QStringLiteral("errorBox")));
  ExportRequest bvh = again;
  bvh.folder = QString::fromStdString((out.parent_path() / "export-bvh").string());
  QVERIFY(window_->actions()->exportTo(bvh));
  QTRY_VERIFY_WITH_TIMEOUT(!window_->busy(), kWaitMs);
  QVERIFY(!std::filesystem::is_empty(out.parent_path() / "export-bvh"));

  // File > Import into a new study: the same takes and participants come back.
  const std::filesystem::path copy = fixture_->path.parent_path() / "copy.pairlab";
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->newStudy(QString::fromStdString(copy.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  whenDialog(QStringLiteral("importDialog"), [&](QDialog* d) {
    d->findChild<QLineEdit*>(QStringLiteral("path"))->setText(QString::fromStdString(out.string()));
  });
  action(*window_, "importAction")->trigger();
  QTRY_VERIFY_WITH_TIMEOUT(!window_->busy(), kWaitMs);
  const Study original = Study::open(fixture_->path);
  QCOMPARE(window_->document()->snapshot().takes.size(), original.takes().size());
  QCOMPARE(window_->document()->snapshot().participants.size(), original.participants().size());
  QCOMPARE(Study::open(copy).takes().size(), original.takes().size());
}

// A format added to formats/format_table.h alone (TRC) is in the dialog with its own option,
// which is usable only while that format is chosen.
void WorkflowTest::exportDialogOffersTheFormatTableWithEachFormatsOptions() {
  openFixture();
  const std::filesystem::path out = fixture_->path.parent_path() / "export-trc";
  std::filesystem::remove_all(out);
  QStringList offered;
  bool units_for_c3d = true;
  whenDialog(QStringLiteral("exportDialog"), [&](QDialog* d) {
    auto* format = d->findChild<QComboBox*>(QStringLiteral("format"));
    auto* units = d->findChild<QComboBox*>(QStringLiteral("option_units"));
    for (int i = 0; i < format->count(); ++i) offered << format->itemData(i).toString();
    format->setCurrentIndex(format->findData(QStringLiteral("c3d")));
    units_for_c3d = units->isEnabled();
    format->setCurrentIndex(format->findData(QStringLiteral("trc")));
    units->setCurrentIndex(units->findText(QStringLiteral("m")));
    d->findChild<QLineEdit*>(QStringLiteral("path"))->setText(QString::fromStdString(out.string()));
  });
  QSignalSpy done(window_->actions(), &StudyActions::done);
  action(*window_, "exportAction")->trigger();
  QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, kWaitMs);
  QCOMPARE(offered, exportFormats());
  QVERIFY(offered.contains(QStringLiteral("trc")) && offered.contains(QStringLiteral("hdf5")));
  QVERIFY(!units_for_c3d);
  QVERIFY2(done.front().front().toString().contains(QStringLiteral("TRC files (m)")),
           qPrintable(done.front().front().toString()));
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    files += entry.path().extension() == ".trc";
  }
  QVERIFY(files > 0);
}

void WorkflowTest::gridCellLeadsToItsTakesAndOnToClipsAtTheContactFrame() {
  openFixture();
  window_->showPage(QStringLiteral("grid"));
  auto* grid = window_->page<GridPage>(QStringLiteral("grid"));
  // P01–P02 x RR-high: the first row and column, one accepted take.
  QCOMPARE(grid->gridModel()->headerData(0, Qt::Horizontal).toString(), QStringLiteral("RR\nhigh"));
  QTRY_VERIFY(grid->gridView()->isVisible() &&
              grid->gridView()->visualRect(grid->gridModel()->index(0, 0)).isValid());
  const QPoint cell = grid->gridView()->visualRect(grid->gridModel()->index(0, 0)).center();
  QTest::mouseClick(grid->gridView()->viewport(), Qt::LeftButton, {}, cell);
  QTest::mouseDClick(grid->gridView()->viewport(), Qt::LeftButton, {}, cell);
  QCOMPARE(window_->currentPageId(), QStringLiteral("takes"));
  auto* takes = window_->page<TakesPage>(QStringLiteral("takes"));
  QCOMPARE(takes->filterModel()->rowCount(), 1);
  QVERIFY(takes->cellLabel().contains(QStringLiteral("RR-high")));
  QCOMPARE(takes->filterModel()->index(0, 0).data(TakeModel::TakeIdRole).toLongLong(),
           fixture_->first_take);

  // Enter on the take row: Clips, that take, at its contact frame.
  takes->tableView()->setFocus();
  QTest::keyClick(takes->tableView(), Qt::Key_Return);
  QCOMPARE(window_->currentPageId(), QStringLiteral("clips"));
  auto* clips = window_->page<ClipsPage>(QStringLiteral("clips"));
  QTRY_VERIFY_WITH_TIMEOUT(clips->shownTakeId() == fixture_->first_take && !clips->loading(),
                           kWaitMs);
  QVERIFY(clips->suggestedContact());
  QVERIFY(std::abs(*clips->suggestedContact() - kContactFrame) <= 3);
  QCOMPARE(clips->timeline()->frame(), *clips->suggestedContact());
  QVERIFY(clips->table()->hasFocus());

  // The RR-middle cell has two takes (a retake): both listed.
  window_->showPage(QStringLiteral("grid"));
  QVERIFY(grid->activate(0, 1));
  QCOMPARE(takes->filterModel()->rowCount(), 2);
}

void WorkflowTest::threeClipsAnnotatedWithTheKeyboardFromTheList() {
  openFixture();
  ClipsPage* page = clipsShowing(*window_);
  QVERIFY(page);
  QTableView* list = page->table();
  list->setFocus();
  QVERIFY(list->hasFocus());
  // Space from the list plays and pauses (the list would select with it).
  QTest::keyClick(list, Qt::Key_Space);
  QVERIFY(page->timeline()->playing());
  QTest::keyClick(list, Qt::Key_Space);
  QVERIFY(!page->timeline()->playing());

  std::vector<std::pair<Id, int>> done;  // take, contact set
  for (int clip = 0; clip < 3; ++clip) {
    QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() != 0 && !page->loading(), kWaitMs);
    const Id take = page->shownTakeId();
    QVERIFY(page->suggestedContact());
    const int suggested = *page->suggestedContact();
    QCOMPARE(page->timeline()->frame(), suggested);  // opened at the suggested contact
    QTest::keyClick(list, Qt::Key_Home);
    QTest::keyClick(list, Qt::Key_J);  // back to the suggestion
    QCOMPARE(page->timeline()->frame(), suggested);
    QTest::keyClick(list, Qt::Key_Right);
    QTest::keyClick(list, Qt::Key_Right);
    QTest::keyClick(list, Qt::Key_C);
    QTest::keyClick(list, Qt::Key_2);
    QTest::keyClick(list, Qt::Key_8);
    QTest::keyClick(list, Qt::Key_A);
    QCOMPARE(page->draft()->annotation().contact_frame, suggested + 2);
    QVERIFY(page->hasUnsavedDraft(take));
    QTest::keyClick(list, Qt::Key_Return);  // save and next
    QVERIFY(!page->hasUnsavedDraft(take));
    done.emplace_back(take, suggested + 2);
    QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() != take, kWaitMs);
    QVERIFY(list->hasFocus());
  }
  // Up goes back to the previous clip.
  const Id fourth = page->shownTakeId();
  QTest::keyClick(list, Qt::Key_Up);
  QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() == done.back().first, kWaitMs);
  QVERIFY(fourth != done.back().first);

  const Study study = Study::open(fixture_->path);
  for (const auto& [take, contact] : done) {
    const auto a = study.current_annotation(take, "tester");
    QVERIFY(a);
    QCOMPARE(a->contact_frame, contact);
    QCOMPARE(a->hand_a, Hand::Right);
    QCOMPARE(a->hand_b, Hand::Right);
    QCOMPARE(a->accepted, true);
  }
  // The decision shows wherever the takes are listed.
  auto* takes = window_->page<TakesPage>(QStringLiteral("takes"));
  QTRY_COMPARE_WITH_TIMEOUT(takes->takeModel()->reviewText(done[0].first),
                            QStringLiteral("accepted"), kWaitMs);
  auto* grid = window_->page<GridPage>(QStringLiteral("grid"));
  int accepted = 0;
  for (int r = 0; r < grid->gridModel()->rowCount(); ++r) {
    for (int c = 0; c < grid->gridModel()->columnCount(); ++c)
      accepted += grid->gridModel()->reviewAt(r, c).accepted;
  }
  QCOMPARE(accepted, 3);
}

void WorkflowTest::takesPageKeysWorkWhileTheListHasTheFocus() {
  openFixture();
  window_->showPage(QStringLiteral("takes"));
  auto* takes = window_->page<TakesPage>(QStringLiteral("takes"));
  QTRY_VERIFY_WITH_TIMEOUT(takes->shownTakeId() != 0 && !takes->loading(), kWaitMs);
  const Id first = takes->shownTakeId();
  QTableView* list = takes->tableView();
  list->setFocus();
  QTest::keyClick(list, Qt::Key_Right);
  QTest::keyClick(list, Qt::Key_Right, Qt::ShiftModifier);
  QCOMPARE(takes->timeline()->frame(), 11);
  QTest::keyClick(list, Qt::Key_Down);  // the list's own key: the next take
  QTRY_VERIFY_WITH_TIMEOUT(takes->shownTakeId() != first && !takes->loading(), kWaitMs);
}

void WorkflowTest::handsThatDifferFromThePlanAreWarned() {
  openFixture();
  ClipsPage* page = clipsShowing(*window_);
  QVERIFY(page);
  QVERIFY(page->selectTake(fixture_->first_take));  // planned RR
  QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() == fixture_->first_take && !page->loading(),
                           kWaitMs);
  QVERIFY(page->handsWarning()->isHidden());
  QTest::keyClick(page->table(), Qt::Key_3);  // A: both
  QTest::keyClick(page->table(), Qt::Key_9);  // B: both
  QVERIFY(!page->handsWarning()->isHidden());
  QVERIFY(page->handsWarning()->text().contains(QStringLiteral("annotated BB, planned RR")));
  const int row = page->table()->currentIndex().row();
  QCOMPARE(page->model()->index(row, ClipsPage::Hands).data().toString(),
           QString::fromUtf8("RR≠BB"));
  QTest::keyClick(page->table(), Qt::Key_Z, Qt::ControlModifier);
  QTest::keyClick(page->table(), Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(page->handsWarning()->isHidden());
}

void WorkflowTest::clipsPageShowsItsColumnsAndGivesTheViewerRoomAt1280x800() {
  openFixture();
  ClipsPage* page = clipsShowing(*window_);
  QVERIFY(page);
  QCOMPARE(window_->size(), QSize(1280, 800));
  for (int column :
       {ClipsPage::Key, ClipsPage::Status, ClipsPage::Unsaved, ClipsPage::Disagree,
        ClipsPage::Flags, ClipsPage::Annotated, ClipsPage::Suggested, ClipsPage::Hands})
    QVERIFY2(columnVisible(page->table(), column), qPrintable(QString::number(column)));
  // The viewer keeps most of the height (nine full-width buttons used to leave it 150-250 px).
  QVERIFY2(page->skeletonView()->height() >= 330,
           qPrintable(QString::number(page->skeletonView()->height())));
  // And the window still fits a 1024 px wide screen.
  QVERIFY2(window_->minimumSizeHint().width() <= 1024,
           qPrintable(QString::number(window_->minimumSizeHint().width())));
}

void WorkflowTest::clipsPageFitsA1024WideScreenBeforeTheAnnotatorIsKnown() {
  // "Annotator: (asked at the first edit)" is the longest the name line gets.
  ClipsPage::setRememberedAnnotator(QString());
  openFixture();
  ClipsPage* page = clipsShowing(*window_);
  QVERIFY(page);
  QVERIFY(page->findChild<QPushButton*>(QStringLiteral("adjudicate"))->isVisible());
  // The window as the screen leaves it, not its size hint: the layouts' minimum wins.
  window_->resize(1024, 700);
  QTest::qWait(50);
  QCOMPARE(window_->width(), 1024);
}

void WorkflowTest::questionMarkOpensTheShortcutSheet() {
  openFixture();
  ClipsPage* page = clipsShowing(*window_);
  QVERIFY(page);
  page->table()->setFocus();
  QTest::keyClick(page->table(), Qt::Key_Question);
  auto* sheet = window_->findChild<QDialog*>(QStringLiteral("shortcutSheet"));
  QVERIFY(sheet);
  QVERIFY(sheet->isVisible());
  auto* table = sheet->findChild<QTableWidget*>(QStringLiteral("shortcutTable"));
  QCOMPARE(table->rowCount(), static_cast<int>(shortcutList().size()));
  QVERIFY(!table->findItems(QStringLiteral("save and go to the next clip"), Qt::MatchExactly)
               .isEmpty());
  sheet->hide();
  action(*window_, "shortcutsAction")->trigger();  // Help > Keyboard shortcuts
  QVERIFY(sheet->isVisible());
}

void WorkflowTest::theLastPageIsRememberedPerStudy() {
  openFixture();
  window_->showPage(QStringLiteral("clips"));
  const std::filesystem::path other = fixture_->path.parent_path() / "other.pairlab";
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->newStudy(QString::fromStdString(other.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  window_->showPage(QStringLiteral("participants"));
  QCOMPARE(studySetting(other, QStringLiteral("page")).toString(), QStringLiteral("participants"));
  QCOMPARE(studySetting(fixture_->path, QStringLiteral("page")).toString(),
           QStringLiteral("clips"));
  window_->openStudy(QString::fromStdString(fixture_->path.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 2, kWaitMs);
  QCOMPARE(window_->currentPageId(), QStringLiteral("clips"));
}

void WorkflowTest::theTrainFormAndTheDeviceAddressDoNotCarryOverToAnotherStudy() {
  openFixture();
  auto* hidden = window_->findChild<QSpinBox*>(QStringLiteral("trainField-hidden"));
  auto* uri = window_->findChild<QComboBox*>(QStringLiteral("deviceUriBox"));
  QVERIFY(hidden && uri);
  const int default_hidden = hidden->value();
  const QString default_uri = uri->currentText();
  hidden->setValue(default_hidden + 7);
  uri->setCurrentText(QStringLiteral("pairlab-virtual://kinect/0?disconnect_after=5"));
  const std::filesystem::path other = fixture_->path.parent_path() / "fresh.pairlab";
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->newStudy(QString::fromStdString(other.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  QCOMPARE(hidden->value(), default_hidden);
  QCOMPARE(uri->currentText(), default_uri);
}

void WorkflowTest::helpNeedsNoDisplayAndListsEveryPage() {
  QProcess studio;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.remove(QStringLiteral("DISPLAY"));
  env.remove(QStringLiteral("WAYLAND_DISPLAY"));
  env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("xcb"));  // aborts without X
  studio.setProcessEnvironment(env);
  studio.start(QStringLiteral(PAIRLAB_STUDIO_BIN), {QStringLiteral("--help")});
  QVERIFY(studio.waitForFinished(kWaitMs));
  QCOMPARE(studio.exitStatus(), QProcess::NormalExit);
  QCOMPARE(studio.exitCode(), 0);
  const QString help = QString::fromLocal8Bit(studio.readAllStandardOutput());
  for (const auto& entry : registeredPages())
    QVERIFY2(help.contains(entry.id), qPrintable(entry.id));
  QVERIFY(help.contains(QStringLiteral("--screenshot")));
}

namespace {

// The header sections and cells of `view` that are cut: narrower than their text asks for, or
// past the viewport's right edge.
QStringList cutColumns(QTableView* view) {
  QStringList cut;
  QHeaderView* header = view->horizontalHeader();
  for (int c = 0; c < header->count(); ++c) {
    if (header->isSectionHidden(c)) continue;
    const QString name = view->model()->headerData(c, Qt::Horizontal).toString();
    const int x = header->sectionViewportPosition(c);
    const int width = header->sectionSize(c);
    const int need = std::max(header->sectionSizeHint(c),
                              static_cast<QAbstractItemView*>(view)->sizeHintForColumn(c));
    if (x < 0 || x + width > view->viewport()->width() || width < need)
      cut << QStringLiteral("%1 (%2 px of %3 at %4, viewport %5)")
                 .arg(name)
                 .arg(width)
                 .arg(need)
                 .arg(x)
                 .arg(view->viewport()->width());
  }
  return cut;
}

}  // namespace

void WorkflowTest::takesColumnsGridTotalsAndTheShortcutSheetAreWholeAt1280x800() {
  openFixture();
  window_->resize(1280, 800);
  QTRY_COMPARE_WITH_TIMEOUT(window_->size(), QSize(1280, 800), kWaitMs);
  window_->showPage(QStringLiteral("takes"));
  auto* takes = window_->page<TakesPage>(QStringLiteral("takes"));
  QTRY_VERIFY_WITH_TIMEOUT(takes->tableView()->model()->rowCount() > 0, kWaitMs);
  QCoreApplication::processEvents();
  QVERIFY2(cutColumns(takes->tableView()).isEmpty(),
           qPrintable(cutColumns(takes->tableView()).join(QStringLiteral("; "))));
  QVERIFY2(takes->skeletonView()->width() >= 400,
           qPrintable(QString::number(takes->skeletonView()->width())));

  window_->showPage(QStringLiteral("grid"));
  auto* grid = window_->page<GridPage>(QStringLiteral("grid"));
  QCoreApplication::processEvents();
  QVERIFY2(cutColumns(grid->totalsView()).isEmpty(),
           qPrintable(cutColumns(grid->totalsView()).join(QStringLiteral("; "))));

  window_->showShortcuts();
  auto* sheet = window_->findChild<QDialog*>(QStringLiteral("shortcutSheet"));
  QVERIFY(sheet);
  QTRY_VERIFY_WITH_TIMEOUT(sheet->isVisible(), kWaitMs);
  auto* table = sheet->findChild<QTableWidget*>(QStringLiteral("shortcutTable"));
  QCoreApplication::processEvents();
  // Every key and what it does whole: on one line where the screen leaves room, else wrapped
  // (the offscreen screen is 800 px wide), never cut.
  for (int r = 0; r < table->rowCount(); ++r) {
    for (int c = 0; c < table->columnCount(); ++c) {
      const QRect cell = table->visualItemRect(table->item(r, c));
      const QString text = table->item(r, c)->text();
      const QRect need = table->fontMetrics().boundingRect(QRect(0, 0, cell.width() - 6, 10000),
                                                           Qt::TextWordWrap, text);
      QVERIFY2(cell.right() <= table->viewport()->width() && need.width() <= cell.width() - 6 &&
                   need.height() <= cell.height(),
               qPrintable(QStringLiteral("'%1' in %2x%3, needs %4x%5")
                              .arg(text)
                              .arg(cell.width())
                              .arg(cell.height())
                              .arg(need.width())
                              .arg(need.height())));
    }
  }
  // The status bar's progress draws no "50%" for its fill's edge to cut through.
  for (auto* bar : window_->statusBar()->findChildren<QProgressBar*>())
    QVERIFY(!bar->isTextVisible());
  // And the sheet fits its screen.
  QVERIFY2(sheet->width() <= sheet->screen()->availableGeometry().width(),
           qPrintable(QString::number(sheet->width())));
}

}  // namespace pairlab::studio::testing
