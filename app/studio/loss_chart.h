// Live loss curves of a training run: train and validation loss per epoch (Qt Charts).
#pragma once

#include <QtCharts/QChartView>

class QLineSeries;
class QValueAxis;

namespace pairlab::studio {

class LossChart : public QChartView {
  Q_OBJECT
 public:
  explicit LossChart(QWidget* parent = nullptr);
  void clear();
  void addEpoch(int epoch, double train_loss, double validation_loss);
  int points() const;  // epochs shown

 private:
  QLineSeries* train_;
  QLineSeries* validation_;
  QValueAxis* x_;
  QValueAxis* y_;
  double max_loss_ = 0.0;
};

}  // namespace pairlab::studio
