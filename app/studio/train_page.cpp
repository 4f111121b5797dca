#include "app/studio/train_page.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <atomic>
#include <limits>
#include <mutex>
#include <stop_token>

#include "annotate/label_policy.h"
#include "annotate/training_set.h"
#include "app/studio/background_task.h"
#include "app/studio/loss_chart.h"
#include "app/studio/results_table.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/study_document.h"
#include "app/studio/timeline.h"
#include "dataset/layout.h"
#include "trainer/generator.h"
#include "trainer/report.h"
#include "trainer/study_runs.h"

namespace pairlab::studio {

// Epoch reports written by the worker, read by the GUI when the task signals progress (the
// GUI pulls at the task's rate, the worker never waits on the GUI).
struct LiveRun {
  std::mutex mutex;
  std::vector<trainer::EpochReport> epochs;
};

// What the playback worker hands back: the clip's two people, the generated partner, and the
// contact frames (argmin of the hand distance, as metrics.h defines f_col and f̂_col).
struct Playback {
  std::string layout;
  std::string take_key;
  std::vector<Pose> input, target, generated;
  int true_contact = -1, generated_contact = -1;
};

namespace {

int closestFrame(const Layout& layout, const trainer::Clip& clip,
                 const std::vector<Pose>& partner) {
  // With both hands the metrics average two pairs; the marker uses one of them (x.right, y.left).
  const bool both = clip.input_hand == Hand::Both || clip.target_hand == Hand::Both;
  const int hx = clip.input_hand == Hand::Left ? layout.hand_left : layout.hand_right;
  const int hy = both || clip.target_hand == Hand::Left ? layout.hand_left : layout.hand_right;
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < partner.size() && f < clip.input.size(); ++f) {
    if (!clip.input[f].known(hx) || !partner[f].known(hy)) continue;
    const double d = (clip.input[f].position.col(hx) - partner[f].position.col(hy)).norm();
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(f);
    }
  }
  return best;
}

QString duration(double seconds) {
  const int s = static_cast<int>(seconds + 0.5);
  return s >= 60 ? QStringLiteral("%1 min %2 s").arg(s / 60).arg(s % 60)
                 : QStringLiteral("%1 s").arg(s);
}

QSpinBox* spin(int lo, int hi) {
  auto* box = new QSpinBox;
  box->setRange(lo, hi);
  return box;
}

QDoubleSpinBox* dspin(double lo, double hi, int decimals, double step) {
  auto* box = new QDoubleSpinBox;
  box->setRange(lo, hi);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  return box;
}

}  // namespace

TrainPage::TrainPage(QWidget* parent)
    : Page(parent),
      split_(new QComboBox),
      method_(new QComboBox),
      labels_(new QComboBox),
      census_(new QLabel),
      hidden_(spin(1, 4096)),
      layers_(spin(1, 8)),
      learning_rate_(dspin(1e-6, 1.0, 6, 1e-4)),
      epochs_(spin(1, 100000)),
      batch_(spin(1, 4096)),
      w_rel_(dspin(0.0, 100.0, 3, 0.1)),
      w_abs_(dspin(0.0, 100.0, 3, 0.1)),
      patience_(spin(1, 100000)),
      seed_(spin(0, std::numeric_limits<int>::max())),
      start_(new QPushButton(tr("Start"))),
      cancel_(new QPushButton(tr("Cancel"))),
      progress_(new QProgressBar),
      status_(new QLabel),
      chart_(new LossChart),
      results_(new QTableWidget),
      run_(new QComboBox),
      take_(new QComboBox),
      show_(new QPushButton(tr("Generate"))),
      playback_info_(new QLabel),
      view_(new SkeletonView),
      timeline_(new Timeline),
      train_task_(new BackgroundTask(this)),
      play_task_(new BackgroundTask(this)),
      census_task_(new BackgroundTask(this)) {
  for (trainer::Method m : trainer::all_methods())
    method_->addItem(QString::fromStdString(trainer::method_title(m)),
                     QString::fromStdString(trainer::method_code(m)));
  method_->setCurrentIndex(method_->findData(QStringLiteral("proposed")));
  split_->setObjectName(QStringLiteral("trainSplit"));
  method_->setObjectName(QStringLiteral("trainMethod"));
  labels_->setObjectName(QStringLiteral("trainLabels"));
  census_->setWordWrap(true);
  census_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  progress_->setRange(0, 1000);
  status_->setWordWrap(true);
  setupResultsTable(results_);
  view_->setLabels(SkeletonView::Set::Primary, tr("A"), tr("B (real)"));
  view_->setLabels(SkeletonView::Set::Secondary, QString(), tr("B (generated)"));

  auto* form = new QFormLayout;
  form->addRow(tr("Split"), split_);
  form->addRow(tr("Method"), method_);
  form->addRow(tr("Labels"), labels_);
  form->addRow(census_);
  form->addRow(tr("Hidden"), hidden_);
  form->addRow(tr("Layers"), layers_);
  form->addRow(tr("Learning rate"), learning_rate_);
  form->addRow(tr("Epochs"), epochs_);
  form->addRow(tr("Batch"), batch_);
  form->addRow(tr("Weight relative"), w_rel_);
  form->addRow(tr("Weight absolute"), w_abs_);
  form->addRow(tr("Patience"), patience_);
  form->addRow(tr("Seed"), seed_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(start_);
  buttons->addWidget(cancel_);
  form->addRow(buttons);
  form->addRow(progress_);
  form->addRow(status_);
  auto* settings = new QGroupBox(tr("Training"));
  settings->setLayout(form);

  // Scrolls rather than raising the window's minimum height (pages share one window).
  auto* scroll = new QScrollArea;
  scroll->setWidget(settings);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setMinimumWidth(settings->sizeHint().width() + 20);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* top = new QHBoxLayout;
  top->addWidget(scroll, 0);
  top->addWidget(chart_, 1);

  auto* pick = new QHBoxLayout;
  pick->addWidget(new QLabel(tr("Run")));
  pick->addWidget(run_, 1);
  pick->addWidget(new QLabel(tr("Test take")));
  pick->addWidget(take_, 1);
  pick->addWidget(show_);
  auto* play = new QVBoxLayout;
  play->addLayout(pick);
  play->addWidget(playback_info_);
  play->addWidget(view_, 1);
  play->addWidget(timeline_);
  auto* playBox = new QGroupBox(tr("Test take: real and generated partner"));
  playBox->setLayout(play);

  auto* bottom = new QSplitter(Qt::Horizontal);
  bottom->addWidget(results_);
  bottom->addWidget(playBox);
  bottom->setStretchFactor(0, 1);
  bottom->setStretchFactor(1, 1);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top, 0);
  layout->addWidget(bottom, 1);

  connect(method_, &QComboBox::currentIndexChanged, this, [this] { applyDefaults(); });
  connect(start_, &QPushButton::clicked, this, &TrainPage::start);
  connect(split_, &QComboBox::currentIndexChanged, this, [this] { countLabels(); });
  connect(labels_, &QComboBox::currentIndexChanged, this, [this] { countLabels(); });
  connect(census_task_, &BackgroundTask::failed, this, [this](const QString& message) {
    census_->setText(tr("Cannot count the labelled takes: %1").arg(message));
  });
  connect(census_task_, &BackgroundTask::finished, this, [this] {
    if (census_again_) countLabels();
  });
  connect(cancel_, &QPushButton::clicked, this, &TrainPage::cancel);
  connect(run_, &QComboBox::currentIndexChanged, this, [this] { fillTakes(); });
  connect(show_, &QPushButton::clicked, this, &TrainPage::showPlayback);
  connect(timeline_, &Timeline::frameChanged, this, &TrainPage::showFrame);
  connect(train_task_, &BackgroundTask::progress, this, [this](double fraction, const QString&) {
    progress_->setValue(static_cast<int>(fraction * 1000));
    onProgress();
  });
  connect(train_task_, &BackgroundTask::failed, this, [this](const QString& message) {
    status_->setText(tr("Training failed: %1").arg(message));
    showError(this, tr("Training failed"), message);
  });
  connect(train_task_, &BackgroundTask::cancelled, this, [this] {
    onProgress();
    status_->setText(status_->text() + tr("\nCancelled: the best model so far is kept."));
  });
  connect(train_task_, &BackgroundTask::finished, this, [this] {
    setIdle(true);
    fillRuns();
    refreshResults();
    emit runFinished();
  });
  connect(play_task_, &BackgroundTask::failed, this, [this](const QString& message) {
    playback_info_->setText(message);
    showError(this, tr("Generation failed"), message);
  });
  applyDefaults();
  setDocument(nullptr);
}

TrainPage::~TrainPage() = default;

void TrainPage::setDocument(StudyDocument* document) {
  if (train_task_->running()) train_task_->cancel();
  document_ = document;
  playback_.reset();
  view_->clear();
  timeline_->setFrameCount(0, 30.0);
  timeline_->setMarkers({});
  chart_->clear();
  progress_->setValue(0);
  status_->setText(document_ ? tr("Idle.") : tr("No study open."));
  playback_info_->clear();
  if (document_) view_->setFloorY(-document_->snapshot().info.sensor_height_m);
  fillLabels();
  fillSplits();
  fillRuns();
  refreshResults();
  setIdle(true);
}

void TrainPage::applyDefaults() {
  const auto h = trainer::default_hyperparameters(
      trainer::method_from_code(method_->currentData().toString().toStdString()));
  hidden_->setValue(h.hidden);
  layers_->setValue(h.layers);
  learning_rate_->setValue(h.learning_rate);
  epochs_->setValue(h.epochs);
  batch_->setValue(h.batch);
  w_rel_->setValue(h.w_rel);
  w_abs_->setValue(h.w_abs);
  patience_->setValue(h.patience);
  seed_->setValue(static_cast<int>(h.seed));
}

trainer::HyperParameters TrainPage::hyperParameters() const {
  auto h = trainer::default_hyperparameters(
      trainer::method_from_code(method_->currentData().toString().toStdString()));
  h.hidden = hidden_->value();
  h.layers = layers_->value();
  h.learning_rate = static_cast<float>(learning_rate_->value());
  h.epochs = epochs_->value();
  h.batch = batch_->value();
  h.w_rel = w_rel_->value();
  h.w_abs = w_abs_->value();
  h.patience = patience_->value();
  h.seed = static_cast<unsigned>(seed_->value());
  return h;
}

bool TrainPage::training() const {
  return train_task_->running();
}

int TrainPage::playbackFrames() const {
  return playback_ ? static_cast<int>(playback_->generated.size()) : 0;
}

void TrainPage::setIdle(bool idle) {
  const bool open = document_ != nullptr;
  start_->setEnabled(idle && open && split_->count() > 0);
  cancel_->setEnabled(!idle);
  for (QWidget* w :
       std::initializer_list<QWidget*>{split_, method_, labels_, hidden_, layers_, learning_rate_,
                                       epochs_, batch_, w_rel_, w_abs_, patience_, seed_})
    w->setEnabled(idle && open);
  show_->setEnabled(open && take_->count() > 0);
}

void TrainPage::fillSplits() {
  split_->clear();
  if (!document_) return;
  try {
    for (const auto& s : document_->study().splits())
      split_->addItem(QStringLiteral("%1 (%2 train / %3 test)")
                          .arg(QString::fromStdString(s.name))
                          .arg(s.train.size())
                          .arg(s.test.size()),
                      QString::fromStdString(s.name));
  } catch (const std::exception& e) {
    showError(this, tr("Cannot read the splits"), QString::fromUtf8(e.what()));
  }
  if (split_->count() == 0) status_->setText(tr("The study has no split; make one first."));
}

void TrainPage::fillLabels() {
  const QVariant keep = labels_->currentData();
  const QSignalBlocker quiet(labels_);  // one count after the list is complete
  labels_->clear();
  for (const auto& p : annotate::general_label_policies())
    labels_->addItem(QString::fromStdString(p.code()), QString::fromStdString(p.code()));
  if (document_) {
    try {
      for (const auto& name : document_->study().annotators()) {
        if (name == kSimulatorAnnotator || name == kSuggestionAnnotator) continue;
        const std::string code = annotate::LabelPolicy::annotator_named(name).code();
        labels_->addItem(QString::fromStdString(code), QString::fromStdString(code));
      }
    } catch (const std::exception& e) {
      showError(this, tr("Cannot read the annotators"), QString::fromUtf8(e.what()));
    }
  }
  for (int i = 0; i < labels_->count(); ++i) {
    labels_->setItemData(i,
                         QString::fromStdString(annotate::LabelPolicy::from_code(
                                                    labels_->itemData(i).toString().toStdString())
                                                    .description()),
                         Qt::ToolTipRole);
  }
  const int again = labels_->findData(keep);
  labels_->setCurrentIndex(again >= 0 ? again : 0);
}

annotate::LabelPolicy TrainPage::labelPolicy() const {
  return labels_->currentIndex() < 0
             ? annotate::LabelPolicy{}
             : annotate::LabelPolicy::from_code(labels_->currentData().toString().toStdString());
}

void TrainPage::countLabels() {
  census_again_ = false;
  if (!document_ || split_->currentIndex() < 0) {
    census_->clear();
    return;
  }
  if (census_task_->running()) {
    census_again_ = true;
    return;
  }
  const auto path = document_->path();
  const std::string split = split_->currentData().toString().toStdString();
  const annotate::LabelPolicy labels = labelPolicy();
  census_->setText(tr("Counting the labelled training takes…"));
  census_task_->run<QString>(
      [path, split, labels](TaskContext&) {
        Study study = Study::open(path);
        const auto s = study.find_split(split);
        if (!s) throw std::invalid_argument("no split named '" + split + "'");
        const auto census = annotate::label_census(study, s->train, labels);
        QString text = QObject::tr("%1 of %2 training takes have labels (%3).")
                           .arg(census.labelled)
                           .arg(s->train.size())
                           .arg(QString::fromStdString(labels.description()));
        if (!census.skipped.empty()) {
          text +=
              QObject::tr("\n%1 left out: %2.")
                  .arg(census.skipped.size())
                  .arg(QString::fromStdString(annotate::left_out_summary(census.skipped, labels)));
          const std::string fix =
              annotate::left_out_remedy(census.skipped, labels, path.filename().string());
          if (!fix.empty()) text += QObject::tr("\nTo fix: %1").arg(QString::fromStdString(fix));
        }
        return text;
      },
      [this](QString text) {
        census_->setText(text);
        emit censusReady();
      });
}

void TrainPage::fillRuns() {
  const QVariant keep = run_->currentData();
  run_->clear();
  if (!document_) return;
  try {
    for (const auto& r : document_->study().runs()) {
      if (r.status != RunStatus::Complete && r.status != RunStatus::Cancelled) continue;
      run_->addItem(QStringLiteral("#%1 %2 seed %3 (%4)")
                        .arg(r.id)
                        .arg(QString::fromStdString(r.method))
                        .arg(r.seed)
                        .arg(QString::fromStdString(run_status_code(r.status))),
                    QVariant::fromValue<qlonglong>(r.id));
    }
  } catch (const std::exception& e) {
    showError(this, tr("Cannot read the runs"), QString::fromUtf8(e.what()));
  }
  const int again = run_->findData(keep);
  run_->setCurrentIndex(again >= 0 ? again : run_->count() - 1);
  fillTakes();
}

void TrainPage::fillTakes() {
  take_->clear();
  if (document_ && run_->currentIndex() >= 0) {
    try {
      Study& study = document_->study();
      const auto run = study.run(run_->currentData().toLongLong());
      for (Id id : study.split(run.split_id).test)
        take_->addItem(QString::fromStdString(study.take(id).key),
                       QVariant::fromValue<qlonglong>(id));
    } catch (const std::exception& e) {
      showError(this, tr("Cannot read the run's split"), QString::fromUtf8(e.what()));
    }
  }
  show_->setEnabled(document_ && take_->count() > 0);
}

void TrainPage::refreshResults() {
  if (!document_) {
    fillResultsTable(results_, {});
    return;
  }
  try {
    fillResultsTable(results_, trainer::report_table(document_->study()));
  } catch (const std::exception& e) {
    showError(this, tr("Cannot read the results"), QString::fromUtf8(e.what()));
  }
}

void TrainPage::start() {
  if (!document_ || train_task_->running() || split_->count() == 0) return;
  trainer::RunRequest request;
  request.split = split_->currentData().toString().toStdString();
  request.method = trainer::method_from_code(method_->currentData().toString().toStdString());
  request.hyper = hyperParameters();
  request.labels = labelPolicy();
  const auto path = document_->path();
  live_ = std::make_shared<LiveRun>();
  shown_epochs_ = 0;
  chart_->clear();
  progress_->setValue(0);
  status_->setText(tr("Loading the clips…"));
  auto live = live_;
  const bool started = train_task_->run<Id>(
      [path, request, live](TaskContext& ctx) {
        // The worker's own connection: a Study is never shared between threads.
        Study study = Study::open(path);
        std::atomic<bool> cancel{false};
        std::stop_callback stop(ctx.stop_token(), [&cancel] { cancel = true; });
        const auto outcome = trainer::train_run(
            study, request,
            [&ctx, live](const trainer::EpochReport& e) {
              {
                std::lock_guard lock(live->mutex);
                live->epochs.push_back(e);
              }
              ctx.report(e.epochs ? static_cast<double>(e.epoch) / e.epochs : 0.0);
            },
            &cancel);
        ctx.report(1.0);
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
                       .arg(duration(e.eta_s)));
}

void TrainPage::showPlayback() {
  if (!document_ || take_->currentIndex() < 0 || run_->currentIndex() < 0) return;
  if (play_task_->running()) return;
  const auto path = document_->path();
  const Id run = run_->currentData().toLongLong();
  const Id take = take_->currentData().toLongLong();
  playback_info_->setText(tr("Generating…"));
  play_task_->run<std::shared_ptr<Playback>>(
      [path, run, take](TaskContext&) {
        Study study = Study::open(path);
        const trainer::Model model = trainer::load_run_model(study, run);
        // The take as the run was tested on it: its labels, cleaned and trimmed.
        const auto set =
            annotate::training_set(study, {take}, trainer::run_label_policy(study.run(run)));
        const auto clips = trainer::clips_of(set);
        if (clips.empty())
          throw std::invalid_argument(
              "take " + std::to_string(take) + " has no usable clip" +
              (set.skipped.empty() ? "" : ": " + set.skipped.front().reason));
        const auto& clip = clips.front();
        auto p = std::make_shared<Playback>();
        p->layout = model.layout;
        p->take_key = clip.take_key;
        p->input = clip.input;
        p->target = clip.target;
        p->generated = trainer::generate_clip(model, clip, trainer::StartPose::TrueFirstFrame);
        const Layout& layout = layout_by_name(model.layout);
        p->true_contact = closestFrame(layout, clip, clip.target);
        p->generated_contact = closestFrame(layout, clip, p->generated);
        return p;
      },
      [this](std::shared_ptr<Playback> p) {
        playback_ = std::make_unique<Playback>(std::move(*p));
        view_->setSkeletonLayout(layout_by_name(playback_->layout));
        timeline_->setFrameCount(static_cast<int>(playback_->generated.size()), 30.0);
        std::vector<TimelineMarker> markers;
        if (playback_->true_contact >= 0)
          markers.push_back({playback_->true_contact, QColor(214, 39, 40), tr("contact (real)")});
        if (playback_->generated_contact >= 0)
          markers.push_back(
              {playback_->generated_contact, QColor(148, 103, 189), tr("contact (generated)")});
        timeline_->setMarkers(markers);
        playback_info_->setText(tr("%1: contact frame real %2, generated %3")
                                    .arg(QString::fromStdString(playback_->take_key))
                                    .arg(playback_->true_contact)
                                    .arg(playback_->generated_contact));
        const int frame = std::max(0, playback_->true_contact);
        timeline_->setFrame(frame);
        showFrame(timeline_->frame());
        emit playbackReady();
      });
}

void TrainPage::showFrame(int frame) {
  if (!playback_ || frame < 0 || frame >= static_cast<int>(playback_->generated.size())) return;
  view_->setPersons(playback_->input[frame], playback_->target[frame]);
  view_->setSecondaryPersons(Pose{}, playback_->generated[frame]);
}

}  // namespace pairlab::studio
