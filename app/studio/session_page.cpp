// The Session page: its widgets and what they are connected to, the study it works on and
// the pairing it remembers. The protocol flow is in session_page_flow.cpp, the device and the
// preview in session_page_device.cpp.

#include "app/studio/session_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QShowEvent>
#include <QSplitter>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

#include "app/studio/background_task.h"
#include "app/studio/live_view.h"
#include "app/studio/prompt_view.h"
#include "app/studio/session_link.h"
#include "app/studio/session_tables.h"
#include "app/studio/study_document.h"
#include "app/studio/study_settings.h"
#include "capture/device_list.h"
#include "capture/virtual_tracker.h"
#include "dataset/study.h"

namespace pairlab::studio {

using capture::SessionEvent;

namespace {

constexpr const char* kPairingSetting = "session/pairing";  // per study (study_settings.h)

struct ButtonSpec {
  SessionEvent event;
  const char* object_name;
  const char* text;
  QKeySequence key;
};

const std::vector<ButtonSpec>& buttonSpecs() {
  static const std::vector<ButtonSpec> specs = {
      {SessionEvent::Start, "recordButton", QT_TR_NOOP("Record  [Space]"), {}},
      {SessionEvent::StartAnyway, "startAnywayButton", QT_TR_NOOP("Start anyway  [F]"),
       QKeySequence(Qt::Key_F)},
      {SessionEvent::Stop, "stopButton", QT_TR_NOOP("Stop  [Space]"), {}},
      {SessionEvent::Accept, "acceptButton", QT_TR_NOOP("Accept  [A]"), QKeySequence(Qt::Key_A)},
      {SessionEvent::Retake, "retakeButton", QT_TR_NOOP("Retake  [R]"), QKeySequence(Qt::Key_R)},
      {SessionEvent::Skip, "skipButton", QT_TR_NOOP("Skip  [S]"), QKeySequence(Qt::Key_S)},
      {SessionEvent::UndoSkip, "undoSkipButton", QT_TR_NOOP("Undo skip  [U]"),
       QKeySequence(Qt::Key_U)},
      {SessionEvent::UndoAccept, "undoAcceptButton", QT_TR_NOOP("Undo accept  [Z]"),
       QKeySequence(Qt::Key_Z)},
  };
  return specs;
}

}  // namespace

SessionPage::SessionPage(QWidget* parent)
    : Page(parent),
      opener_(new BackgroundTask(this)),
      closer_(new BackgroundTask(this)),
      lister_(new BackgroundTask(this)),
      replayer_(new BackgroundTask(this)) {
  setObjectName(QStringLiteral("sessionPage"));
  options_.min_take_s = kDefaultMinTakeS;

  pairing_ = new QComboBox;
  pairing_->setObjectName(QStringLiteral("pairingBox"));
  pairing_->setMinimumContentsLength(6);
  uri_ = new QComboBox;
  uri_->setObjectName(QStringLiteral("deviceUriBox"));
  uri_->setEditable(true);
  uri_->setMinimumContentsLength(12);
  uri_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  uri_->addItem(QString::fromLatin1(kDefaultUri));
  uri_->setToolTip(tr("OpenNI2 device URI; the virtual Kinect takes seed=, speed=, faults"));
  tracker_ = new QComboBox;
  tracker_->setObjectName(QStringLiteral("trackerBox"));
  tracker_->setToolTip(
      tr("Skeleton tracker; by default the virtual Kinect's truth for it, else "
         "NiTE2 where installed, else PairLab's (pairlab devices lists them)"));
  for (const char* code : {"", "pairlab", "nite2", "virtual"})
    tracker_->addItem(*code ? QString::fromLatin1(code) : tr("default tracker"), code);
  // A short word: the top row must fit the lab's 1024 px window.
  keep_depth_ = new QCheckBox(tr("Depth"));
  keep_depth_->setObjectName(QStringLiteral("keepDepthBox"));
  keep_depth_->setChecked(true);
  keep_depth_->setToolTip(
      tr("Keep depth: with PairLab's tracker, each take keeps its depth beside the study "
         "(STUDY-depth/TAKE.oni) so it can be retracked later"));
  refresh_ = new QPushButton(tr("Refresh devices"));
  refresh_->setObjectName(QStringLiteral("refreshDevicesButton"));
  duration_ = new QDoubleSpinBox;
  duration_->setObjectName(QStringLiteral("takeLengthBox"));
  duration_->setRange(0.0, 600.0);
  duration_->setDecimals(1);
  duration_->setSuffix(tr(" s"));
  duration_->setSpecialValueText(tr("until Stop"));
  duration_->setValue(options_.duration_s);
  duration_->setToolTip(
      tr("Take length; a take stopped before the minimum length is kept as "
         "interrupted"));
  begin_ = new QPushButton(tr("Begin session"));
  begin_->setObjectName(QStringLiteral("beginButton"));

  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Pairing")));
  top->addWidget(pairing_);
  top->addSpacing(8);
  top->addWidget(new QLabel(tr("Device")));
  top->addWidget(uri_, 1);
  top->addWidget(tracker_);
  top->addWidget(keep_depth_);
  top->addWidget(refresh_);
  top->addSpacing(8);
  top->addWidget(new QLabel(tr("Take")));
  top->addWidget(duration_);
  top->addWidget(begin_);

  live_ = new LiveView;

  status_ = new QLabel(tr("No session: choose a pairing and a device, then Begin session."));
  status_->setObjectName(QStringLiteral("sessionStatus"));
  status_->setWordWrap(true);
  state_ = new QLabel;
  state_->setObjectName(QStringLiteral("stateLabel"));
  state_->setWordWrap(true);
  QFont bold = state_->font();
  bold.setPointSizeF(bold.pointSizeF() * 1.3);
  bold.setBold(true);
  state_->setFont(bold);
  prompt_ = new PromptView;
  countdown_ = new QLabel;
  countdown_->setObjectName(QStringLiteral("countdownLabel"));
  QFont huge = countdown_->font();
  huge.setPointSizeF(huge.pointSizeF() * 2.2);
  huge.setBold(true);
  countdown_->setFont(huge);

  preflight_ = new QTableView;
  preflight_->setObjectName(QStringLiteral("preflightTable"));
  preflight_model_ = new PreflightModel(preflight_);
  preflight_->setModel(preflight_model_);
  preflight_->horizontalHeader()->setStretchLastSection(true);
  preflight_->verticalHeader()->hide();
  preflight_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  preflight_->setSelectionMode(QAbstractItemView::NoSelection);
  preflight_->setFocusPolicy(Qt::NoFocus);
  preflight_->verticalHeader()->setDefaultSectionSize(24);

  counters_ = new QLabel;
  counters_->setObjectName(QStringLiteral("countersLabel"));
  counters_->setWordWrap(true);
  counters_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  review_ = new QLabel;
  review_->setObjectName(QStringLiteral("reviewLabel"));
  review_->setWordWrap(true);
  summary_ = new QLabel;
  summary_->setObjectName(QStringLiteral("sessionSummary"));
  summary_->setWordWrap(true);
  summary_->hide();

  auto* buttons = new QGridLayout;
  int index = 0;
  for (const auto& spec : buttonSpecs()) {
    auto* b = new QPushButton(tr(spec.text));
    b->setObjectName(QString::fromLatin1(spec.object_name));
    // The keys belong to the shortcuts, so a focused button never eats Space.
    b->setFocusPolicy(Qt::NoFocus);
    b->setMinimumHeight(32);
    b->setEnabled(false);
    // A button shown or hidden (the undo buttons) keeps its room: its neighbours never move.
    QSizePolicy policy = b->sizePolicy();
    policy.setRetainSizeWhenHidden(true);
    b->setSizePolicy(policy);
    connect(b, &QPushButton::clicked, this, [this, event = spec.event] { sendEvent(event); });
    buttons->addWidget(b, index / 3, index % 3);
    buttons_.emplace_back(spec.event, b);
    if (!spec.key.isEmpty()) {
      auto* shortcut = new QShortcut(spec.key, this);
      connect(shortcut, &QShortcut::activated, this,
              [this, event = spec.event] { sendEvent(event); });
    }
    ++index;
  }
  replay_ = new QPushButton(tr("Replay  [P]"));
  replay_->setObjectName(QStringLiteral("replayButton"));
  replay_->setFocusPolicy(Qt::NoFocus);
  replay_->setMinimumHeight(32);
  replay_->setEnabled(false);
  replay_->setToolTip(tr("Play the take under review before accepting it"));
  connect(replay_, &QPushButton::clicked, this, [this] {
    if (replaying())
      stopReplay();
    else
      replayTake();
  });
  buttons->addWidget(replay_, index / 3, index % 3);
  for (int column = 0; column < 3; ++column) buttons->setColumnStretch(column, 1);
  auto* replay_key = new QShortcut(QKeySequence(Qt::Key_P), this);
  connect(replay_key, &QShortcut::activated, this, [this] {
    if (replaying())
      stopReplay();
    else
      replayTake();
  });
  // Space is record and stop: one key for the operator's free hand.
  auto* space = new QShortcut(QKeySequence(Qt::Key_Space), this);
  connect(space, &QShortcut::activated, this, [this] {
    if (!view_) return;
    if (eventAllowed(*view_, SessionEvent::Start))
      sendEvent(SessionEvent::Start);
    else if (eventAllowed(*view_, SessionEvent::Stop))
      sendEvent(SessionEvent::Stop);
  });

  // The right-hand side reads from across the room: the prompt takes what the rest leaves. The
  // buttons sit at its foot, under every text that comes and goes (the countdown, the review,
  // the status line, the summary), so they stay put under the operator's mouse: what grows
  // takes its room from the prompt.
  auto* side = new QWidget;
  auto* side_layout = new QVBoxLayout(side);
  side_layout->setContentsMargins(0, 0, 0, 0);
  side_layout->addWidget(state_);
  side_layout->addWidget(prompt_, 1);
  side_layout->addWidget(countdown_);
  side_layout->addWidget(summary_);
  side_layout->addWidget(review_);
  side_layout->addWidget(status_);
  side_layout->addLayout(buttons);

  progress_ = new QTableView;
  progress_->setObjectName(QStringLiteral("progressTable"));
  progress_model_ = new SessionCellsModel(progress_);
  progress_->setModel(progress_model_);
  progress_->horizontalHeader()->setStretchLastSection(true);
  progress_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  progress_->verticalHeader()->hide();
  progress_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  progress_->setSelectionMode(QAbstractItemView::NoSelection);
  progress_->setFocusPolicy(Qt::NoFocus);
  progress_->verticalHeader()->setDefaultSectionSize(20);
  progress_->setMinimumHeight(150);

  tabs_ = new QTabWidget;
  tabs_->setObjectName(QStringLiteral("sessionTabs"));
  tabs_->setFocusPolicy(Qt::NoFocus);
  tabs_->addTab(progress_, tr("This session's cells"));
  tabs_->addTab(preflight_, tr("Pre-flight"));
  auto* counters_scroll = new QWidget;
  (new QVBoxLayout(counters_scroll))->addWidget(counters_, 1);
  tabs_->addTab(counters_scroll, tr("Counters"));

  auto* left = new QSplitter(Qt::Vertical);
  left->addWidget(live_);
  left->addWidget(tabs_);
  left->setStretchFactor(0, 3);
  left->setStretchFactor(1, 2);
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(left);
  split->addWidget(side);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  side->setMinimumWidth(340);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(split, 1);

  connect(begin_, &QPushButton::clicked, this, [this] {
    if (worker_)
      endSession();
    else
      beginSession();
  });
  connect(refresh_, &QPushButton::clicked, this, &SessionPage::refreshDevices);
  connect(pairing_, &QComboBox::currentIndexChanged, this, [this] { fillProgress(); });
  connect(pairing_, &QComboBox::activated, this, &SessionPage::rememberPairing);
  for (auto* task : {opener_, closer_, lister_})
    connect(task, &BackgroundTask::finished, this, &SessionPage::updateControls);
  connect(opener_, &BackgroundTask::failed, this, [this](const QString& message) {
    if (link_) link_->release();
    link_.reset();
    status_->setText(tr("The session could not begin: %1").arg(message));
    status_->setStyleSheet(QStringLiteral("color: #b00000;"));
    showError(this, tr("Session"), message);
  });
  connect(lister_, &BackgroundTask::failed, this, [this](const QString& message) {
    status_->setText(tr("Listing devices failed: %1").arg(message));
  });
  connect(replayer_, &BackgroundTask::failed, this, [this](const QString& message) {
    status_->setText(tr("Replay failed: %1").arg(message));
  });

  timer_.setInterval(kTimerMs);
  connect(&timer_, &QTimer::timeout, this, &SessionPage::onTimer);
  connect(&replay_timer_, &QTimer::timeout, this, &SessionPage::onReplayTimer);
  updateControls();
}

SessionPage::~SessionPage() {
  timer_.stop();
  if (link_) link_->release();
  endSession();
}

void SessionPage::setDocument(StudyDocument* document) {
  const bool another = document_ != document;
  if (another) {
    endSession();
    // A device address typed for one study (a fault-injection URI, say) is not the next's.
    uri_->setCurrentText(QString::fromLatin1(kDefaultUri));
  }
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (another) {
    // The pairing this study was last recorded with (or chosen for), not the last study's.
    const QSignalBlocker block(pairing_);
    pairing_->clear();
  }
  if (document_) {
    // A plan made after the page was first seen enables Begin session.
    connect(document_, &StudyDocument::planChanged, this, [this] {
      fillPairings();
      fillProgress();
      updateControls();
    });
    connect(document_, &StudyDocument::participantsChanged, this, [this] {
      fillPairings();
      updateControls();
    });
  }
  fillPairings();
  fillProgress();
  updateControls();
}

void SessionPage::setSessionOptions(const capture::SessionOptions& options) {
  options_ = options;
  duration_->setValue(options.duration_s);
}

void SessionPage::rememberPairing() {
  if (document_ && pairing_->currentIndex() >= 0)
    setStudySetting(document_->path(), QString::fromLatin1(kPairingSetting),
                    pairing_->currentData());
}

bool SessionPage::selectPairing(Id pairing_id) {
  const int row = pairing_->findData(QVariant::fromValue<qlonglong>(pairing_id));
  if (row < 0) return false;
  pairing_->setCurrentIndex(row);
  return true;
}

bool SessionPage::busy() const {
  return opener_->running() || closer_->running();
}

QPushButton* SessionPage::button(SessionEvent event) const {
  for (const auto& [e, b] : buttons_)
    if (e == event) return b;
  return nullptr;
}

void SessionPage::fillPairings() {
  QVariant current = pairing_->currentData();
  if (!current.isValid() && document_)
    current = studySetting(document_->path(), QString::fromLatin1(kPairingSetting));
  const QSignalBlocker block(pairing_);
  pairing_->clear();
  if (!document_) return;
  for (const auto& p : document_->snapshot().pairings)
    pairing_->addItem(document_->participantCode(p.participant_a) + QStringLiteral("–") +
                          document_->participantCode(p.participant_b),
                      QVariant::fromValue<qlonglong>(p.id));
  const int row = pairing_->findData(QVariant::fromValue<qlonglong>(current.toLongLong()));
  if (row >= 0) pairing_->setCurrentIndex(row);
  if (worker_ || busy()) return;
  // An empty pairing box says why and where the pairings come from.
  status_->setText(pairing_->count() == 0
                       ? tr("This study has no pairings yet: make the plan first (Study > Make "
                            "plan…, or Make plan… on the Grid).")
                       : tr("No session: choose a pairing and a device, then Begin session."));
}

void SessionPage::showEvent(QShowEvent* event) {
  Page::showEvent(event);
  // Devices are listed the first time the page is seen, not when the window is built.
  if (!listed_once_) {
    listed_once_ = true;
    refreshDevices();
  }
}

}  // namespace pairlab::studio
