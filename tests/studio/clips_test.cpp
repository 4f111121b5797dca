#include "tests/studio/clips_test.h"

#include <QComboBox>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>

#include "app/studio/clips_page.h"
#include "app/studio/distance_plot.h"
#include "app/studio/timeline.h"
#include "dataset/study.h"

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
