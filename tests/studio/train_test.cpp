#include "tests/studio/train_test.h"

#include <QComboBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QtTest>

#include "app/studio/loss_chart.h"
#include "app/studio/results_table.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/timeline.h"
#include "app/studio/train_page.h"
#include "dataset/study.h"
#include "tests/studio/pixels.h"
#include "tests/support/simulated_study.h"

namespace pairlab::studio::testing {
namespace {

constexpr int kWaitMs = 30000;

// 12 simulated takes among four participants with their ground-truth contact annotations and
// a 3:1 stratified split named "main".
void buildTrainStudy(const std::filesystem::path& path) {
  Study study = Study::create(path, StudyInfo{});
  pairlab::test_support::add_simulated_takes(study, 12, 7);
}

void setTiny(TrainPage* page, int epochs) {
  page->hiddenBox()->setValue(8);
  page->epochsBox()->setValue(epochs);
  page->batchBox()->setValue(4);
  // No early stop: the long run must still be running when it is cancelled.
  page->patienceBox()->setValue(epochs);
}

}  // namespace

void TrainTest::init() {
  QVERIFY(dir_.isValid());
  path_ = std::filesystem::path(dir_.path().toStdString()) / "train.pairlab";
  std::filesystem::remove(path_);
  buildTrainStudy(path_);
  window_ = std::make_unique<MainWindow>();
  window_->resize(1300, 860);
  window_->show();
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(path_.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
}

void TrainTest::cleanup() {
  window_.reset();
}

void TrainTest::trainCancelAndPlayBackATestTake() {
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  QVERIFY(page);
  QCOMPARE(page->splitBox()->count(), 1);
  QVERIFY(page->splitBox()->currentText().startsWith(QStringLiteral("main")));
  QCOMPARE(page->results()->rowCount(), 0);
  // The form starts from the trainer's measured defaults.
  QCOMPARE(page->hiddenBox()->value(),
           trainer::default_hyperparameters(trainer::Method::Proposed).hidden);

  // Before Start: the default labels find no person's annotation; the page counts the takes
  // left out and names the fix, like `pairlab train` would refuse.
  const auto train_takes = QString::number(Study::open(path_).find_split("main")->train.size());
  QCOMPARE(page->labelsBox()->currentData().toString(), QStringLiteral("adjudicated-or-sole"));
  QTRY_VERIFY_WITH_TIMEOUT(page->censusLabel()->text().startsWith(QStringLiteral("0 of ")),
                           kWaitMs);
  QVERIFY2(page->censusLabel()->text().contains(
               train_takes + QStringLiteral(" left out: ") + train_takes +
               QStringLiteral(" without an annotation by a person")),
           qPrintable(page->censusLabel()->text()));
  QVERIFY(page->censusLabel()->text().contains(QStringLiteral("pairlab annotate suggest")));
  QSignalSpy counted(page, &TrainPage::censusReady);
  page->labelsBox()->setCurrentIndex(page->labelsBox()->findData(QStringLiteral("simulator")));
  QTRY_VERIFY_WITH_TIMEOUT(counted.count() >= 1, kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(
      page->censusLabel()->text().startsWith(train_takes + QStringLiteral(" of ") + train_takes),
      kWaitMs);
  QCOMPARE(page->labelPolicy().code(), std::string("simulator"));

  // A tiny proposed run: progress, the chart's points, then the table's row.
  setTiny(page, 3);
  QCOMPARE(page->hyperParameters().hidden, 8);
  QSignalSpy finished(page, &TrainPage::runFinished);
  QVERIFY(page->startButton()->isEnabled());
  QTest::mouseClick(page->startButton(), Qt::LeftButton);
  QVERIFY(page->training());
  QVERIFY(!page->startButton()->isEnabled());
  QTRY_VERIFY_WITH_TIMEOUT(page->chart()->points() >= 1, kWaitMs);
  QVERIFY(page->statusLabel()->text().contains(QStringLiteral("Epoch")));
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kWaitMs);
  QCOMPARE(page->chart()->points(), 3);
  QCOMPARE(page->progressBar()->value(), page->progressBar()->maximum());
  QVERIFY(!page->training());
  QCOMPARE(page->results()->rowCount(), 1);
  QCOMPARE(page->results()->item(0, kResultMethod)->data(Qt::UserRole).toString(),
           QStringLiteral("proposed"));
  QCOMPARE(page->results()->item(0, kResultRuns)->text(), QStringLiteral("1"));
  QCOMPARE(page->results()->item(0, kResultLabels)->text(), QStringLiteral("simulator"));
  bool ok = false;
  const QString rmse = page->results()->item(0, kResultRmse)->text();
  const double rmse_cm = rmse.section(QStringLiteral(" ± "), 0, 0).toDouble(&ok);
  QVERIFY2(ok && rmse_cm > 0.0, qPrintable(rmse));
  QCOMPARE(page->results()->item(0, kResultPaper)->text(),
           QStringLiteral("3.64 / 3.10 / 3.69 / 13.4"));
  QCOMPARE(page->runBox()->count(), 1);

  // A long run, cancelled after its first epoch: kept as cancelled, the page idle again.
  setTiny(page, 5000);
  QTest::mouseClick(page->startButton(), Qt::LeftButton);
  QVERIFY(page->training());
  QTRY_VERIFY_WITH_TIMEOUT(page->chart()->points() >= 1, kWaitMs);
  QVERIFY(page->cancelButton()->isEnabled());
  QTest::mouseClick(page->cancelButton(), Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, kWaitMs);
  QVERIFY(!page->training());
  QVERIFY(page->startButton()->isEnabled());
  QVERIFY(!page->cancelButton()->isEnabled());
  QVERIFY(page->statusLabel()->text().contains(QStringLiteral("Cancelled")));
  {
    const Study study = Study::open(path_);
    const auto runs = study.runs();
    QCOMPARE(static_cast<int>(runs.size()), 2);
    QCOMPARE(runs[0].status, RunStatus::Complete);
    QCOMPARE(runs[1].status, RunStatus::Cancelled);
  }
  // A cancelled run is not averaged into table 1.
  QCOMPARE(page->results()->item(0, kResultRuns)->text(), QStringLiteral("1"));

  // Figure 7: the complete run on a test take, real and generated partner, contact marked.
  page->runBox()->setCurrentIndex(0);
  QVERIFY(page->takeBox()->count() > 0);
  QSignalSpy ready(page, &TrainPage::playbackReady);
  QTest::mouseClick(page->showButton(), Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(ready.count(), 1, kWaitMs);
  QVERIFY(page->playbackFrames() > 10);
  QCOMPARE(page->timeline()->frameCount(), page->playbackFrames());
  QCOMPARE(static_cast<int>(page->timeline()->markers().size()), 2);
  const QImage image = page->view()->render(QSize(480, 360));
  QVERIFY(pixels_of(image,
                    SkeletonView::color(SkeletonView::Set::Primary, SkeletonView::Person::B)) > 20);
  QVERIFY(pixels_of(image, SkeletonView::color(SkeletonView::Set::Secondary,
                                               SkeletonView::Person::B)) > 20);
  page->timeline()->step(5);
  QVERIFY(pixels_of(page->view()->render(QSize(480, 360)),
                    SkeletonView::color(SkeletonView::Set::Secondary, SkeletonView::Person::B)) >
          20);
}

}  // namespace pairlab::studio::testing
