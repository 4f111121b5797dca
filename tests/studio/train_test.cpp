#include "tests/studio/train_test.h"

#include <unistd.h>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSet>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QToolButton>
#include <QWheelEvent>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "app/studio/learning_curve_view.h"
#include "app/studio/loss_chart.h"
#include "app/studio/results_model.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/study_actions.h"
#include "app/studio/timeline.h"
#include "app/studio/train_page.h"
#include "dataset/split.h"
#include "dataset/study.h"
#include "formats/hdf5.h"
#include "tests/studio/modal.h"
#include "tests/studio/pixels.h"
#include "tests/studio/view_cell.h"
#include "tests/support/pairlab_process.h"
#include "tests/support/simulated_study.h"
#include "trainer/crossval.h"
#include "trainer/method.h"
#include "trainer/method_schema.h"
#include "trainer/method_type.h"
#include "trainer/model_file.h"
#include "trainer/report.h"
#include "trainer/study_runs.h"
#include "trainer/train_workspace.h"

namespace pairlab::studio::testing {
namespace {

constexpr int kWaitMs = 30000;

// A stored value as its JSON, lists too (a failure names what differs).
QString jsonText(const QJsonValue& value) {
  return QString::fromUtf8(QJsonDocument(QJsonArray{value}).toJson(QJsonDocument::Compact));
}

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
  QCOMPARE(page->results()->model()->rowCount(), 0);
  // The form starts from the trainer's measured defaults.
  QCOMPARE(page->hiddenBox()->value(),
           trainer::default_hyperparameters(trainer::method_from_code("proposed")).hidden);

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
  QCOMPARE(page->results()->model()->rowCount(), 1);
  QCOMPARE(cell(page->results(), 0, kResultMethod, Qt::UserRole), QStringLiteral("proposed"));
  QCOMPARE(cell(page->results(), 0, kResultRuns), QStringLiteral("1"));
  QCOMPARE(cell(page->results(), 0, kResultLabels), QStringLiteral("simulator"));
  bool ok = false;
  const QString rmse = cell(page->results(), 0, kResultRmse);
  const double rmse_cm = rmse.section(QStringLiteral(" ± "), 0, 0).toDouble(&ok);
  QVERIFY2(ok && rmse_cm > 0.0, qPrintable(rmse));
  QVERIFY2(rmse.endsWith(QStringLiteral("\npaper 3.64")), qPrintable(rmse));
  QVERIFY2(cell(page->results(), 0, kResultConfiguration).contains("3 epochs"),
           qPrintable(cell(page->results(), 0, kResultConfiguration)));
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
  QCOMPARE(cell(page->results(), 0, kResultRuns), QStringLiteral("1"));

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
  QCOMPARE(page->results()->model()->rowCount(), 2);
  QStringList configurations;
  for (int row = 0; row < 2; ++row) {
    QCOMPARE(cell(page->results(), row, kResultRuns), QStringLiteral("1"));
    configurations << cell(page->results(), row, kResultConfiguration);
  }
  QVERIFY2(configurations[0].contains("2 epochs") && configurations[1].contains("4 epochs"),
           qPrintable(configurations.join(" | ")));

  // At 1280x800 the whole table fits its width: nothing to scroll to, no column squeezed.
  page->tabs()->setCurrentIndex(0);
  QTRY_COMPARE_WITH_TIMEOUT(window_->size(), QSize(1280, 800), kWaitMs);
  QCoreApplication::processEvents();
  QTableView* table = page->results();
  QCOMPARE(table->horizontalScrollBar()->maximum(), 0);
  for (int c = 0; c < kResultColumns; ++c) {
    const QString header = table->model()->headerData(c, Qt::Horizontal).toString();
    QVERIFY2(
        table->columnWidth(c) >= table->fontMetrics().horizontalAdvance(header.section(' ', 0, 0)),
        qPrintable(header));
  }
  const QString rmse = cell(table, 0, kResultRmse).section('\n', 0, 0);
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
  QVERIFY(page->tabs()->indexOf(page->crossvalTab()) >= 0);
  QCOMPARE(curve->parentWidget(), page->crossvalTab());
  QVERIFY(curve->shown().empty());
  QVERIFY2(curve->hint()->text().contains("pairlab crossval"), qPrintable(curve->hint()->text()));

  // A cross-validation made elsewhere (the command line, another station) on the same file.
  std::vector<trainer::CrossvalRow> rows;
  {
    Study study = Study::open(path_);
    trainer::CrossvalRequest r;
    r.folds = 2;
    r.train_sizes = {2, 0};
    r.methods = {trainer::method_from_code("proposed"), trainer::method_from_code("vogt")};
    r.labels = annotate::LabelPolicy::from_code("simulator");
    r.hyper = [](trainer::Method m) {
      trainer::HyperParameters h = trainer::default_hyperparameters(m);
      h.hidden = 8;
      trainer::hyper_field("vogt_hidden")->set(h, 8);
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
  page->tabs()->setCurrentWidget(page->crossvalTab());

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
                    learningCurveColor(trainer::method_from_code("proposed"))) > 20);
}

// Queued by `pairlab crossval --jobs/--slurm` (here queue_crossval, the same call) and trained
// by `pairlab work` in another process: the tab counts the runs and draws each one that lands.
void TrainTest::aQueuedCrossValidationShowsItsCountsAndFillsInAsAWorkerStoresRuns() {
  {
    Study study = Study::open(path_);
    trainer::CrossvalRequest r;
    r.folds = 2;
    r.train_sizes = {2};
    r.methods = {trainer::method_from_code("proposed")};
    r.labels = annotate::LabelPolicy::from_code("simulator");
    r.hyper = [](trainer::Method m) {
      trainer::HyperParameters h = trainer::default_hyperparameters(m);
      h.hidden = 8;
      h.epochs = 1;
      h.threads = 1;
      return h;
    };
    QCOMPARE(trainer::queue_crossval(study, r).size(), std::size_t{2});
  }
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  LearningCurveView* curve = page->learningCurve();
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(path_.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  page->tabs()->setCurrentWidget(page->crossvalTab());
  QVERIFY(curve->queue()->isVisible());
  // The page reads the queue off the GUI thread: under load its first reading comes later.
  QTRY_COMPARE_WITH_TIMEOUT(curve->queue()->text(),
                            QStringLiteral("runs: 2 pending, 0 running, 0 done, 0 failed"),
                            kWaitMs);
  QTRY_VERIFY2_WITH_TIMEOUT(
      curve->experimentBox()->currentText().contains(QStringLiteral("0 of 2 runs done")),
      qPrintable(curve->experimentBox()->currentText()), kWaitMs);
  QVERIFY(curve->shown().empty());

  // A worker in another process trains one of them; the page reads it by itself.
  const auto work = test_support::run_pairlab("work " + path_.string() + " --runs 1");
  QVERIFY2(work.exit_code == 0, work.output.c_str());
  QTRY_COMPARE_WITH_TIMEOUT(curve->queue()->text(),
                            QStringLiteral("runs: 1 pending, 0 running, 1 done, 0 failed"),
                            kWaitMs);
  QTRY_VERIFY2_WITH_TIMEOUT(
      curve->experimentBox()->currentText().contains(QStringLiteral("1 of 2 runs done")),
      qPrintable(curve->experimentBox()->currentText()), kWaitMs);
  QTRY_COMPARE_WITH_TIMEOUT(curve->shown().size(), std::size_t{1}, kWaitMs);
  QCOMPARE(curve->shown().front().rmse_cm.n, 1);
}

void TrainTest::formFollowsTheMethod() {
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  auto choose = [&](const char* code) {
    page->methodBox()->setCurrentIndex(page->methodBox()->findData(QString::fromLatin1(code)));
  };
  choose("vogt");
  QVERIFY(page->fieldShown(page->vogtWindowBox()));
  QVERIFY(page->fieldShown(page->epochsBox()));
  // Its network is its own: the LSTM's size is not offered for it.
  QVERIFY(!page->fieldShown(page->hiddenBox()));
  QVERIFY(!page->fieldShown(page->layersBox()));
  QCOMPARE(trainer::hyper_value(page->hyperParameters(), "vogt_window"),
           trainer::hyper_value(trainer::default_hyperparameters(trainer::method_from_code("vogt")),
                                "vogt_window"));
  page->vogtWindowBox()->setValue(7);
  QCOMPARE(trainer::hyper_value(page->hyperParameters(), "vogt_window"), 7.0);
  choose("lstm-abs");
  // The conventional method's own entries are its alone, and choosing another method starts
  // from that method's defaults.
  QVERIFY(!page->fieldShown(page->vogtWindowBox()));
  QVERIFY(page->fieldShown(page->hiddenBox()));
  QVERIFY(!page->fieldShown(page->weightAbsBox()));  // one loss term
  QCOMPARE(
      trainer::hyper_value(page->hyperParameters(), "vogt_window"),
      trainer::hyper_value(trainer::default_hyperparameters(trainer::method_from_code("lstm-abs")),
                           "vogt_window"));
  choose("proposed");
  QVERIFY(page->fieldShown(page->layersBox()));
  QVERIFY(page->fieldShown(page->weightAbsBox()));
}

// Every entry of the library's schema has its row, shown for the methods that use it, with the
// schema's label, range and help, holding the method's defaults.
void TrainTest::everySchemaEntryOfEachMethodHasItsWidgetWithTheLibrarysRange() {
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  QCOMPARE(page->methodBox()->count(), static_cast<int>(trainer::method_table().size()));
  for (const trainer::MethodType* type : trainer::method_table()) {
    const QString code = QString::fromStdString(type->code());
    page->methodBox()->setCurrentIndex(page->methodBox()->findData(code));
    const auto defaults = trainer::default_hyperparameters(trainer::method_from_code(type->code()));
    // What the form gives a run is exactly the method's defaults until a value is changed.
    QCOMPARE(page->hyperParameters().to_json(), defaults.to_json());
    for (const trainer::HyperField& f : trainer::hyper_schema()) {
      const QString what = code + QStringLiteral(" ") + QString::fromStdString(f.name);
      QWidget* w = page->fieldWidget(f.name);
      QVERIFY2(w, qPrintable(what));
      QCOMPARE(page->fieldShown(w), f.shared() ? type->uses(f.name) : f.owner == type->code());
      QVERIFY2(w->toolTip().contains(QString::fromStdString(f.help)), qPrintable(what));
      QVERIFY2(w->toolTip().contains(QString::fromStdString(f.flag())), qPrintable(what));
      if (auto* label = qobject_cast<QLabel*>(page->formLayout()->labelForField(w)))
        QCOMPARE(label->text(), QString::fromStdString(f.label));
      else
        QFAIL(qPrintable(what + QStringLiteral(": no label")));
      const double value = f.value(defaults);
      switch (f.kind) {
        case trainer::FieldKind::Whole: {
          auto* box = qobject_cast<QSpinBox*>(w);
          QVERIFY2(box, qPrintable(what));
          QCOMPARE(box->minimum(), static_cast<int>(f.low));
          QCOMPARE(box->maximum(), static_cast<int>(f.high));
          QCOMPARE(box->value(), static_cast<int>(value));
          break;
        }
        case trainer::FieldKind::Seed:
        case trainer::FieldKind::Real: {
          auto* box = qobject_cast<QDoubleSpinBox*>(w);
          QVERIFY2(box, qPrintable(what));
          // A closed end is the bound itself; an open one the nearest value shown inside it.
          const double unit = std::pow(10.0, -box->decimals());
          QCOMPARE(box->minimum(), f.low_open ? f.low + unit : f.low);
          QCOMPARE(box->maximum(), f.high_open ? f.high - unit : f.high);
          QVERIFY2(f.in_range(box->minimum()) && f.in_range(box->maximum()), qPrintable(what));
          QVERIFY2(std::abs(box->value() - value) <= unit / 2, qPrintable(what));
          break;
        }
        case trainer::FieldKind::Flag: {
          auto* box = qobject_cast<QCheckBox*>(w);
          QVERIFY2(box, qPrintable(what));
          QCOMPARE(box->isChecked(), value != 0.0);
          break;
        }
      }
    }
  }
}

// At each bound of each entry the method uses, the value reaches the run; past it the widget
// does not take it (typed or set), so the form never holds what `pairlab train` refuses.
void TrainTest::aValueAtTheBoundIsTakenAndOnePastItCannotBeEntered() {
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  for (const trainer::MethodType* type : trainer::method_table()) {
    page->methodBox()->setCurrentIndex(
        page->methodBox()->findData(QString::fromStdString(type->code())));
    for (const trainer::HyperField& f : trainer::hyper_schema()) {
      if (!(f.shared() ? type->uses(f.name) : f.owner == type->code())) continue;
      const QString what = QString::fromStdString(type->code() + " " + f.name);
      QWidget* w = page->fieldWidget(f.name);
      if (auto* box = qobject_cast<QSpinBox*>(w)) {
        for (const int bound : {box->minimum(), box->maximum()}) {
          box->setValue(bound);
          QCOMPARE(f.value(page->hyperParameters()), static_cast<double>(bound));
          box->setValue(bound == box->minimum() ? bound - 1 : bound + 1);
          QCOMPARE(box->value(), bound);
          QCOMPARE(f.value(page->hyperParameters()), static_cast<double>(bound));
        }
      } else if (auto* box = qobject_cast<QDoubleSpinBox*>(w)) {
        const double unit = std::pow(10.0, -box->decimals());
        for (const double bound : {box->minimum(), box->maximum()}) {
          box->setValue(bound);
          const double held = f.value(page->hyperParameters());
          QVERIFY2(f.in_range(held) && std::abs(held - bound) <= bound * 1e-6 + 1e-12,
                   qPrintable(what));
          box->setValue(bound == box->minimum() ? bound - unit : bound + unit);
          QCOMPARE(box->value(), bound);
        }
      }
    }
  }
  // Typed: the last digit past the range is not entered.
  page->methodBox()->setCurrentIndex(page->methodBox()->findData(QStringLiteral("vogt")));
  auto* pca = qobject_cast<QSpinBox*>(page->fieldWidget("vogt_pca_input"));
  QVERIFY(pca);
  pca->setFocus();
  pca->selectAll();
  QTest::keyClicks(pca, QStringLiteral("40960"));
  QTest::keyClick(pca, Qt::Key_Enter);
  QVERIFY2(pca->value() <= 4096, qPrintable(QString::number(pca->value())));
  QCOMPARE(trainer::hyper_value(page->hyperParameters(), "vogt_pca_input"),
           static_cast<double>(pca->value()));
  // The rule across fields is the library's and refuses Start, naming it.
  page->methodBox()->setCurrentIndex(page->methodBox()->findData(QStringLiteral("proposed")));
  page->labelsBox()->setCurrentIndex(page->labelsBox()->findData(QStringLiteral("simulator")));
  qobject_cast<QDoubleSpinBox*>(page->fieldWidget("w_rel"))->setValue(0.0);
  page->weightAbsBox()->setValue(0.0);
  const auto runs = Study::open(path_).runs().size();
  QTest::mouseClick(page->startButton(), Qt::LeftButton);
  QVERIFY(!page->training());
  QVERIFY2(page->statusLabel()->text().contains(QStringLiteral("loss weights")),
           qPrintable(page->statusLabel()->text()));
  QCOMPARE(Study::open(path_).runs().size(), runs);
  auto* box = page->findChild<QMessageBox*>(QStringLiteral("errorBox"));
  QVERIFY(box);
  QVERIFY2(box->text().contains(QStringLiteral("loss weights")), qPrintable(box->text()));
  box->close();
}

// The same run asked for by the form and by `pairlab train` with the same flags stores the same
// hyper-parameters, byte for byte.
void TrainTest::aRunFromTheFormStoresTheHyperParametersOfPairlabTrainWithTheSameFlags() {
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  page->methodBox()->setCurrentIndex(page->methodBox()->findData(QStringLiteral("vogt")));
  page->labelsBox()->setCurrentIndex(page->labelsBox()->findData(QStringLiteral("simulator")));
  page->epochsBox()->setValue(2);
  page->patienceBox()->setValue(2);
  page->seedBox()->setValue(4294967295.0);
  page->vogtWindowBox()->setValue(7);
  qobject_cast<QSpinBox*>(page->fieldWidget("vogt_hidden"))->setValue(16);
  qobject_cast<QSpinBox*>(page->fieldWidget("threads"))->setValue(1);
  qobject_cast<QDoubleSpinBox*>(page->fieldWidget("learning_rate"))->setValue(0.0125);
  qobject_cast<QDoubleSpinBox*>(page->fieldWidget("weight_decay"))->setValue(0.001);
  // Vogt's default is off: a field left at its default is not given, one the user changes is
  // (it then holds at any size of study, as the flag does).
  qobject_cast<QCheckBox*>(page->fieldWidget("augment"))->setChecked(true);
  QSignalSpy finished(page, &TrainPage::runFinished);
  QTest::mouseClick(page->startButton(), Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kWaitMs);
  const auto cli = test_support::run_pairlab(
      "train " + path_.string() +
      " --split main --method vogt --labels simulator --epochs 2 --patience 2 --seed 4294967295"
      " --vogt-window 7 --vogt-hidden 16 --threads 1 --lr 0.0125 --weight-decay 0.001"
      " --augment on");
  QVERIFY2(cli.exit_code == 0, cli.output.c_str());
  const auto runs = Study::open(path_).runs();
  QCOMPARE(runs.size(), std::size_t{2});
  QCOMPARE(runs[0].method, std::string("vogt"));
  QCOMPARE(runs[1].method, std::string("vogt"));
  QVERIFY2(runs[0].hyperparameters.find("\"vogt_window\":7") != std::string::npos,
           runs[0].hyperparameters.c_str());
  // Key by key first, so a failure names the field that differs.
  const QJsonObject form =
      QJsonDocument::fromJson(QByteArray::fromStdString(runs[0].hyperparameters)).object();
  const QJsonObject program =
      QJsonDocument::fromJson(QByteArray::fromStdString(runs[1].hyperparameters)).object();
  QCOMPARE(form.keys(), program.keys());
  for (const QString& key : form.keys())
    QVERIFY2(form.value(key) == program.value(key),
             qPrintable(key + QStringLiteral(": form ") + jsonText(form.value(key)) +
                        QStringLiteral(", pairlab train ") + jsonText(program.value(key))));
  QCOMPARE(QString::fromStdString(runs[0].hyperparameters),
           QString::fromStdString(runs[1].hyperparameters));
}

// The fields a study's size decides (augmentation, clip repetition, the contact terms) show the
// value the run will use: here the small-study limit is set to 2 takes, so the study's training
// takes make it large and the form says augmentation off and one pass, with why beside them;
// the run stores exactly that, as `pairlab train` with the same flags does. A field the user
// then sets holds, as its flag does.
void TrainTest::onAStudyThatIsNotSmallTheFormShowsAndTheRunStoresTheLargeStudyValues() {
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  QSignalSpy counted(page, &TrainPage::censusReady);
  page->labelsBox()->setCurrentIndex(page->labelsBox()->findData(QStringLiteral("simulator")));
  QTRY_VERIFY_WITH_TIMEOUT(counted.count() >= 1, kWaitMs);
  const QString takes = QString::number(Study::open(path_).find_split("main")->train.size());
  QTRY_VERIFY_WITH_TIMEOUT(
      page->censusLabel()->text().startsWith(takes + QStringLiteral(" of ") + takes), kWaitMs);
  auto* augment = qobject_cast<QCheckBox*>(page->fieldWidget("augment"));
  auto* epoch_clips = qobject_cast<QSpinBox*>(page->fieldWidget("epoch_clips"));
  const auto label_of = [page](QWidget* field) {
    return qobject_cast<QLabel*>(page->formLayout()->labelForField(field))->text();
  };
  // A small study: the proposed method's small-study defaults, nothing to say.
  QVERIFY(augment->isChecked());
  QCOMPARE(epoch_clips->value(), 96);
  QCOMPARE(label_of(augment), QStringLiteral("Augmentation"));

  qobject_cast<QSpinBox*>(page->fieldWidget("small_data_takes"))->setValue(2);
  QVERIFY(!augment->isChecked());
  QCOMPARE(epoch_clips->value(), 0);
  QCOMPARE(label_of(augment),
           QStringLiteral("Augmentation (") + takes + QStringLiteral(" training takes: off)"));
  QVERIFY2(label_of(epoch_clips).endsWith(takes + QStringLiteral(" training takes: 0)")),
           qPrintable(label_of(epoch_clips)));
  QVERIFY2(augment->toolTip().startsWith(takes + QStringLiteral(" training takes are not a small "
                                                                "study (small study below 2")),
           qPrintable(augment->toolTip()));

  setTiny(page, 2);
  QSignalSpy finished(page, &TrainPage::runFinished);
  QTest::mouseClick(page->startButton(), Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kWaitMs);
  const auto cli = test_support::run_pairlab(
      "train " + path_.string() +
      " --split main --labels simulator --small-data-takes 2 --hidden 8 --epochs 2 --batch 4"
      " --patience 2");
  QVERIFY2(cli.exit_code == 0, cli.output.c_str());
  const auto runs = Study::open(path_).runs();
  QCOMPARE(runs.size(), std::size_t{2});
  const QJsonObject form =
      QJsonDocument::fromJson(QByteArray::fromStdString(runs[0].hyperparameters)).object();
  QCOMPARE(form.value(QStringLiteral("augment")).toBool(true), augment->isChecked());
  QCOMPARE(form.value(QStringLiteral("epoch_clips")).toInt(-1), epoch_clips->value());
  QCOMPARE(QString::fromStdString(runs[0].hyperparameters),
           QString::fromStdString(runs[1].hyperparameters));

  // Set by the user, augmentation holds on this study too, and says nothing more.
  augment->setChecked(true);
  QCOMPARE(label_of(augment), QStringLiteral("Augmentation"));
  QVERIFY(trainer::for_training_set(trainer::method_from_code("proposed"), page->hyperParameters(),
                                    takes.toInt())
              .augment);
  QCOMPARE(epoch_clips->value(), 0);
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

namespace pairlab::studio::testing {
namespace {

// Runs made in the file, as the command line or another station makes them: tiny, one thread.
Id trainInFile(const std::filesystem::path& path, const std::string& split, unsigned seed,
               int epochs = 1) {
  Study study = Study::open(path);
  trainer::RunRequest r;
  r.split = split;
  r.method = trainer::method_from_code("proposed");
  r.hyper = trainer::default_hyperparameters(r.method);
  r.hyper.hidden = 8;
  r.hyper.epochs = epochs;
  r.hyper.patience = epochs;
  r.hyper.batch = 4;
  r.hyper.threads = 1;
  r.hyper.seed = seed;
  r.labels = annotate::LabelPolicy::from_code("simulator");
  return trainer::train_run(study, r).run_id;
}

void addSplit(const std::filesystem::path& path, const std::string& name, unsigned seed) {
  Study study = Study::open(path);
  write_split(study, SplitOptions{name, SplitKind::Stratified, seed, 0.25});
}

void reopen(MainWindow& window, const std::filesystem::path& path) {
  QSignalSpy opened(&window, &MainWindow::studyOpened);
  window.openStudy(QString::fromStdString(path.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
}

void wheel(QWidget* over, int steps) {
  const QPointF at(over->width() / 2.0, over->height() / 2.0);
  QWheelEvent event(at, over->mapToGlobal(at), QPoint(), QPoint(0, 120 * steps), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(over, &event);
}

// Lets the layouts follow what changed (a status text, a button's state).
void settle() {
  for (int k = 0; k < 3; ++k) {
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    QCoreApplication::processEvents();
  }
}

QMessageBox* errorBox(QWidget* window) {
  for (auto* box : window->findChildren<QMessageBox*>(QStringLiteral("errorBox")))
    if (box->isVisible()) return box;
  return nullptr;
}

}  // namespace

void TrainTest::wheelOverTheFormScrollsItAndChangesNoValue() {
  window_->resize(1024, 700);
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  QTRY_COMPARE_WITH_TIMEOUT(window_->size(), QSize(1024, 700), kWaitMs);
  QScrollBar* bar = page->formScroll()->verticalScrollBar();
  QTRY_VERIFY2_WITH_TIMEOUT(bar->maximum() > 0, "the form fits: nothing to scroll", kWaitMs);
  page->startButton()->setFocus();
  const int hidden = page->hiddenBox()->value();
  const int epochs = page->epochsBox()->value();
  const int method = page->methodBox()->currentIndex();
  const int labels = page->labelsBox()->currentIndex();
  // Scrolling down over the fields as a user scrolls the form: the form moves, no value does.
  for (QWidget* over : std::initializer_list<QWidget*>{page->methodBox(), page->labelsBox(),
                                                       page->hiddenBox(), page->epochsBox()}) {
    bar->setValue(0);
    wheel(over, -1);
    QVERIFY2(bar->value() > 0, qPrintable(over->objectName() + " kept the wheel"));
  }
  QCOMPARE(page->hiddenBox()->value(), hidden);
  QCOMPARE(page->epochsBox()->value(), epochs);
  QCOMPARE(page->methodBox()->currentIndex(), method);
  QCOMPARE(page->labelsBox()->currentIndex(), labels);
  // The wheel never gives a field the focus; a click or Tab does, and then the wheel steps it.
  QVERIFY(!page->hiddenBox()->hasFocus());
  QCOMPARE(page->hiddenBox()->focusPolicy(), Qt::StrongFocus);
  QCOMPARE(page->methodBox()->focusPolicy(), Qt::StrongFocus);
  windowManagerReactivates(window_.get());
  page->hiddenBox()->setFocus(Qt::MouseFocusReason);
  QTRY_VERIFY_WITH_TIMEOUT(page->hiddenBox()->hasFocus(), kWaitMs);
  const int scrolled = bar->value();
  wheel(page->hiddenBox(), -1);
  QCOMPARE(page->hiddenBox()->value(), hidden - 1);
  QCOMPARE(bar->value(), scrolled);
}

void TrainTest::tableOneGroupsBySplitAndCountsSeedsNotRuns() {
  addSplit(path_, "other", 9);
  trainInFile(path_, "main", 1);
  // The same command again: the same seed, not a second one.
  const Id newest_on_main = trainInFile(path_, "main", 1);
  const Id on_other = trainInFile(path_, "other", 1);  // the run list starts on the newest run
  reopen(*window_, path_);
  window_->resize(1280, 800);
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  page->tabs()->setCurrentIndex(0);
  QTableView* table = page->results();
  QCOMPARE(table->model()->rowCount(), 2);
  QCOMPARE(table->model()->headerData(kResultSplit, Qt::Horizontal).toString(),
           QStringLiteral("split"));
  // Grouped by split (main was made first), each row naming its split.
  QCOMPARE(cell(table, 0, kResultSplit), QStringLiteral("main"));
  QCOMPARE(cell(table, 1, kResultSplit), QStringLiteral("other"));
  QCOMPARE(cell(table, 0, kResultRuns), QStringLiteral("2 runs, 1 seed"));
  QVERIFY(cell(table, 0, kResultRuns, Qt::ToolTipRole).contains(QStringLiteral("distinct seeds")));
  QCOMPARE(cell(table, 1, kResultRuns), QStringLiteral("1"));
  QCOMPARE(cell(table, 1, kResultRuns, Qt::ToolTipRole), QString());  // nothing to explain
  for (int row = 0; row < 2; ++row) {
    for (int c = kResultRmse; c < kResultJerk; ++c) {
      const QString text = cell(table, row, c).section('\n', 0, 0);
      QVERIFY2(text.endsWith(QStringLiteral(" ± —")), qPrintable(text));  // one seed: no spread
    }
  }
  // The split column costs no horizontal scroll at 1280 px.
  QTRY_COMPARE_WITH_TIMEOUT(window_->size(), QSize(1280, 800), kWaitMs);
  settle();
  QCOMPARE(table->horizontalScrollBar()->maximum(), 0);
  QVERIFY(table->columnWidth(kResultRuns) >=
          table->fontMetrics().horizontalAdvance(cell(table, 0, kResultRuns)));

  // Clicking a row picks its newest run: the run list and the chart follow.
  QCOMPARE(page->runBox()->currentData().toLongLong(), on_other);
  QSignalSpy shown(page, &TrainPage::curveShown);
  const QRect main_row = table->visualRect(table->model()->index(0, kResultRuns));
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, main_row.center());
  QTRY_VERIFY_WITH_TIMEOUT(shown.count() >= 1, kWaitMs);
  QCOMPARE(page->runBox()->currentData().toLongLong(), newest_on_main);
  QCOMPARE(page->workspace().selected_run(), std::optional<Id>(newest_on_main));
  QCOMPARE(page->chart()->points(), 1);  // its one epoch, read from the file
}

void TrainTest::splitDialogOpensWithTheFocusInName() {
  bool shown = false, inName = false;
  QString focused = QStringLiteral("nothing");
  whenDialog(QStringLiteral("splitDialog"), [&](QDialog* d) {
    shown = true;
    QWidget* focus = d->focusWidget();
    inName = focus && focus == d->findChild<QLineEdit*>(QStringLiteral("name"));
    if (focus) focused = focus->objectName() + " (" + focus->metaObject()->className() + ")";
    d->reject();
  });
  window_->findChild<QAction*>(QStringLiteral("splitAction"))->trigger();
  QTRY_VERIFY_WITH_TIMEOUT(shown, kWaitMs);
  QVERIFY2(inName, qPrintable(QStringLiteral("focus in ") + focused));
  QTRY_VERIFY_WITH_TIMEOUT(!QApplication::activeModalWidget(), kWaitMs);
  QCOMPARE(Study::open(path_).splits().size(), std::size_t{1});  // cancelled: nothing made
}

void TrainTest::anUnusedSplitIsDeletedAndOneWithRunsIsKept() {
  addSplit(path_, "1", 4);  // made by accident
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  page->reloadSplits();
  QCOMPARE(page->splitBox()->count(), 2);
  const auto answerYes = [] {
    whenModal([](QWidget* w) { return w->objectName() == QStringLiteral("deleteSplitQuestion"); },
              [](QWidget* w) { qobject_cast<QMessageBox*>(w)->button(QMessageBox::Yes)->click(); });
  };
  QSignalSpy deleted(page, &TrainPage::splitDeleted);
  page->splitBox()->setCurrentIndex(page->splitBox()->findData(QStringLiteral("1")));
  QVERIFY(page->deleteSplitButton()->isEnabled());
  answerYes();
  QTest::mouseClick(page->deleteSplitButton(), Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(deleted.count(), 1, kWaitMs);
  QCOMPARE(page->splitBox()->count(), 1);
  QCOMPARE(page->splitBox()->findData(QStringLiteral("1")), -1);
  QVERIFY(!errorBox(window_.get()));
  {
    const Study study = Study::open(path_);
    QVERIFY(!study.find_split("1"));
    QCOMPARE(study.takes().size(), std::size_t{12});  // the takes stay
  }

  // A split a run was trained on is kept, and the refusal names the run.
  const Id run = trainInFile(path_, "main", 1);
  page->reloadSplits();
  page->splitBox()->setCurrentIndex(page->splitBox()->findData(QStringLiteral("main")));
  answerYes();
  QTest::mouseClick(page->deleteSplitButton(), Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(deleted.count(), 2, kWaitMs);
  QMessageBox* box = nullptr;
  QTRY_VERIFY_WITH_TIMEOUT((box = errorBox(window_.get())) != nullptr, kWaitMs);
  QVERIFY2(box->text().contains(
               QStringLiteral("split 'main' is kept: 1 training run uses it (#%1)").arg(run)),
           qPrintable(box->text()));
  box->close();
  QCOMPARE(page->splitBox()->findData(QStringLiteral("main")), 0);
  const Study study = Study::open(path_);
  QVERIFY(study.find_split("main"));
  QCOMPARE(study.run(run).split_id, study.find_split("main")->id);
}

void TrainTest::startAndCancelStayPutThroughARun() {
  for (const QSize size : {QSize(1280, 800), QSize(1024, 700)}) {
    window_->resize(size);
    QVERIFY(window_->showPage(QStringLiteral("train")));
    auto* page = window_->page<TrainPage>(QStringLiteral("train"));
    QTRY_COMPARE_WITH_TIMEOUT(window_->size(), size, kWaitMs);
    page->labelsBox()->setCurrentIndex(page->labelsBox()->findData(QStringLiteral("simulator")));
    settle();
    const auto where = [&](QWidget* w) { return w->mapTo(window_.get(), QPoint(0, 0)); };
    const QPoint start = where(page->startButton()), cancel = where(page->cancelButton());
    // What moved, or nothing.
    const auto moved = [&](const char* when) -> QString {
      settle();
      if (where(page->startButton()) == start && where(page->cancelButton()) == cancel) return {};
      return QStringLiteral("%1 at %2x%3: Start moved from y %4 to %5 (status: %6)")
          .arg(QLatin1String(when))
          .arg(size.width())
          .arg(size.height())
          .arg(start.y())
          .arg(where(page->startButton()).y())
          .arg(page->statusLabel()->text());
    };
    QString problem;
    QSignalSpy finished(page, &TrainPage::runFinished);
    setTiny(page, 2);
    QTest::mouseClick(page->startButton(), Qt::LeftButton);
    QVERIFY2((problem = moved("while the clips load")).isEmpty(), qPrintable(problem));
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kWaitMs);
    QVERIFY(page->statusLabel()->text().contains(QStringLiteral("complete")));
    QVERIFY2((problem = moved("after a run")).isEmpty(), qPrintable(problem));
    setTiny(page, 5000);
    QTest::mouseClick(page->startButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(page->statusLabel()->text().contains(QStringLiteral("Epoch")),
                             kWaitMs);
    QVERIFY2((problem = moved("during the epochs")).isEmpty(), qPrintable(problem));
    QTest::mouseClick(page->cancelButton(), Qt::LeftButton);
    QVERIFY2((problem = moved("while cancelling")).isEmpty(), qPrintable(problem));
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, kWaitMs);
    QVERIFY(page->statusLabel()->text().contains(QStringLiteral("Cancelled")));
    QVERIFY2((problem = moved("after a cancel")).isEmpty(), qPrintable(problem));
  }
}

void TrainTest::crossValidationRunsFromThePageIntoTheLearningCurve() {
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  page->tabs()->setCurrentWidget(page->crossvalTab());
  QVERIFY(page->learningCurve()->isVisible());
  page->labelsBox()->setCurrentIndex(page->labelsBox()->findData(QStringLiteral("simulator")));
  setTiny(page, 1);
  page->crossvalFoldsBox()->setValue(2);
  page->crossvalAugmentBox()->setCurrentIndex(
      page->crossvalAugmentBox()->findData(QStringLiteral("off")));
  page->crossvalMethodBox(trainer::method_from_code("vogt"))->setChecked(false);
  QVERIFY(page->crossvalMethodBox(trainer::method_from_code("proposed"))->isChecked());
  QSignalSpy finished(page, &TrainPage::crossvalFinished);

  // Sizes that are not numbers of takes: said, and nothing starts.
  page->crossvalSizesEdit()->setText(QStringLiteral("2,x"));
  QTest::mouseClick(page->crossvalStartButton(), Qt::LeftButton);
  QVERIFY(!page->crossvalRunning());
  QVERIFY2(page->crossvalStatusLabel()->text().contains(QStringLiteral("'x' is not a number")),
           qPrintable(page->crossvalStatusLabel()->text()));
  QMessageBox* box = nullptr;
  QTRY_VERIFY_WITH_TIMEOUT((box = errorBox(window_.get())) != nullptr, kWaitMs);
  box->close();
  QVERIFY(Study::open(path_).runs().empty());

  // Two folds, two sizes, one method: four stored runs, drawn as two points of two folds.
  page->crossvalSizesEdit()->setText(QStringLiteral("2,all"));
  QTest::mouseClick(page->crossvalStartButton(), Qt::LeftButton);
  QVERIFY(page->crossvalRunning());
  QVERIFY(!page->startButton()->isEnabled());  // one job on the two cores at a time
  QVERIFY(page->crossvalCancelButton()->isEnabled());
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kWaitMs * 4);
  QVERIFY(!errorBox(window_.get()));
  QCOMPARE(page->crossvalStatusLabel()->text(),
           QStringLiteral("Cross-validation done: 4 runs over 2 folds, seed %1.")
               .arg(page->seedBox()->value()));
  QCOMPARE(page->crossvalProgressBar()->value(), page->crossvalProgressBar()->maximum());
  QVERIFY(page->startButton()->isEnabled());
  LearningCurveView* curve = page->learningCurve();
  QCOMPARE(curve->experimentBox()->count(), 1);
  QVERIFY2(curve->experimentBox()->currentText().contains(QStringLiteral("2 folds")),
           qPrintable(curve->experimentBox()->currentText()));
  QCOMPARE(curve->shown().size(), std::size_t{2});
  for (const auto& point : curve->shown()) {
    QCOMPARE(point.method, trainer::method_from_code("proposed"));
    QCOMPARE(point.rmse_cm.n, 2);
  }
  {
    const Study study = Study::open(path_);
    const auto stored = trainer::stored_crossvals(study);
    QCOMPARE(stored.size(), std::size_t{1});
    QCOMPARE(stored.front().rows.size(), std::size_t{4});
  }
  // The folds' runs are the learning curve's, not rows of table 1.
  QCOMPARE(page->results()->model()->rowCount(), 0);

  // A long one, cancelled during its first run: the page says so and is idle again.
  setTiny(page, 5000);
  page->seedBox()->setValue(page->seedBox()->value() + 1);
  QTest::mouseClick(page->crossvalStartButton(), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(
      page->crossvalStatusLabel()->text().startsWith(QStringLiteral("run 1 of 4")), kWaitMs);
  QTest::mouseClick(page->crossvalCancelButton(), Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, kWaitMs);
  QVERIFY2(page->crossvalStatusLabel()->text().contains(QStringLiteral("cancelled")),
           qPrintable(page->crossvalStatusLabel()->text()));
  QVERIFY(!page->crossvalRunning());
  QVERIFY(page->crossvalStartButton()->isEnabled());
  QVERIFY(!page->crossvalCancelButton()->isEnabled());
  const auto runs = Study::open(path_).runs();
  QCOMPARE(runs.size(), std::size_t{5});
  QCOMPARE(runs.back().status, RunStatus::Cancelled);
}

void TrainTest::modelsAreToldApartBySplitLabelsEpochsAndRmse() {
  addSplit(path_, "other", 9);
  trainInFile(path_, "main", 1, 2);
  trainInFile(path_, "other", 1, 2);
  trainInFile(path_, "main", 1, 3);
  reopen(*window_, path_);
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  const auto check = [](QComboBox* box, const char* where) {
    QCOMPARE(box->count(), 3);
    QStringList texts;
    for (int i = 0; i < box->count(); ++i) texts << box->itemText(i);
    QCOMPARE(static_cast<int>(QSet<QString>(texts.begin(), texts.end()).size()), 3);
    const QStringList expected = {QStringLiteral("on main · labels simulator · 2 epochs · RMSE "),
                                  QStringLiteral("on other · labels simulator · 2 epochs · RMSE "),
                                  QStringLiteral("on main · labels simulator · 3 epochs · RMSE ")};
    for (int i = 0; i < 3; ++i) {
      QVERIFY2(texts[i].contains(expected[i]) && texts[i].contains(QStringLiteral(" cm · seed 1")),
               qPrintable(QStringLiteral("%1: %2").arg(QLatin1String(where), texts[i])));
    }
  };
  check(page->runBox(), "Train page");
  QVERIFY(window_->showPage(QStringLiteral("live")));
  auto* models = window_->findChild<QComboBox*>(QStringLiteral("liveModelBox"));
  QVERIFY(models);
  QTRY_COMPARE_WITH_TIMEOUT(models->count(), 3, kWaitMs);
  check(models, "Live page");
  QVERIFY(models->itemText(0).startsWith(QStringLiteral("model ")));
}

void TrainTest::exportDialogWritesHdf5() {
  const std::filesystem::path out = path_.parent_path() / "export-hdf5";
  std::filesystem::remove_all(out);
  QStringList offered;
  whenDialog(QStringLiteral("exportDialog"), [&](QDialog* d) {
    auto* format = d->findChild<QComboBox*>(QStringLiteral("format"));
    for (int i = 0; i < format->count(); ++i) offered << format->itemData(i).toString();
    format->setCurrentIndex(format->findData(QStringLiteral("hdf5")));
    d->findChild<QLineEdit*>(QStringLiteral("path"))->setText(QString::fromStdString(out.string()));
  });
  QSignalSpy done(window_->actions(), &StudyActions::done);
  window_->findChild<QAction*>(QStringLiteral("exportAction"))->trigger();
  QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, kWaitMs);
  // Every format of `pairlab export --format`, HDF5 among them.
  QCOMPARE(offered, exportFormats());
  QVERIFY(offered.contains(QStringLiteral("hdf5")));
  QVERIFY2(done.front().front().toString().contains(QStringLiteral("HDF5")),
           qPrintable(done.front().front().toString()));
  QVERIFY(std::filesystem::is_regular_file(out / formats::kHdf5File));
  QVERIFY(std::filesystem::file_size(out / formats::kHdf5File) > 1000);
}

// The form's "Start from model": the run starts from the file's weights, stores which file it
// was, and the run list and table 1 say so.
void TrainTest::aRunStartedFromAModelFileRecordsAndShowsItsBase() {
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  page->labelsBox()->setCurrentIndex(page->labelsBox()->findData(QStringLiteral("simulator")));
  QSignalSpy finished(page, &TrainPage::runFinished);
  setTiny(page, 2);
  QTest::mouseClick(page->startButton(), Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kWaitMs);
  // That run's model, saved as a lab would keep a pretrained base.
  const std::filesystem::path base = std::filesystem::path(path_).parent_path() /
                                     ("pilot-base-" + std::to_string(::getpid()) + ".plm");
  {
    const Study study = Study::open(path_);
    trainer::save_model_file(trainer::load_run_model(study, study.runs().back().id), base);
  }
  page->initFromEdit()->setText(QString::fromStdString(base.string()));
  QTest::mouseClick(page->startButton(), Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, kWaitMs);
  const Study study = Study::open(path_);
  const auto runs = study.runs();
  QCOMPARE(runs.size(), std::size_t{2});
  const auto stored = trainer::RunConfiguration::from_json(runs.back().hyperparameters);
  QVERIFY(stored.base);
  QCOMPARE(QString::fromStdString(stored.base->file),
           QString::fromStdString(base.filename().string()));
  std::filesystem::remove(base);
  const QString from = QStringLiteral("from ") + QString::fromStdString(base.filename().string());
  bool listed = false;
  for (int k = 0; k < page->runBox()->count(); ++k)
    listed = listed || page->runBox()->itemText(k).contains(from);
  QVERIFY2(listed, qPrintable(page->runBox()->itemText(0)));
  QTRY_COMPARE_WITH_TIMEOUT(page->results()->model()->rowCount(), 2, kWaitMs);
  bool in_table = false;
  for (int row = 0; row < 2; ++row)
    in_table = in_table || cell(page->results(), row, kResultConfiguration).contains(from);
  QVERIFY(in_table);
}

}  // namespace pairlab::studio::testing
