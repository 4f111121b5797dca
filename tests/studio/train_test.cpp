#include "tests/studio/train_test.h"

#include <QComboBox>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "app/studio/learning_curve_view.h"
#include "app/studio/loss_chart.h"
#include "app/studio/results_table.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/timeline.h"
#include "app/studio/train_page.h"
#include "dataset/study.h"
#include "tests/studio/pixels.h"
#include "tests/support/simulated_study.h"
#include "trainer/crossval.h"
#include "trainer/study_runs.h"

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

namespace {

// The words Qt Charts draws in a chart: titles, tick labels, the legend.
QStringList chartTexts(QChartView* view) {
  QStringList texts;
  for (QGraphicsItem* item : view->scene()->items()) {
    if (auto* text = dynamic_cast<QGraphicsTextItem*>(item); text && text->isVisible())
      texts << text->toPlainText();
    if (auto* text = dynamic_cast<QGraphicsSimpleTextItem*>(item); text && text->isVisible())
      texts << text->text();
  }
  return texts;
}

bool elided(const QString& text) {
  return text.contains(QChar(0x2026)) || text.contains(QStringLiteral("..."));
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
  // The fix is in the window (the Clips page, the Study menu), not a command to type.
  QVERIFY2(page->censusLabel()->text().contains(QStringLiteral("Clips page")) &&
               page->censusLabel()->text().contains(QStringLiteral("Study > Suggest contacts")) &&
               !page->censusLabel()->text().contains(QStringLiteral("pairlab ")),
           qPrintable(page->censusLabel()->text()));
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
  QVERIFY2(rmse.endsWith(QStringLiteral("\npaper 3.64")), qPrintable(rmse));
  QVERIFY2(page->results()->item(0, kResultConfiguration)->text().contains("3 epochs"),
           qPrintable(page->results()->item(0, kResultConfiguration)->text()));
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
  // The bar shows how far the run got, not 100 %.
  QVERIFY2(page->progressBar()->value() < page->progressBar()->maximum() / 2,
           qPrintable(QString::number(page->progressBar()->value())));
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
  page->tabs()->setCurrentIndex(1);
  QVERIFY(page->legend()->isVisible());
  QVERIFY(page->legend()->text().contains(QStringLiteral("B generated")));
  QVERIFY(page->legend()->text().contains(QStringLiteral("B real")));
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

void TrainTest::runsOfTwoConfigurationsAreTwoRowsReadableAt1280WithTheirCurves() {
  window_->resize(1280, 800);
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  page->labelsBox()->setCurrentIndex(page->labelsBox()->findData(QStringLiteral("simulator")));
  QSignalSpy finished(page, &TrainPage::runFinished);
  for (const int epochs : {2, 4}) {
    setTiny(page, epochs);
    QTest::mouseClick(page->startButton(), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), epochs == 2 ? 1 : 2, kWaitMs);
  }
  // One method, two configurations: two rows, each naming its epochs.
  QCOMPARE(page->results()->rowCount(), 2);
  QStringList configurations;
  for (int row = 0; row < 2; ++row) {
    QCOMPARE(page->results()->item(row, kResultRuns)->text(), QStringLiteral("1"));
    configurations << page->results()->item(row, kResultConfiguration)->text();
  }
  QVERIFY2(configurations[0].contains("2 epochs") && configurations[1].contains("4 epochs"),
           qPrintable(configurations.join(" | ")));

  // At 1280x800 the whole table fits its width: nothing to scroll to, no column squeezed.
  page->tabs()->setCurrentIndex(0);
  QTRY_COMPARE_WITH_TIMEOUT(window_->size(), QSize(1280, 800), kWaitMs);
  QCoreApplication::processEvents();
  QTableWidget* table = page->results();
  QCOMPARE(table->horizontalScrollBar()->maximum(), 0);
  for (int c = 0; c < kResultColumns; ++c) {
    const QString header = table->horizontalHeaderItem(c)->text();
    QVERIFY2(
        table->columnWidth(c) >= table->fontMetrics().horizontalAdvance(header.section(' ', 0, 0)),
        qPrintable(header));
  }
  const QString rmse = table->item(0, kResultRmse)->text().section('\n', 0, 0);
  QVERIFY2(table->columnWidth(kResultRmse) >= table->fontMetrics().horizontalAdvance(rmse),
           qPrintable(rmse));

  // A stored run's curve: picking the 2-epoch row shows its 2 points, read from the file.
  QSignalSpy shown(page, &TrainPage::curveShown);
  int two = configurations[0].contains("2 epochs") ? 0 : 1;
  table->selectRow(two);
  QTRY_VERIFY2_WITH_TIMEOUT(shown.count() >= 1 && page->chart()->points() == 2,
                            qPrintable(QStringLiteral("%1 curves shown, %2 points, run box %3")
                                           .arg(shown.count())
                                           .arg(page->chart()->points())
                                           .arg(page->runBox()->currentText())),
                            kWaitMs);
  table->selectRow(1 - two);
  QTRY_COMPARE_WITH_TIMEOUT(page->chart()->points(), 4, kWaitMs);
  const Study study = Study::open(path_);
  const auto runs = study.runs();
  QCOMPARE(trainer::run_loss_curve(study, runs.back().id).size(), std::size_t{4});
}

void TrainTest::learningCurveShowsTheStudysStoredCrossValidation() {
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  LearningCurveView* curve = page->learningCurve();
  QVERIFY(page->tabs()->indexOf(curve) >= 0);
  QVERIFY(curve->shown().empty());
  QVERIFY2(curve->hint()->text().contains("pairlab crossval"), qPrintable(curve->hint()->text()));

  // A cross-validation made elsewhere (the command line, another station) on the same file.
  std::vector<trainer::CrossvalRow> rows;
  {
    Study study = Study::open(path_);
    trainer::CrossvalRequest r;
    r.folds = 2;
    r.train_sizes = {2, 0};
    r.methods = {trainer::Method::Proposed, trainer::Method::Vogt};
    r.labels = annotate::LabelPolicy::from_code("simulator");
    r.hyper = [](trainer::Method m) {
      trainer::HyperParameters h = trainer::default_hyperparameters(m);
      h.hidden = 8;
      h.vogt_hidden = 8;
      h.epochs = 1;
      h.threads = 1;
      return h;
    };
    rows = trainer::run_crossval(study, r);
  }
  QCOMPARE(rows.size(), std::size_t{8});
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(path_.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  page->tabs()->setCurrentWidget(curve);

  // Two methods at two sizes: four points, each the mean of two folds with an interval.
  QCOMPARE(curve->experimentBox()->count(), 1);
  QVERIFY2(curve->experimentBox()->currentText().contains("2 folds"),
           qPrintable(curve->experimentBox()->currentText()));
  const auto expected = trainer::summarise(rows);
  QCOMPARE(curve->shown().size(), expected.size());
  QCOMPARE(curve->shown().size(), std::size_t{4});
  for (const auto& point : curve->shown()) {
    QCOMPARE(point.rmse_cm.n, 2);
    const auto same = std::find_if(expected.begin(), expected.end(), [&](const auto& e) {
      return e.method == point.method && e.size == point.size;
    });
    QVERIFY(same != expected.end());
    QCOMPARE(point.rmse_cm.mean, same->rmse_cm.mean);
  }
  // Drawn: a mean line per method in the legend, its points on the chart.
  int lines = 0;
  for (auto* series : curve->chartView()->chart()->series()) {
    auto* line = qobject_cast<QLineSeries*>(series);
    if (!line) continue;
    ++lines;
    QCOMPARE(line->count(), 2);
  }
  QCOMPARE(lines, 2);
  // The other metric redraws from the same runs.
  curve->metricBox()->setCurrentIndex(1);
  QVERIFY(curve->chartView()->chart()->axes(Qt::Vertical).front()->titleText().contains("hand"));
  // The proposed method's line is drawn in its colour.
  QVERIFY(pixels_of(curve->chartView()->grab().toImage(),
                    learningCurveColor(trainer::Method::Proposed)) > 20);
}

void TrainTest::formFollowsTheMethod() {
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  auto choose = [&](const char* code) {
    page->methodBox()->setCurrentIndex(page->methodBox()->findData(QString::fromLatin1(code)));
  };
  choose("vogt");
  QVERIFY(!page->fieldShown(page->hiddenBox()));
  QVERIFY(!page->fieldShown(page->layersBox()));
  QVERIFY(!page->fieldShown(page->weightAbsBox()));
  QVERIFY(page->fieldShown(page->vogtWindowBox()));
  QCOMPARE(page->hyperParameters().vogt_window,
           trainer::default_hyperparameters(trainer::Method::Vogt).vogt_window);
  page->vogtWindowBox()->setValue(7);
  QCOMPARE(page->hyperParameters().vogt_window, 7);
  choose("lstm-abs");
  QVERIFY(page->fieldShown(page->hiddenBox()));
  QVERIFY(!page->fieldShown(page->weightAbsBox()));  // one loss term
  QVERIFY(!page->fieldShown(page->vogtWindowBox()));
  choose("proposed");
  QVERIFY(page->fieldShown(page->layersBox()));
  QVERIFY(page->fieldShown(page->weightAbsBox()));
}

void TrainTest::ticksAndEtaReadAsAPersonWouldWrite() {
  // Epoch ticks are whole numbers; loss ticks round values.
  for (const int epochs : {2, 3, 5, 7, 40, 137}) {
    const double step = niceTickStep(epochs - 1, 6, true);
    QVERIFY2(step >= 1.0 && step == std::round(step), qPrintable(QString::number(step)));
    QVERIFY((epochs - 1) / step <= 7.0);
  }
  for (const double top : {0.0123, 1.53, 0.77, 42.0}) {
    const double step = niceTickStep(top, 5, false);
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
    QVERIFY2(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                 std::abs(mantissa - 5) < 1e-9,
             qPrintable(QString::number(step)));
    QVERIFY(top / step <= 6.0 && top / step >= 2.0);
  }
  LossChart chart;
  chart.addEpoch(1, 1.53, 1.60);
  chart.addEpoch(2, 0.9, 1.1);
  chart.addEpoch(3, 0.77, 0.95);
  QCOMPARE(chart.epochAxis()->tickInterval(), 1.0);
  QCOMPARE(chart.lossAxis()->tickInterval(), 0.5);
  QCOMPARE(chart.lossAxis()->max(), 2.0);
  // The page's chart before any run and as a run starts (no epoch yet), at both window sizes,
  // and a chart at its smallest: numbers on the loss axis, never elided to "…".
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  LossChart smallest;
  smallest.resize(400, smallest.minimumHeight());
  smallest.show();
  for (const QSize size : {QSize(1280, 800), QSize(1024, 700)}) {
    window_->resize(size);
    QTRY_COMPARE_WITH_TIMEOUT(window_->size(), size, kWaitMs);
    page->chart()->clear();
    for (LossChart* shown : {page->chart(), &smallest}) {
      QStringList labels;
      QTRY_VERIFY2_WITH_TIMEOUT(
          [&] {
            shown->grab();
            labels = chartTexts(shown);
            return std::none_of(labels.begin(), labels.end(), elided) &&
                   labels.contains(QStringLiteral("0.0")) && labels.contains(QStringLiteral("1.0"));
          }(),
          qPrintable(QStringLiteral("%1x%2, a chart %3 px high: %4")
                         .arg(size.width())
                         .arg(size.height())
                         .arg(shown->height())
                         .arg(labels.join(QStringLiteral(" | ")))),
          kWaitMs);
    }
  }
  // ETA: never "0 s" while epochs remain.
  QCOMPARE(TrainPage::etaText(0.3, 25, 40), QStringLiteral("under 1 s"));
  QCOMPARE(TrainPage::etaText(0.0, 40, 40), QStringLiteral("done"));
  QCOMPARE(TrainPage::etaText(75.0, 2, 40), QStringLiteral("1 min 15 s"));
}

void TrainTest::startAndTheStatusAreInViewWithoutScrolling() {
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  for (const QSize size : {QSize(1280, 800), QSize(1024, 700)}) {
    window_->resize(size);
    QTRY_COMPARE_WITH_TIMEOUT(window_->size(), size, kWaitMs);
    for (QWidget* w : std::initializer_list<QWidget*>{page->startButton(), page->cancelButton(),
                                                      page->progressBar(), page->statusLabel()}) {
      QVERIFY2(w->isVisible() && w->visibleRegion().boundingRect() == w->rect(),
               qPrintable(QStringLiteral("%1 at %2x%3: %4 of %5 px shown")
                              .arg(w->metaObject()->className())
                              .arg(size.width())
                              .arg(size.height())
                              .arg(w->visibleRegion().boundingRect().height())
                              .arg(w->height())));
    }
  }
}

}  // namespace pairlab::studio::testing
