// The Train page's cross-validation (trainer::run_crossval, as `pairlab crossval`) on the
// learning-curve tab: started and cancelled on a worker, its methods and their hyper-parameters.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <atomic>
#include <limits>
#include <map>
#include <mutex>
#include <stop_token>

#include "annotate/label_policy.h"
#include "annotate/training_set.h"
#include "app/studio/background_task.h"
#include "app/studio/label_remedy.h"
#include "app/studio/learning_curve_view.h"
#include "app/studio/loss_chart.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/study_document.h"
#include "app/studio/timeline.h"
#include "app/studio/train_page.h"
#include "app/studio/train_page_parts.h"
#include "app/studio/wheel_guard.h"
#include "dataset/errors.h"
#include "dataset/layout.h"
#include "trainer/contact_frame.h"
#include "trainer/crossval.h"
#include "trainer/generator.h"
#include "trainer/metrics.h"
#include "trainer/report.h"
#include "trainer/study_runs.h"
#include "trainer/train_workspace.h"

namespace pairlab::studio {

QCheckBox* TrainPage::crossvalMethodBox(trainer::Method method) const {
  for (const auto& [m, box] : cv_methods_)
    if (m == method) return box;
  return nullptr;
}

bool TrainPage::crossvalRunning() const {
  return crossval_task_->running();
}

void TrainPage::startCrossval() {
  if (!document_ || train_task_->running() || crossval_task_->running()) return;
  trainer::CrossvalChoice choice;
  choice.folds = cv_folds_->value();
  choice.sizes = cv_sizes_->text().toStdString();
  choice.augment = cv_augment_->currentData().toString().toStdString();
  for (const auto& [method, box] : cv_methods_)
    if (box->isChecked()) choice.methods.push_back(trainer::method_code(method));
  trainer::CrossvalRequest request;
  try {
    request = workspace_->crossval_request(choice, labelPolicy());
  } catch (const RefusedInput& e) {
    cv_status_->setText(QString::fromUtf8(e.what()));
    showError(this, tr("Cross-validation"), cv_status_->text());
    return;
  }
  const int total =
      request.folds * static_cast<int>(request.train_sizes.size() * request.methods.size() *
                                       request.augment.size());
  const auto path = document_->path();
  cv_progress_->setValue(0);
  cv_status_->setText(tr("Making the folds…"));
  const int folds = request.folds;
  const unsigned seed = request.seed;
  const bool started = crossval_task_->run<int>(
      [path, request, total](TaskContext& ctx) {
        // The worker's own connection, as for a training run.
        Study study = Study::open(path);
        std::atomic<bool> cancel{false};
        std::stop_callback stop(ctx.stop_token(), [&cancel] { cancel = true; });
        int begun = 0;
        const auto rows = trainer::run_crossval(
            study, request,
            [&ctx, &begun, total](const std::string& what) {
              ctx.report(static_cast<double>(begun) / total, "run " + std::to_string(begun + 1) +
                                                                 " of " + std::to_string(total) +
                                                                 ": " + what);
              ++begun;
            },
            &cancel);
        ctx.report(1.0);
        return static_cast<int>(rows.size());
      },
      [this, folds, seed](int runs) {
        cv_progress_->setValue(1000);
        cv_status_->setText(tr("Cross-validation done: %1 runs over %2 folds, seed %3.")
                                .arg(runs)
                                .arg(folds)
                                .arg(seed));
        refreshResults();
        learning_curve_->showExperiment(folds, seed);
      });
  if (started) setIdle(false);
}

void TrainPage::cancelCrossval() {
  if (!crossval_task_->running()) return;
  cv_status_->setText(cv_status_->text() + tr(" — cancelling…"));
  crossval_task_->cancel();
}

}  // namespace pairlab::studio
