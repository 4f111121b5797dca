// The Train page: its widgets and what they are connected to, the hyper-parameter form and
// what it holds. A run is started and followed in train_page_run.cpp, the study's splits, runs,
// results and playback are shown by train_page_results.cpp, cross-validation is in
// train_page_crossval.cpp.

#include "app/studio/train_page.h"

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
#include <QTableView>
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
#include "app/studio/results_table.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/study_document.h"
#include "app/studio/timeline.h"
#include "app/studio/train_page_form.h"
#include "app/studio/train_page_parts.h"
#include "app/studio/wheel_guard.h"
#include "dataset/layout.h"
#include "trainer/contact_frame.h"
#include "trainer/crossval.h"
#include "trainer/generator.h"
#include "trainer/method_schema.h"
#include "trainer/method_type.h"
#include "trainer/metrics.h"
#include "trainer/report.h"
#include "trainer/study_runs.h"
#include "trainer/train_workspace.h"

namespace pairlab::studio {

namespace {

QSpinBox* spin(int lo, int hi) {
  auto* box = new QSpinBox;
  box->setRange(lo, hi);
  return box;
}

}  // namespace

TrainPage::TrainPage(QWidget* parent)
    : Page(parent),
      split_(new QComboBox),
      delete_split_(new QToolButton),
      method_(new QComboBox),
      labels_(new QComboBox),
      census_(new QLabel),
      workspace_(std::make_unique<trainer::TrainWorkspace>()),
      init_from_(new QLineEdit),
      legend_(new QLabel),
      tabs_(new QTabWidget),
      start_(new QPushButton(tr("Start"))),
      cancel_(new QPushButton(tr("Cancel"))),
      progress_(new QProgressBar),
      status_(new QLabel),
      chart_(new LossChart),
      learning_curve_(new LearningCurveView),
      results_(new QTableView),
      results_model_(new ResultsModel(*workspace_, this)),
      run_(new QComboBox),
      take_(new QComboBox),
      show_(new QPushButton(tr("Generate"))),
      playback_info_(new QLabel),
      view_(new SkeletonView),
      timeline_(new Timeline),
      train_task_(new BackgroundTask(this)),
      play_task_(new BackgroundTask(this)),
      census_task_(new BackgroundTask(this)),
      split_task_(new BackgroundTask(this)),
      crossval_task_(new BackgroundTask(this)),
      crossval_tab_(new QWidget),
      cv_folds_(spin(2, 100)),
      cv_sizes_(new QLineEdit(QString::fromLatin1(trainer::kDefaultTrainSizes))),
      cv_augment_(new QComboBox),
      cv_start_(new QPushButton(tr("Run cross-validation"))),
      cv_cancel_(new QPushButton(tr("Cancel"))),
      cv_progress_(new QProgressBar),
      cv_status_(new QLabel) {
  for (trainer::Method m : trainer::all_methods())
    method_->addItem(QString::fromStdString(trainer::method_title(m)),
                     QString::fromStdString(trainer::method_code(m)));
  method_->setCurrentIndex(
      method_->findData(QString::fromStdString(trainer::method_code(trainer::Method()))));
  split_->setObjectName(QStringLiteral("trainSplit"));
  method_->setObjectName(QStringLiteral("trainMethod"));
  labels_->setObjectName(QStringLiteral("trainLabels"));
  census_->setWordWrap(true);
  census_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);  // the status line says how far; "50%" was cut by the fill
  status_->setWordWrap(true);
  setupResultsTable(results_, results_model_);
  // The legend names the colours; labels in the view would overlap where the partners meet.
  view_->setLabels(SkeletonView::Set::Primary, tr("A"), QString());
  view_->setLabels(SkeletonView::Set::Secondary, QString(), QString());
  const auto swatch = [](SkeletonView::Set set, SkeletonView::Person person, const QString& text) {
    return QStringLiteral("<span style=\"color:%1; font-size:large\">■</span> %2")
        .arg(SkeletonView::color(set, person).name(), text);
  };
  legend_->setObjectName(QStringLiteral("playbackLegend"));
  legend_->setText(
      swatch(SkeletonView::Set::Primary, SkeletonView::Person::A, tr("A (input)")) +
      QStringLiteral("&nbsp;&nbsp;&nbsp;") +
      swatch(SkeletonView::Set::Primary, SkeletonView::Person::B, tr("B real (recorded)")) +
      QStringLiteral("&nbsp;&nbsp;&nbsp;") +
      swatch(SkeletonView::Set::Secondary, SkeletonView::Person::B, tr("B generated")));

  delete_split_->setObjectName(QStringLiteral("trainDeleteSplit"));
  delete_split_->setText(tr("Delete…"));
  delete_split_->setToolTip(
      tr("Delete the chosen split (its takes stay); refused while training runs use it"));
  auto* split_row = new QHBoxLayout;
  split_row->setContentsMargins(0, 0, 0, 0);
  split_row->addWidget(split_, 1);
  split_row->addWidget(delete_split_);
  auto* form = new QFormLayout;
  form_ = form;
  form->addRow(tr("Split"), split_row);
  form->addRow(tr("Method"), method_);
  form->addRow(tr("Labels"), labels_);
  form->addRow(census_);
  hyper_form_ =
      std::make_unique<HyperForm>(form, *workspace_, [this](const QString& m) { showRefusal(m); });
  init_from_->setObjectName(QStringLiteral("trainInitFrom"));
  init_from_->setPlaceholderText(tr("none: random weights"));
  init_from_->setToolTip(
      tr("A model file to fine-tune (pairlab pretrain OUT.plm --like STUDY makes one): same "
         "method and layout; the run keeps its network's shape and records which file it was"));
  form->addRow(tr("Start from model"), init_from_);
  auto* settings = new QGroupBox(tr("Training"));
  settings->setLayout(form);
  // Scrolling the form must not change its values on the way (Hidden 64 became 62).
  takeWheelOnlyWhenFocusedIn(settings);

  // Scrolls rather than raising the window's minimum height (pages share one window).
  auto* scroll = new QScrollArea;
  form_scroll_ = scroll;
  scroll->setObjectName(QStringLiteral("trainFormScroll"));
  scroll->setWidget(settings);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setMinimumWidth(settings->sizeHint().width() + 20);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  // Start, the progress and what happened stay in view below the form, however it scrolls.
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(start_);
  buttons->addWidget(cancel_);
  // The status has room for its longest report (an epoch's two lines wrapped, then what
  // happened) in a fixed height, so Start and Cancel never move as its text grows and shrinks
  // (two Cancel clicks missed); longer texts scroll inside it.
  status_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  auto* status_box = new QScrollArea;
  status_box->setObjectName(QStringLiteral("trainStatusBox"));
  status_box->setWidget(status_);
  status_box->setWidgetResizable(true);
  status_box->setFrameShape(QFrame::NoFrame);
  status_box->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  status_box->setFixedHeight(status_->fontMetrics().lineSpacing() * 6 + 4);
  auto* left = new QVBoxLayout;
  left->setContentsMargins(0, 0, 0, 0);
  left->addWidget(scroll, 1);
  left->addLayout(buttons);
  left->addWidget(progress_);
  left->addWidget(status_box);
  auto* top = new QWidget;
  auto* top_layout = new QHBoxLayout(top);
  top_layout->setContentsMargins(0, 0, 0, 0);
  top_layout->addLayout(left, 0);
  top_layout->addWidget(chart_, 1);

  auto* pick = new QHBoxLayout;
  pick->addWidget(new QLabel(tr("Run")));
  pick->addWidget(run_, 1);
  pick->addWidget(new QLabel(tr("Test take")));
  pick->addWidget(take_, 1);
  pick->addWidget(show_);
  auto* play = new QVBoxLayout;
  play->addLayout(pick);
  play->addWidget(legend_);
  play->addWidget(playback_info_);
  play->addWidget(view_, 1);
  play->addWidget(timeline_);
  auto* playPage = new QWidget;
  playPage->setLayout(play);

  // Table 1 and the test take each get the page's whole width.
  tabs_->setObjectName(QStringLiteral("trainTabs"));
  tabs_->addTab(results_, tr("Table 1"));
  tabs_->addTab(playPage, tr("Test take: real and generated partner"));
  tabs_->addTab(crossval_tab_, tr("Learning curve"));

  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(top);
  split->addWidget(tabs_);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(split, 1);

  connect(method_, &QComboBox::currentIndexChanged, this, [this] { followMethod(); });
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
  connect(run_, &QComboBox::currentIndexChanged, this, [this] {
    fillTakes();
    showStoredCurve();
  });
  // A row of table 1 picks its newest run: its curve and its test takes.
  connect(results_->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
    const auto selected = results_->selectionModel()->selectedRows();
    if (selected.isEmpty()) return;
    const auto run =
        workspace_->newest_run_of_row(static_cast<std::size_t>(selected.front().row()));
    if (!run) return;
    const int index = run_->findData(QVariant::fromValue<qlonglong>(*run));
    if (index >= 0) run_->setCurrentIndex(index);
  });
  connect(show_, &QPushButton::clicked, this, &TrainPage::showPlayback);
  connect(timeline_, &Timeline::frameChanged, this, &TrainPage::showFrame);
  connect(train_task_, &BackgroundTask::progress, this,
          [this](double fraction, const QString& message) {
            progress_->setValue(static_cast<int>(fraction * 1000));
            // The takes being read, until the first epoch's report replaces the line.
            if (shown_epochs_ == 0 && !message.isEmpty()) status_->setText(message);
            onProgress();
          });
  connect(train_task_, &BackgroundTask::failed, this, [this](const QString& message) {
    status_->setText(tr("Training failed: %1").arg(message));
    showError(this, tr("Training failed"), message);
  });
  connect(train_task_, &BackgroundTask::cancelled, this, [this] {
    onProgress();
    // The bar stays where the run stopped (5 of 40 epochs is 12 %, not 100 %).
    int done = 0, total = 0;
    if (live_) {
      std::lock_guard lock(live_->mutex);
      if (!live_->epochs.empty()) {
        done = live_->epochs.back().epoch;
        total = live_->epochs.back().epochs;
      }
    }
    if (total > 0) progress_->setValue(done * 1000 / total);
    if (total == 0) {  // while the clips were read or the base model was built
      status_->setText(status_->text() + tr("\nCancelled before training: no run was stored."));
      return;
    }
    status_->setText(status_->text() +
                     tr("\nCancelled after epoch %1 of %2: the best model so far is kept.")
                         .arg(done)
                         .arg(total));
  });
  connect(train_task_, &BackgroundTask::finished, this, [this] {
    setIdle(true);
    fillRuns();
    // The run just made is the one to look at (runs are listed oldest first).
    run_->setCurrentIndex(run_->count() - 1);
    refreshResults();
    emit runFinished();
  });
  connect(play_task_, &BackgroundTask::failed, this, [this](const QString& message) {
    playback_info_->setText(message);
    showError(this, tr("Generation failed"), message);
  });

  // Cross-validation above its learning curve: the same call as `pairlab crossval`.
  cv_folds_->setObjectName(QStringLiteral("crossvalFolds"));
  cv_folds_->setValue(trainer::CrossvalRequest{}.folds);
  cv_sizes_->setObjectName(QStringLiteral("crossvalSizes"));
  cv_sizes_->setToolTip(
      tr("Training takes per run, e.g. 9,24,48,all (all: the fold's whole pool)"));
  cv_augment_->setObjectName(QStringLiteral("crossvalAugment"));
  cv_augment_->addItem(tr("both"), QStringLiteral("both"));
  cv_augment_->addItem(tr("off"), QStringLiteral("off"));
  cv_augment_->addItem(tr("on"), QStringLiteral("on"));
  cv_start_->setObjectName(QStringLiteral("crossvalStart"));
  cv_start_->setToolTip(
      tr("Participant-disjoint folds; each method with its defaults and the form's epochs, "
         "patience and seed (the form's method with all of the form); every run is stored"));
  cv_cancel_->setObjectName(QStringLiteral("crossvalCancel"));
  cv_progress_->setRange(0, 1000);
  cv_status_->setObjectName(QStringLiteral("crossvalStatus"));
  cv_status_->setWordWrap(true);
  auto* cv_row = new QHBoxLayout;
  cv_row->addWidget(new QLabel(tr("Folds")));
  cv_row->addWidget(cv_folds_);
  cv_row->addWidget(new QLabel(tr("Sizes")));
  cv_row->addWidget(cv_sizes_, 1);
  cv_row->addWidget(new QLabel(tr("Augment")));
  cv_row->addWidget(cv_augment_);
  cv_row->addWidget(cv_start_);
  cv_row->addWidget(cv_cancel_);
  // The methods on a row of their own: beside the rest they would widen the window past 1024.
  auto* cv_methods = new QHBoxLayout;
  cv_methods->addWidget(new QLabel(tr("Methods")));
  for (trainer::Method m : trainer::all_methods()) {
    const QString code = QString::fromStdString(trainer::method_code(m));
    auto* box = new QCheckBox(code);
    box->setObjectName(QStringLiteral("crossvalMethod-") + code);
    box->setToolTip(QString::fromStdString(trainer::method_title(m)));
    box->setChecked(m.type().compared_by_default());
    cv_methods_.emplace_back(m, box);
    cv_methods->addWidget(box);
  }
  cv_methods->addStretch(1);
  auto* cv_layout = new QVBoxLayout(crossval_tab_);
  cv_layout->addLayout(cv_row);
  cv_layout->addLayout(cv_methods);
  auto* cv_state = new QHBoxLayout;
  cv_state->addWidget(cv_progress_);
  cv_state->addWidget(cv_status_, 1);
  cv_layout->addLayout(cv_state);
  cv_layout->addWidget(learning_curve_, 1);
  cv_cancel_->setEnabled(false);
  connect(cv_start_, &QPushButton::clicked, this, &TrainPage::startCrossval);
  connect(cv_cancel_, &QPushButton::clicked, this, &TrainPage::cancelCrossval);
  connect(crossval_task_, &BackgroundTask::progress, this,
          [this](double fraction, const QString& message) {
            cv_progress_->setValue(static_cast<int>(fraction * 1000));
            if (!message.isEmpty()) cv_status_->setText(message);
          });
  connect(crossval_task_, &BackgroundTask::failed, this, [this](const QString& message) {
    cv_status_->setText(tr("Cross-validation failed: %1").arg(message));
    showError(this, tr("Cross-validation failed"), message);
  });
  connect(crossval_task_, &BackgroundTask::cancelled, this, [this] {
    cv_status_->setText(cv_status_->text() +
                        tr(" — cancelled: the runs that were done are kept and shown."));
  });
  connect(crossval_task_, &BackgroundTask::finished, this, [this] {
    setIdle(true);
    fillRuns();
    refreshResults();
    emit crossvalFinished();
  });

  connect(delete_split_, &QToolButton::clicked, this, &TrainPage::deleteSplit);
  connect(split_task_, &BackgroundTask::failed, this, [this](const QString& message) {
    showError(this, tr("Cannot delete the split"), message);
  });
  connect(split_task_, &BackgroundTask::finished, this, [this] {
    reloadSplits();
    emit splitDeleted();
  });
  followMethod();
  setDocument(nullptr);
}

bool TrainPage::fieldShown(QWidget* field) const {
  int row = -1;
  QFormLayout::ItemRole role;
  form_->getWidgetPosition(field, &row, &role);
  return row >= 0 && form_->isRowVisible(row);
}

void TrainPage::followMethod() {
  // The chosen method's defaults in every field: a form filled for one method must not train
  // another.
  workspace_->choose_method(method_->currentData().toString().toStdString());
  hyper_form_->show();
}

QWidget* TrainPage::fieldWidget(const std::string& name) const {
  return hyper_form_->widget(name);
}
QSpinBox* TrainPage::hiddenBox() const {
  return qobject_cast<QSpinBox*>(fieldWidget("hidden"));
}
QSpinBox* TrainPage::epochsBox() const {
  return qobject_cast<QSpinBox*>(fieldWidget("epochs"));
}
QSpinBox* TrainPage::batchBox() const {
  return qobject_cast<QSpinBox*>(fieldWidget("batch"));
}
QSpinBox* TrainPage::patienceBox() const {
  return qobject_cast<QSpinBox*>(fieldWidget("patience"));
}
QSpinBox* TrainPage::layersBox() const {
  return qobject_cast<QSpinBox*>(fieldWidget("layers"));
}
QSpinBox* TrainPage::vogtWindowBox() const {
  return qobject_cast<QSpinBox*>(fieldWidget("vogt_window"));
}
QDoubleSpinBox* TrainPage::weightAbsBox() const {
  return qobject_cast<QDoubleSpinBox*>(fieldWidget("w_abs"));
}
QDoubleSpinBox* TrainPage::seedBox() const {
  return qobject_cast<QDoubleSpinBox*>(fieldWidget("seed"));
}

void TrainPage::showRefusal(const QString& message) {
  status_->setText(message);
}

TrainPage::~TrainPage() = default;

void TrainPage::setDocument(StudyDocument* document) {
  if (train_task_->running()) train_task_->cancel();
  if (crossval_task_->running()) crossval_task_->cancel();
  // Another study starts from the defaults: a form filled for one study must not train the next.
  if (document != document_) applyDefaults();
  document_ = document;
  playback_.reset();
  view_->clear();
  timeline_->setFrameCount(0, 30.0);
  timeline_->setMarkers({});
  chart_->clear();
  progress_->setValue(0);
  cv_progress_->setValue(0);
  cv_status_->clear();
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
  workspace_->reset();
  hyper_form_->show();
}

trainer::HyperParameters TrainPage::hyperParameters() const {
  return workspace_->hyper();
}

void TrainPage::setIdle(bool idle) {
  const bool open = document_ != nullptr;
  // A training run and a cross-validation share the two cores and the form: one at a time.
  const bool training_runs = train_task_->running();
  const bool crossval_runs = crossval_task_->running();
  idle = idle && !training_runs && !crossval_runs;
  start_->setEnabled(idle && open && split_->count() > 0);
  cancel_->setEnabled(training_runs);
  delete_split_->setEnabled(idle && open && split_->count() > 0 && !split_task_->running());
  for (QWidget* w :
       std::initializer_list<QWidget*>{split_, method_, labels_, cv_folds_, cv_sizes_, cv_augment_})
    w->setEnabled(idle && open);
  hyper_form_->setEnabled(idle && open);
  for (const auto& [method, box] : cv_methods_) box->setEnabled(idle && open);
  cv_start_->setEnabled(idle && open);
  cv_cancel_->setEnabled(crossval_runs);
  show_->setEnabled(open && take_->count() > 0);
}

}  // namespace pairlab::studio
