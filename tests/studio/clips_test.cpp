#include "tests/studio/clips_test.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTableWidget>
#include <QTimer>
#include <QtTest>

#include "annotate/records.h"
#include "annotate/training_set.h"
#include "app/studio/adjudication_dialog.h"
#include "app/studio/clips_page.h"
#include "app/studio/distance_plot.h"
#include "app/studio/grid_model.h"
#include "app/studio/grid_page.h"
#include "app/studio/study_document.h"
#include "app/studio/take_model.h"
#include "app/studio/takes_page.h"
#include "app/studio/timeline.h"
#include "dataset/study.h"
#include "tests/studio/modal.h"
#include "tests/studio/view_cell.h"

namespace pairlab::studio::testing {
namespace {

constexpr int kWaitMs = 20000;

ClipsPage* showClips(MainWindow& window, Id take) {
  window.showPage(QStringLiteral("clips"));
  auto* page = window.page<ClipsPage>(QStringLiteral("clips"));
  if (!page) return nullptr;
  QSignalSpy rows(page, &ClipsPage::rowsLoaded);
  if (page->model()->rowCount() == 0 && !rows.wait(kWaitMs)) return nullptr;
  if (!page->selectTake(take)) return nullptr;
  if (!QTest::qWaitFor([&] { return page->shownTakeId() == take && !page->loading(); }, kWaitMs))
    return nullptr;
  return page;
}

void dragPlot(DistancePlot* plot, int from_frame, int to_frame) {
  const int y = plot->height() / 2;
  QTest::mousePress(plot, Qt::LeftButton, {}, QPoint(plot->frameX(from_frame), y));
  QTest::mouseMove(plot, QPoint(plot->frameX(to_frame), y));
  QTest::mouseRelease(plot, Qt::LeftButton, {}, QPoint(plot->frameX(to_frame), y));
}

}  // namespace

void ClipsTest::init() {
  showFixtureWindow(fixture_, window_);
}

void ClipsTest::cleanup() {
  window_.reset();
  fixture_.reset();
}

void ClipsTest::openFixture() {
  QVERIFY(openInWindow(*window_, fixture_->path));
}

void ClipsTest::annotateATakeEndToEndUndoSaveReopenAndFindIt() {
  openFixture();
  const Id take = fixture_->first_take;
  ClipsPage* page = showClips(*window_, take);
  QVERIFY(page);
  QVERIFY(page->draft());
  page->setFocus();
  // The clip opens at its suggested contact, not at frame 0.
  QVERIFY(page->suggestedContact());
  QCOMPARE(page->timeline()->frame(), *page->suggestedContact());
  QTest::keyClick(page, Qt::Key_Home);

  // Step three frames, mark the contact there, then the hands.
  for (int i = 0; i < 3; ++i) QTest::keyClick(page, Qt::Key_Right);
  QCOMPARE(page->timeline()->frame(), 3);
  QTest::keyClick(page, Qt::Key_Right, Qt::ShiftModifier);
  QCOMPARE(page->timeline()->frame(), 13);
  QTest::keyClick(page, Qt::Key_C);
  QCOMPARE(page->draft()->annotation().contact_frame, 13);
  QTest::keyClick(page, Qt::Key_2);  // A: right
  QTest::keyClick(page, Qt::Key_8);  // B: right
  // Drag the contact marker on the distance plot to the real contact.
  dragPlot(page->plot(), 13, kContactFrame);
  QCOMPARE(page->draft()->annotation().contact_frame, kContactFrame);
  // A flag by mistake, undone; the redo is there until the next edit.
  QTest::keyClick(page, Qt::Key_G);
  QCOMPARE(page->draft()->annotation().flags, static_cast<unsigned>(kFlagTrackingGlitch));
  QTest::keyClick(page, Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(page->draft()->annotation().flags, 0u);
  QVERIFY(page->draft()->can_redo());
  QTest::keyClick(page, Qt::Key_A);  // accept
  QVERIFY(page->draft()->dirty());
  // Nothing is in the file before saving.
  QVERIFY(!Study::open(fixture_->path).current_annotation(take, "tester"));
  QTest::keyClick(page, Qt::Key_S, Qt::ControlModifier);
  QVERIFY(!page->draft()->dirty());
  {
    const Study study = Study::open(fixture_->path);
    const auto saved = study.current_annotation(take, "tester");
    QVERIFY(saved);
    QCOMPARE(saved->version, 1);
    QCOMPARE(saved->contact_frame, std::optional<int>(kContactFrame));
    QCOMPARE(saved->hand_a, std::optional<Hand>(Hand::Right));
    QCOMPARE(saved->hand_b, std::optional<Hand>(Hand::Right));
    QCOMPARE(saved->flags, 0u);
    QCOMPARE(saved->accepted, std::optional<bool>(true));
  }

  // Reopen the study in a new window and find the take through the annotator filter.
  window_ = std::make_unique<MainWindow>();
  window_->resize(1300, 860);
  window_->show();
  openFixture();
  page = showClips(*window_, take);
  QVERIFY(page);
  QComboBox* annotator = page->annotatorFilter();
  annotator->setCurrentIndex(annotator->findData(QStringLiteral("tester")));
  QCOMPARE(page->visibleRows(), 1);
  int row = -1;
  for (int r = 0; r < page->model()->rowCount(); ++r) {
    if (!page->table()->isRowHidden(r)) row = r;
  }
  QVERIFY(row >= 0);
  QCOMPARE(page->model()->index(row, ClipsPage::Annotated).data().toString(),
           QString::number(kContactFrame));
  QCOMPARE(page->model()->index(row, ClipsPage::Status).data().toString(),
           QStringLiteral("accepted"));
  QCOMPARE(page->draft()->annotation().contact_frame, std::optional<int>(kContactFrame));
}

void ClipsTest::invalidTrimIsRefusedOnSaveAndNothingIsWritten() {
  openFixture();
  const Id take = fixture_->first_take;
  ClipsPage* page = showClips(*window_, take);
  QVERIFY(page);
  page->setFocus();
  const auto versions_before = Study::open(fixture_->path).annotation_history(take).size();
  page->timeline()->setFrame(30);
  QTest::keyClick(page, Qt::Key_BracketLeft);
  page->timeline()->setFrame(10);
  QTest::keyClick(page, Qt::Key_BracketRight);  // end before start
  QVERIFY(!page->save());
  auto* box = window_->findChild<QMessageBox*>(QStringLiteral("errorBox"));
  QVERIFY(box);
  QVERIFY2(box->text().contains(QStringLiteral("trim end 10 is before trim start 30")),
           qPrintable(box->text()));
  box->close();
  QVERIFY(page->draft()->dirty());
  QCOMPARE(Study::open(fixture_->path).annotation_history(take).size(), versions_before);
  QVERIFY(!Study::open(fixture_->path).current_annotation(take, "tester"));
}

}  // namespace pairlab::studio::testing

namespace pairlab::studio::testing {
namespace {

// A person's accepted version of `take`, saved in the file as `pairlab annotate set` would.
void saveVersion(const std::filesystem::path& path, Id take, const char* annotator, int contact,
                 Hand a, Hand b) {
  Study study = Study::open(path);
  Annotation version;
  version.take_id = take;
  version.annotator = annotator;
  version.contact_frame = contact;
  version.hand_a = a;
  version.hand_b = b;
  version.accepted = true;
  annotate::save_annotation(study, version);
}

// Cancels the next adjudication dialog; `*opened` says whether one came. The answer's timer,
// to delete when none is to come.
QTimer* cancelAdjudication(bool* opened) {
  *opened = false;
  return whenModal(
      [](QWidget* w) { return w->objectName() == QStringLiteral("adjudicationDialog"); },
      [opened](QWidget* w) {
        *opened = true;
        qobject_cast<QDialog*>(w)->reject();
      });
}

}  // namespace

void ClipsTest::twoAnnotatorsDisagreeTheAdjudicationFromThePageIsWhatTrainingUses() {
  const Id take = fixture_->import_take;
  saveVersion(fixture_->path, take, "alice", 18, Hand::Both, Hand::Both);
  saveVersion(fixture_->path, take, "bob", 26, Hand::Left, Hand::Left);
  {
    // Two people, none adjudicated: the default labels leave the take out.
    const auto set = annotate::training_set(Study::open(fixture_->path), {take});
    QCOMPARE(set.takes.size(), std::size_t{0});
    QCOMPARE(set.skipped.at(0).why, annotate::LeftOut::SeveralAnnotators);
  }
  ClipsPage::setRememberedAnnotator(QStringLiteral("carol"));
  openFixture();
  ClipsPage* page = showClips(*window_, take);
  QVERIFY(page);
  page->setFocus();
  auto disagreeCell = [&] {
    for (int r = 0; r < page->model()->rowCount(); ++r) {
      if (page->model()->takeAt(r) == take)
        return page->model()->index(r, ClipsPage::Disagree).data().toString();
    }
    return QStringLiteral("(no row)");
  };
  QCOMPARE(disagreeCell(), QStringLiteral("!"));
  page->disagreementFilter()->setChecked(true);
  QCOMPARE(page->visibleRows(), 1);

  // Cancelled, nothing is written.
  bool cancelled = false;
  cancelAdjudication(&cancelled);
  QTest::keyClick(page, Qt::Key_D);
  QVERIFY(cancelled);
  QTest::qWait(50);  // the answer above is done with once it sees no dialog
  QVERIFY(!Study::open(fixture_->path).adjudicated_annotation(take));

  // Bob's hands, the contact amended to where the adjudicator sees it.
  QStringList listed;
  whenDialog(QStringLiteral("adjudicationDialog"), [&](QDialog* d) {
    auto* dialog = qobject_cast<AdjudicationDialog*>(d);
    for (int r = 0; r < dialog->versions()->model()->rowCount(); ++r)
      listed << cell(dialog->versions(), r, 0);
    dialog->versions()->selectRow(listed.indexOf(QStringLiteral("bob")));
    QCOMPARE(dialog->contact()->value(), 26);
    dialog->contact()->setValue(24);
  });
  QTest::keyClick(page, Qt::Key_D);
  // Suggestions and the simulator's truth are nobody's decision: only the people are offered.
  QCOMPARE(listed, (QStringList{QStringLiteral("alice"), QStringLiteral("bob")}));
  {
    const Study study = Study::open(fixture_->path);
    const auto adjudicated = study.adjudicated_annotation(take);
    QVERIFY(adjudicated);
    QCOMPARE(adjudicated->annotator, std::string("carol"));
    QCOMPARE(adjudicated->contact_frame, std::optional<int>(24));
    QCOMPARE(adjudicated->hand_b, std::optional<Hand>(Hand::Left));
    QCOMPARE(adjudicated->accepted, std::optional<bool>(true));
    QVERIFY(adjudicated->note.find("adjudicated from bob") != std::string::npos);
    // Both people's versions stay as they were.
    QCOMPARE(study.current_annotation(take, "alice")->contact_frame, std::optional<int>(18));
    QCOMPARE(study.current_annotation(take, "bob")->contact_frame, std::optional<int>(26));
    // What training now uses.
    const auto set = annotate::training_set(study, {take});
    QCOMPARE(set.takes.size(), std::size_t{1});
    QCOMPARE(set.takes[0].annotation.contact_frame, std::optional<int>(24));
    QCOMPARE(set.takes[0].annotation.hand_a, std::optional<Hand>(Hand::Left));
    QCOMPARE(set.takes[0].annotation.hand_b, std::optional<Hand>(Hand::Left));
  }
  // Settled: marked so, and off the adjudicator's worklist.
  QCOMPARE(disagreeCell(), QStringLiteral("="));
  QCOMPARE(page->visibleRows(), 0);
}

void ClipsTest::aSuggestionStoredWhileTheClipIsShownIsShownToo() {
  // As Study > Suggest contacts (or `pairlab annotate suggest` elsewhere) does meanwhile.
  openFixture();
  const Id take = fixture_->import_take;
  ClipsPage* page = showClips(*window_, take);
  QVERIFY(page);
  const std::optional<int> before = page->suggestedContact();
  const int stored_contact = before == 33 ? 34 : 33;
  {
    Study study = Study::open(fixture_->path);
    Annotation suggestion;
    suggestion.take_id = take;
    suggestion.annotator = kSuggestionAnnotator;
    suggestion.contact_frame = stored_contact;
    suggestion.confidence = 0.5;
    annotate::save_annotation(study, suggestion, /*allow_reserved=*/true);
  }
  QSignalSpy rows(page, &ClipsPage::rowsLoaded);
  window_->document()->refreshTakes();
  QVERIFY(rows.wait(kWaitMs));
  QTRY_COMPARE_WITH_TIMEOUT(page->suggestedContact(), std::optional<int>(stored_contact), kWaitMs);
  QCOMPARE(page->shownTakeId(), take);
}

void ClipsTest::adjudicationWaitsForTheAdjudicatorsUnsavedEdits() {
  const Id take = fixture_->import_take;
  saveVersion(fixture_->path, take, "alice", 18, Hand::Both, Hand::Both);
  openFixture();
  ClipsPage* page = showClips(*window_, take);
  QVERIFY(page);
  page->setFocus();
  QTest::keyClick(page, Qt::Key_Right);
  QTest::keyClick(page, Qt::Key_C);
  QVERIFY(page->draft()->dirty());
  bool opened = false;
  std::unique_ptr<QTimer> answer(cancelAdjudication(&opened));  // none comes: not left waiting
  QTest::keyClick(page, Qt::Key_D);
  QTest::qWait(100);
  QVERIFY(!opened);
  QVERIFY(page->editState()->text().contains(QStringLiteral("before adjudicating")));
  QVERIFY(page->draft()->dirty());  // the edits are still there
  QVERIFY(!Study::open(fixture_->path).adjudicated_annotation(take));
}

namespace {

// The text of `column` in the Clips list's row of `take`.
QString clipsCell(ClipsPage* page, Id take, int column) {
  for (int r = 0; r < page->model()->rowCount(); ++r) {
    if (page->model()->takeAt(r) == take) return page->model()->index(r, column).data().toString();
  }
  return QStringLiteral("(no row)");
}

// The Grid's cell holding `take`'s plan cell, as shown.
QString gridCell(MainWindow& window, const std::filesystem::path& path, Id take) {
  const auto cell = Study::open(path).take(take).plan_cell_id;
  auto* grid = window.page<GridPage>(QStringLiteral("grid"))->gridModel();
  for (int r = 0; r < grid->rowCount(); ++r) {
    for (int c = 0; c < grid->columnCount(); ++c) {
      const auto ids = grid->index(r, c).data(GridModel::PlanCellsRole).value<QList<qint64>>();
      if (cell && ids.contains(*cell)) return grid->index(r, c).data().toString();
    }
  }
  return QStringLiteral("(no cell)");
}

// The Takes page's review column of `take`.
QString takesReview(MainWindow& window, Id take) {
  auto* model = window.page<TakesPage>(QStringLiteral("takes"))->takeModel();
  for (int r = 0; r < model->rowCount(); ++r) {
    if (model->index(r, 0).data(TakeModel::TakeIdRole).toLongLong() == take)
      return model->index(r, TakeModel::Review).data().toString();
  }
  return QStringLiteral("(no row)");
}

}  // namespace

void ClipsTest::anAdjudicationReadsTheSameOnEveryPageWithTheAdjudicatedValues() {
  // Alice (at the desk) saw LL on a take planned BB, Bob BB; the lead, under her own name in
  // the dialog, decides for Bob's version.
  const Id take = fixture_->import_take;
  saveVersion(fixture_->path, take, "alice", 18, Hand::Left, Hand::Left);
  saveVersion(fixture_->path, take, "bob", 26, Hand::Both, Hand::Both);
  ClipsPage::setRememberedAnnotator(QStringLiteral("alice"));
  openFixture();
  ClipsPage* page = showClips(*window_, take);
  QVERIFY(page);
  page->setFocus();
  QCOMPARE(clipsCell(page, take, ClipsPage::Disagree), QStringLiteral("!"));
  QCOMPARE(clipsCell(page, take, ClipsPage::Annotated), QStringLiteral("18"));
  QVERIFY(page->handsWarning()->isVisibleTo(page));
  QTRY_VERIFY_WITH_TIMEOUT(gridCell(*window_, fixture_->path, take).contains("!"), kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(takesReview(*window_, take).contains("!"), kWaitMs);

  whenDialog(QStringLiteral("adjudicationDialog"), [&](QDialog* d) {
    auto* dialog = qobject_cast<AdjudicationDialog*>(d);
    for (int r = 0; r < dialog->versions()->model()->rowCount(); ++r) {
      if (cell(dialog->versions(), r, 0) == QStringLiteral("bob")) dialog->versions()->selectRow(r);
    }
    dialog->findChild<QLineEdit*>(QStringLiteral("adjudicatorName"))
        ->setText(QStringLiteral("lead"));
  });
  QTest::keyClick(page, Qt::Key_D);
  QTRY_VERIFY2_WITH_TIMEOUT(Study::open(fixture_->path).adjudicated_annotation(take),
                            qPrintable(page->editState()->text()), kWaitMs);

  // Clips: settled, and the row says what now speaks for the take: Bob's values, as planned.
  QCOMPARE(clipsCell(page, take, ClipsPage::Disagree), QStringLiteral("="));
  QCOMPARE(clipsCell(page, take, ClipsPage::Annotated), QStringLiteral("26"));
  QCOMPARE(clipsCell(page, take, ClipsPage::Hands), QStringLiteral("BB"));
  QCOMPARE(clipsCell(page, take, ClipsPage::Status), QStringLiteral("accepted"));
  QVERIFY2(!page->handsWarning()->isVisibleTo(page), qPrintable(page->handsWarning()->text()));
  QCOMPARE(page->draft()->annotation().contact_frame, std::optional<int>(26));
  QVERIFY(!page->draft()->dirty());
  // The Grid and the Takes page read the same: "=", no "!".
  QTRY_VERIFY2_WITH_TIMEOUT(gridCell(*window_, fixture_->path, take).contains("=") &&
                                !gridCell(*window_, fixture_->path, take).contains("!"),
                            qPrintable(gridCell(*window_, fixture_->path, take)), kWaitMs);
  QTRY_COMPARE_WITH_TIMEOUT(takesReview(*window_, take), QStringLiteral("accepted ="), kWaitMs);

  // Alice's own word after the adjudication saves as her next version, not a conflict.
  QTest::keyClick(page, Qt::Key_X);
  QVERIFY(page->save());
  QCOMPARE(Study::open(fixture_->path).current_annotation(take, "alice")->version, 2);
  QCOMPARE(clipsCell(page, take, ClipsPage::Status), QStringLiteral("rejected"));
  QCOMPARE(clipsCell(page, take, ClipsPage::Disagree), QStringLiteral("="));
}

void ClipsTest::arrivingOnClipsTheFirstKeysAreThePages() {
  window_->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  openFixture();
  // As a person does: a click on "Clips" in the page list, then J and C.
  auto* pages = window_->findChild<QListWidget*>();
  QVERIFY(pages);
  QListWidgetItem* clips = pages->findItems(QStringLiteral("Clips"), Qt::MatchExactly).value(0);
  QVERIFY(clips);
  QTest::mouseClick(pages->viewport(), Qt::LeftButton, {}, pages->visualItemRect(clips).center());
  auto* page = window_->page<ClipsPage>(QStringLiteral("clips"));
  QTRY_VERIFY_WITH_TIMEOUT(page->isVisible() && page->shownTakeId() != 0 && !page->loading(),
                           kWaitMs);
  QVERIFY(page->suggestedContact());
  page->timeline()->setFrame(0);
  QWidget* focus = QApplication::focusWidget();
  QVERIFY(focus);
  QVERIFY2(page->isAncestorOf(focus), focus->metaObject()->className());
  QTest::keyClick(focus, Qt::Key_J);
  QCOMPARE(page->timeline()->frame(), *page->suggestedContact());
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_Right);
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_C);
  QCOMPARE(page->draft()->annotation().contact_frame,
           std::optional<int>(*page->suggestedContact() + 1));
  QVERIFY(page->draft()->dirty());
}

void ClipsTest::theKeyThatAskedTheAnnotatorsNameIsCarriedOut() {
  ClipsPage::setRememberedAnnotator(QString());
  openFixture();
  ClipsPage* page = showClips(*window_, fixture_->import_take);
  QVERIFY(page);
  page->setFocus();
  QCOMPARE(page->annotator(), QString());
  bool asked = false;
  whenModal([](QWidget* w) { return qobject_cast<QInputDialog*>(w) != nullptr; },
            [&asked](QWidget* w) {
              asked = true;
              auto* dialog = qobject_cast<QInputDialog*>(w);
              dialog->setTextValue(QStringLiteral("dana"));
              dialog->accept();
            });
  QTest::keyClick(page, Qt::Key_9);  // hand of B: both
  QVERIFY(asked);
  QCOMPARE(page->annotator(), QStringLiteral("dana"));
  QVERIFY(page->draft());
  QCOMPARE(page->draft()->annotation().annotator, std::string("dana"));
  QCOMPARE(page->draft()->annotation().hand_b, std::optional<Hand>(Hand::Both));
  QVERIFY(page->draft()->dirty());
  // Also once the rows the new name reads have come back.
  QTRY_VERIFY_WITH_TIMEOUT(!page->loading(), kWaitMs);
  QCOMPARE(page->draft()->annotation().hand_b, std::optional<Hand>(Hand::Both));
  QVERIFY(page->hasUnsavedDraft(fixture_->import_take));
}

void ClipsTest::interruptedTakesAreLeftOutOfTheWorklistAndCounted() {
  Id interrupted = 0;
  {
    Study study = Study::open(fixture_->path);
    for (const Take& t : study.takes()) {
      if (t.id != fixture_->first_take && t.id != fixture_->import_take) interrupted = t.id;
    }
    study.set_take_status(interrupted, TakeStatus::Interrupted);
  }
  openFixture();
  window_->showPage(QStringLiteral("clips"));
  auto* page = window_->page<ClipsPage>(QStringLiteral("clips"));
  QTRY_VERIFY_WITH_TIMEOUT(page->model()->rowCount() > 0 && !page->loading(), kWaitMs);
  const int all = page->model()->rowCount();
  QVERIFY(!page->interruptedFilter()->isChecked());
  QCOMPARE(page->visibleRows(), all - 1);
  QVERIFY2(page->interruptedFilter()->text().contains("1 hidden"),
           qPrintable(page->interruptedFilter()->text()));
  for (int r = 0; r < page->model()->rowCount(); ++r) {
    if (page->model()->takeAt(r) == interrupted) QVERIFY(page->table()->isRowHidden(r));
  }
  // Keys walk only the worklist: Down from the first never lands on the interrupted take.
  page->setFocus();
  QVERIFY(page->selectTake(fixture_->first_take));
  while (page->nextClip()) {
    QVERIFY(page->model()->takeAt(page->table()->currentIndex().row()) != interrupted);
  }
  page->interruptedFilter()->setChecked(true);
  QCOMPARE(page->visibleRows(), all);
  QVERIFY2(page->interruptedFilter()->text().contains("1 shown"),
           qPrintable(page->interruptedFilter()->text()));
}

}  // namespace pairlab::studio::testing
