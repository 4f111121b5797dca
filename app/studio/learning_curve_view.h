// The learning curve on the Train page: a study's stored cross-validations (pairlab crossval,
// trainer::stored_crossvals) drawn as the mean over folds against the number of training takes,
// with the 95% interval as a band, one line per method (dashed: with augmentation). It is read
// from the study, so it is there after a restart and on another machine.
#pragma once

#include <QColor>
#include <QWidget>
#include <vector>

#include "trainer/crossval.h"

class QChartView;
class QComboBox;
class QLabel;

namespace pairlab::studio {

// One colour per method, the same in every study.
QColor learningCurveColor(trainer::Method method);

class LearningCurveView : public QWidget {
  Q_OBJECT
 public:
  explicit LearningCurveView(QWidget* parent = nullptr);
  void setCrossvals(std::vector<trainer::StoredCrossval> crossvals);
  // Shows the stored cross-validation of these folds and seed; false if there is none.
  bool showExperiment(int folds, unsigned seed);

  QComboBox* experimentBox() const { return experiment_; }
  QComboBox* metricBox() const { return metric_; }
  QChartView* chartView() const { return view_; }
  QLabel* hint() const { return hint_; }
  // The shown cross-validation's queued runs (pairlab crossval --jobs/--slurm, pairlab work):
  // "runs: 3 pending, 1 running, 8 done, 0 failed"; hidden when it was trained in one process.
  QLabel* queue() const { return queue_; }
  // The summary drawn: one row per method, augmentation setting and size.
  const std::vector<trainer::CrossvalSummary>& shown() const { return shown_; }

 private:
  void redraw();

  QComboBox* experiment_;
  QComboBox* metric_;
  QChartView* view_;
  QLabel* hint_;
  QLabel* queue_;
  std::vector<trainer::StoredCrossval> crossvals_;
  std::vector<trainer::CrossvalSummary> shown_;
};

}  // namespace pairlab::studio
