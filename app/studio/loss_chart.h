// Loss curves of a training run: train and validation loss per epoch (Qt Charts), live while a
// run trains or read back from a stored run. Ticks are whole epochs and round loss values
// (1, 2 or 5 times a power of ten), never "1 1 2 3 4" or 0.77.
#pragma once

#include <QtCharts/QChartView>
#include <vector>

class QLineSeries;
class QValueAxis;

namespace pairlab::trainer {
struct EpochLoss;
}

namespace pairlab::studio {

// The tick step for `span` divided into about `ticks` intervals: 1, 2 or 5 x 10^k; with
// `whole`, at least 1 (epochs).
double niceTickStep(double span, int ticks, bool whole);

class LossChart : public QChartView {
  Q_OBJECT
 public:
  explicit LossChart(QWidget* parent = nullptr);
  void clear();
  void addEpoch(int epoch, double train_loss, double validation_loss);
  // Replaces the curves with a stored run's; `title` says whose they are.
  void setCurve(const std::vector<trainer::EpochLoss>& curve, const QString& title);
  void setTitle(const QString& title);
  int points() const;  // epochs shown

  QValueAxis* epochAxis() const { return x_; }
  QValueAxis* lossAxis() const { return y_; }

 private:
  void updateAxes(int last_epoch);
  void fitLossAxis();  // the loss ticks for the plot's height now

  QLineSeries* train_;
  QLineSeries* validation_;
  QValueAxis* x_;
  QValueAxis* y_;
  double max_loss_ = 0.0;
  int last_epoch_ = 2;
  double fitted_height_ = -1.0;  // the plot height the loss ticks were fitted to
};

}  // namespace pairlab::studio
