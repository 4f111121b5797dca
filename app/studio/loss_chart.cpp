#include "app/studio/loss_chart.h"

#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>

namespace pairlab::studio {

LossChart::LossChart(QWidget* parent)
    : QChartView(parent),
      train_(new QLineSeries),
      validation_(new QLineSeries),
      x_(new QValueAxis),
      y_(new QValueAxis) {
  auto* chart = new QChart;
  train_->setName(tr("train loss"));
  validation_->setName(tr("validation loss"));
  chart->addSeries(train_);
  chart->addSeries(validation_);
  x_->setTitleText(tr("epoch"));
  x_->setLabelFormat(QStringLiteral("%d"));
  y_->setTitleText(tr("loss"));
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
  setMinimumHeight(160);
  clear();
}

void LossChart::clear() {
  train_->clear();
  validation_->clear();
  max_loss_ = 0.0;
  x_->setRange(1, 2);
  y_->setRange(0, 1);
}

void LossChart::addEpoch(int epoch, double train_loss, double validation_loss) {
  train_->append(epoch, train_loss);
  validation_->append(epoch, validation_loss);
  max_loss_ = std::max({max_loss_, train_loss, validation_loss});
  x_->setRange(1, std::max(2, epoch));
  y_->setRange(0, max_loss_ * 1.05);
}

int LossChart::points() const {
  return static_cast<int>(train_->count());
}

}  // namespace pairlab::studio
