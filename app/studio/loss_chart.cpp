#include "app/studio/loss_chart.h"

#include <QFontMetricsF>
#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

#include "trainer/study_runs.h"

namespace pairlab::studio {

double niceTickStep(double span, int ticks, bool whole) {
  if (!(span > 0.0) || ticks < 1) return 1.0;
  const double raw = span / ticks;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power * 10.0;
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  }
  return whole ? std::max(1.0, std::round(step)) : step;
}

LossChart::LossChart(QWidget* parent)
    : QChartView(parent),
      train_(new QLineSeries),
      validation_(new QLineSeries),
      x_(new QValueAxis),
      y_(new QValueAxis) {
  setObjectName(QStringLiteral("lossChart"));
  auto* chart = new QChart;
  train_->setName(tr("train loss"));
  validation_->setName(tr("validation loss"));
  chart->addSeries(train_);
  chart->addSeries(validation_);
  x_->setTitleText(tr("epoch"));
  x_->setLabelFormat(QStringLiteral("%d"));
  x_->setTickType(QValueAxis::TicksDynamic);
  x_->setMinorTickCount(0);
  y_->setTitleText(tr("loss"));
  y_->setTickType(QValueAxis::TicksDynamic);
  chart->addAxis(x_, Qt::AlignBottom);
  chart->addAxis(y_, Qt::AlignLeft);
  for (auto* s : {train_, validation_}) {
    s->attachAxis(x_);
    s->attachAxis(y_);
  }
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->setMargins(QMargins(4, 4, 4, 4));
  setChart(chart);
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(200);  // below it Qt Charts elides the axis titles as well
  // The loss ticks follow the room the plot has (a splitter drag, the smaller screen). Only a
  // change of height refits them, and only after the layout that changed it has finished: a
  // range set from inside plotAreaChanged changes the plot area again (wider epoch labels at
  // 10 epochs), and refitting both axes there recursed until the stack overflowed.
  connect(
      chart, &QChart::plotAreaChanged, this,
      [this](const QRectF& area) {
        if (std::abs(area.height() - fitted_height_) >= 0.5) fitLossAxis();
      },
      Qt::QueuedConnection);
  clear();
}

void LossChart::clear() {
  train_->clear();
  validation_->clear();
  max_loss_ = 0.0;
  updateAxes(1);
}

void LossChart::setTitle(const QString& title) {
  chart()->setTitle(title);
}

void LossChart::addEpoch(int epoch, double train_loss, double validation_loss) {
  train_->append(epoch, train_loss);
  validation_->append(epoch, validation_loss);
  max_loss_ = std::max({max_loss_, train_loss, validation_loss});
  updateAxes(epoch);
}

void LossChart::setCurve(const std::vector<trainer::EpochLoss>& curve, const QString& title) {
  clear();
  for (const auto& point : curve) addEpoch(point.epoch, point.train_loss, point.validation_loss);
  setTitle(title);
}

void LossChart::updateAxes(int last_epoch) {
  // Epochs 1..N on whole-number ticks (anchored at 0, so 5, 10, 15 rather than 1, 6, 11).
  last_epoch_ = std::max(2, last_epoch);
  x_->setRange(1, last_epoch_);
  x_->setTickAnchor(0);
  x_->setTickInterval(niceTickStep(last_epoch_ - 1, 6, true));
  fitLossAxis();
}

void LossChart::fitLossAxis() {
  // Loss from 0 to a round value at or above the largest point, with ticks on round values;
  // only as many as have room for their labels, which Qt Charts otherwise elides to "…".
  const double top = max_loss_ > 0.0 ? max_loss_ : 1.0;
  const double plot_height = chart()->plotArea().height();
  fitted_height_ = plot_height;
  const double label_room = 1.6 * QFontMetricsF(y_->labelsFont()).height();
  double y_step = niceTickStep(top, 5, false);
  for (int ticks = 5; ticks >= 1 && plot_height > 0.0; --ticks) {
    y_step = niceTickStep(top, ticks, false);
    if (plot_height / std::ceil(top / y_step - 1e-9) >= label_room) break;
  }
  y_->setRange(0, std::ceil(top / y_step - 1e-9) * y_step);
  y_->setTickAnchor(0);
  y_->setTickInterval(y_step);
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(y_step) - 1e-9)));
  y_->setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
}

int LossChart::points() const {
  return static_cast<int>(train_->count());
}

}  // namespace pairlab::studio
