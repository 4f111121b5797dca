// The Train page's run: started on a worker with its own study connection, its live loss curve
// and ETA, cancelled (the best model so far is kept).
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
#include "dataset/layout.h"
#include "trainer/base_cache.h"
#include "trainer/contact_frame.h"
#include "trainer/crossval.h"
#include "trainer/generator.h"
#include "trainer/metrics.h"
#include "trainer/report.h"
#include "trainer/study_runs.h"
#include "trainer/train_workspace.h"

namespace pairlab::studio {

namespace {

QString duration(double seconds) {
  const int s = static_cast<int>(seconds + 0.5);
  return s >= 60 ? QStringLiteral("%1 min %2 s").arg(s / 60).arg(s % 60)
                 : QStringLiteral("%1 s").arg(s);
}

}  // namespace

bool TrainPage::training() const {
  return train_task_->running();
}

void TrainPage::start() {
  if (!document_ || train_task_->running() || crossval_task_->running() || split_->count() == 0)
    return;
  // What `pairlab train` would refuse is refused here, naming the field, before any worker.
  if (const std::string problem = workspace_->problem(); !problem.empty()) {
    showRefusal(QString::fromStdString(problem));
    showError(this, tr("Training"), status_->text());
    return;
  }
  trainer::RunRequest request;
  request.split = split_->currentData().toString().toStdString();
  request.method = trainer::method_from_code(method_->currentData().toString().toStdString());
  request.hyper = hyperParameters();
  request.labels = labelPolicy();
  const std::string init_from = init_from_->text().trimmed().toStdString();
  const auto path = document_->path();
  live_ = std::make_shared<LiveRun>();
  shown_epochs_ = 0;
  chart_->clear();
  chart_->setTitle(tr("Training %1…").arg(method_->currentText()));
  progress_->setValue(0);
  status_->setText(tr("Loading the clips…"));
  auto live = live_;
  const bool started = train_task_->run<Id>(
      [path, form_request = request, live, init_from](TaskContext& ctx) {
        trainer::RunRequest request = form_request;
        // The model file is read here, off the GUI thread; its network's shape replaces the
        // form's (the weights fix it), as `pairlab train --init-from` does.
        if (!init_from.empty()) {
          request.base = trainer::load_base_model(init_from);
          request.hyper = trainer::with_base_shape(request.hyper, *request.base, false);
        }
        // The worker's own connection: a Study is never shared between threads.
        Study study = Study::open(path);
        std::atomic<bool> cancel{false};
        std::stop_callback stop(ctx.stop_token(), [&cancel] { cancel = true; });
        // A small study starts from the cached default base, built here on first use, as
        // `pairlab train` does (trainer/base_cache.h).
        if (!request.base) {
          const auto split = study.find_split(request.split);
          const auto fallback =
              split ? trainer::default_base_for(study, *split, request.method, request.hyper)
                    : trainer::DefaultBase{};
          if (fallback.recipe) {
            const auto obtained = trainer::obtain_base(
                *fallback.recipe, [&ctx](const std::string& what) { ctx.report(0.0, what); },
                [&ctx](const trainer::EpochReport& e) {
                  ctx.report(e.epochs ? static_cast<double>(e.epoch) / e.epochs : 0.0,
                             "Building the base model: epoch " + std::to_string(e.epoch) + " of " +
                                 std::to_string(e.epochs) + "…");
                },
                &cancel);
            if (!obtained.base) return Id{0};  // cancelled: no run, nothing cached
            request.base = obtained.base;
            request.hyper = trainer::with_base_shape(request.hyper, *request.base, false);
          }
        }
        const auto outcome = trainer::train_run(
            study, request,
            [&ctx, live](const trainer::EpochReport& e) {
              {
                std::lock_guard lock(live->mutex);
                live->epochs.push_back(e);
              }
              ctx.report(e.epochs ? static_cast<double>(e.epoch) / e.epochs : 0.0);
            },
            &cancel,
            // Reading a large split takes seconds: the bar fills once for the takes, then
            // again for the epochs.
            [&ctx](int done, int total) {
              ctx.report(total > 0 ? static_cast<double>(done) / total : 1.0,
                         "Loading the clips: " + std::to_string(done) + " of " +
                             std::to_string(total) + " takes read…");
            });
        if (!outcome.result.cancelled) ctx.report(1.0);
        return outcome.run_id;
      },
      [this](Id run) {
        onProgress();
        status_->setText(status_->text() + tr("\nRun #%1 complete.").arg(run));
        progress_->setValue(1000);
      });
  if (started) setIdle(false);
}

void TrainPage::cancel() {
  if (train_task_->running()) {
    status_->setText(status_->text() + tr("\nCancelling…"));
    train_task_->cancel();
  }
}

void TrainPage::onProgress() {
  if (!live_) return;
  std::vector<trainer::EpochReport> fresh;
  {
    std::lock_guard lock(live_->mutex);
    fresh.assign(live_->epochs.begin() + static_cast<std::ptrdiff_t>(shown_epochs_),
                 live_->epochs.end());
  }
  shown_epochs_ += fresh.size();
  for (const auto& e : fresh) chart_->addEpoch(e.epoch, e.train_loss, e.validation_loss);
  if (fresh.empty()) return;
  const auto& e = fresh.back();
  status_->setText(tr("Epoch %1 / %2   train loss %3   validation loss %4\n"
                      "best %5 at epoch %6   elapsed %7   ETA %8")
                       .arg(e.epoch)
                       .arg(e.epochs)
                       .arg(e.train_loss, 0, 'g', 4)
                       .arg(e.validation_loss, 0, 'g', 4)
                       .arg(e.best_validation_loss, 0, 'g', 4)
                       .arg(e.best_epoch)
                       .arg(duration(e.elapsed_s))
                       .arg(etaText(e.eta_s, e.epoch, e.epochs)));
}

QString TrainPage::etaText(double eta_s, int epoch, int epochs) {
  if (epoch >= epochs) return tr("done");
  if (eta_s < 1.0) return tr("under 1 s");
  return duration(eta_s);
}

}  // namespace pairlab::studio
