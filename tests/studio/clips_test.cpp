#include "tests/studio/clips_test.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QLabel>
#include <QMessageBox>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QtTest>

#include "annotate/records.h"
#include "annotate/training_set.h"
#include "app/studio/adjudication_dialog.h"
#include "app/studio/clips_page.h"
#include "app/studio/distance_plot.h"
#include "app/studio/study_document.h"
#include "app/studio/timeline.h"
#include "dataset/study.h"
#include "tests/studio/modal.h"

namespace pairlab::studio::testing {
namespace {

constexpr int kWaitMs = 20000;

ClipsPage* showClips(MainWindow& window, Id take) {
  window.showPage(QStringLiteral("clips"));
  auto* page = window.page<ClipsPage>(QStringLiteral("clips"));
  if (!page) return nullptr;
  QSignalSpy rows(page, &ClipsPage::rowsLoaded);
  if (page->table()->rowCount() == 0 && !rows.wait(kWaitMs)) return nullptr;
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
  fixture_ = std::make_unique<FixtureStudy>();
  build_fixture(*fixture_);
  ClipsPage::setRememberedAnnotator(QStringLiteral("tester"));
  window_ = std::make_unique<MainWindow>();
  window_->resize(1300, 860);
  window_->show();
}

void ClipsTest::cleanup() {
  window_.reset();
  fixture_.reset();
}

void ClipsTest::openFixture() {
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(fixture_->path.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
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
  for (int r = 0; r < page->table()->rowCount(); ++r) {
    if (!page->table()->isRowHidden(r)) row = r;
  }
  QVERIFY(row >= 0);
  QCOMPARE(page->table()->item(row, ClipsPage::Annotated)->text(), QString::number(kContactFrame));
  QCOMPARE(page->table()->item(row, ClipsPage::Status)->text(), QStringLiteral("accepted"));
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

// Cancels the next adjudication dialog; `*opened` says whether one came.
void cancelAdjudication(bool* opened) {
  *opened = false;
  whenModal([](QWidget* w) { return w->objectName() == QStringLiteral("adjudicationDialog"); },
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
    for (int r = 0; r < page->table()->rowCount(); ++r) {
      if (page->table()->item(r, ClipsPage::Key)->data(Qt::UserRole + 1).value<Id>() == take)
        return page->table()->item(r, ClipsPage::Disagree)->text();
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
    for (int r = 0; r < dialog->versions()->rowCount(); ++r)
      listed << dialog->versions()->item(r, 0)->text();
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
  cancelAdjudication(&opened);
  QTest::keyClick(page, Qt::Key_D);
  QTest::qWait(100);
  QVERIFY(!opened);
  QVERIFY(page->editState()->text().contains(QStringLiteral("before adjudicating")));
  QVERIFY(page->draft()->dirty());  // the edits are still there
  QVERIFY(!Study::open(fixture_->path).adjudicated_annotation(take));
}

}  // namespace pairlab::studio::testing
