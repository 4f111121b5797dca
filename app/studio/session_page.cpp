#include "app/studio/session_page.h"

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
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

#include "app/studio/background_task.h"
#include "app/studio/live_view.h"
#include "app/studio/study_document.h"
#include "capture/device_list.h"
#include "capture/virtual_tracker.h"

namespace pairlab::studio {

using capture::SessionEvent;
using capture::SessionState;

// The bridge from the capture thread to the page: the Session's on_change posts one queued call
// at a time (pending), and never after the page let go of the link (page == nullptr).
struct SessionLink {
  std::mutex mutex;
  SessionPage* page = nullptr;
  std::atomic<bool> pending{false};

  void notify() {
    if (pending.exchange(true)) return;
    std::lock_guard lock(mutex);
    if (page) QMetaObject::invokeMethod(page, "onSessionChanged", Qt::QueuedConnection);
  }
  void release() {
    std::lock_guard lock(mutex);
    page = nullptr;
  }
};

namespace {

constexpr int kTimerMs = 33;  // the sensor's rate; repaints are coalesced to it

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
  };
  return specs;
}

QString stateText(SessionState state) {
  switch (state) {
    case SessionState::ChoosePairing:
      return QObject::tr("Choose a pairing");
    case SessionState::Preparing:
      return QObject::tr("Preparing");
    case SessionState::Countdown:
      return QObject::tr("Countdown");
    case SessionState::Recording:
      return QObject::tr("Recording");
    case SessionState::Review:
      return QObject::tr("Review the take");
    case SessionState::Finished:
      return QObject::tr("Session finished");
  }
  return {};
}

QColor statusColour(CellStatus status) {
  switch (status) {
    case CellStatus::Accepted:
      return {190, 230, 190};
    case CellStatus::Recorded:
      return {250, 235, 170};
    case CellStatus::Rejected:
      return {245, 190, 190};
    case CellStatus::Pending:
      break;
  }
  return {};
}

bool allowed(const capture::SessionView& view, SessionEvent event) {
  return std::find(view.allowed.begin(), view.allowed.end(), event) != view.allowed.end();
}

}  // namespace

SessionPage::SessionPage(QWidget* parent)
    : Page(parent),
      opener_(new BackgroundTask(this)),
      closer_(new BackgroundTask(this)),
      lister_(new BackgroundTask(this)) {
  setObjectName(QStringLiteral("sessionPage"));

  pairing_ = new QComboBox;
  pairing_->setObjectName(QStringLiteral("pairingBox"));
  pairing_->setMinimumContentsLength(6);
  uri_ = new QComboBox;
  uri_->setObjectName(QStringLiteral("deviceUriBox"));
  uri_->setEditable(true);
  uri_->setMinimumContentsLength(20);
  uri_->addItem(QString::fromLatin1(kDefaultUri));
  uri_->setToolTip(tr("OpenNI2 device URI; the virtual Kinect takes seed=, speed=, faults"));
  refresh_ = new QPushButton(tr("Refresh devices"));
  refresh_->setObjectName(QStringLiteral("refreshDevicesButton"));
  duration_ = new QDoubleSpinBox;
  duration_->setObjectName(QStringLiteral("takeLengthBox"));
  duration_->setRange(0.0, 600.0);
  duration_->setDecimals(1);
  duration_->setSuffix(tr(" s"));
  duration_->setSpecialValueText(tr("until Stop"));
  duration_->setValue(options_.duration_s);
  begin_ = new QPushButton(tr("Begin session"));
  begin_->setObjectName(QStringLiteral("beginButton"));

  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Pairing")));
  top->addWidget(pairing_);
  top->addSpacing(12);
  top->addWidget(new QLabel(tr("Device")));
  top->addWidget(uri_, 1);
  top->addWidget(refresh_);
  top->addSpacing(12);
  top->addWidget(new QLabel(tr("Take length")));
  top->addWidget(duration_);
  top->addWidget(begin_);

  live_ = new LiveView;

  status_ = new QLabel(tr("No session: choose a pairing and a device, then Begin session."));
  status_->setObjectName(QStringLiteral("sessionStatus"));
  status_->setWordWrap(true);
  prompt_ = new QLabel;
  prompt_->setObjectName(QStringLiteral("promptLabel"));
  prompt_->setWordWrap(true);
  prompt_->setTextFormat(Qt::RichText);
  QFont big = prompt_->font();
  big.setPointSizeF(big.pointSizeF() * 1.8);
  prompt_->setFont(big);
  countdown_ = new QLabel;
  countdown_->setObjectName(QStringLiteral("countdownLabel"));
  QFont huge = countdown_->font();
  huge.setPointSizeF(huge.pointSizeF() * 2.6);
  huge.setBold(true);
  countdown_->setFont(huge);

  preflight_ = new QTableWidget(0, 3);
  preflight_->setObjectName(QStringLiteral("preflightTable"));
  preflight_->setHorizontalHeaderLabels({tr("Check"), tr("OK"), tr("Detail")});
  preflight_->horizontalHeader()->setStretchLastSection(true);
  preflight_->verticalHeader()->hide();
  preflight_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  preflight_->setSelectionMode(QAbstractItemView::NoSelection);
  preflight_->setFocusPolicy(Qt::NoFocus);
  preflight_->setMinimumHeight(120);
  preflight_->verticalHeader()->setDefaultSectionSize(28);
  auto* preflight_box = new QGroupBox(tr("Pre-flight"));
  (new QVBoxLayout(preflight_box))->addWidget(preflight_);

  counters_ = new QLabel;
  counters_->setObjectName(QStringLiteral("countersLabel"));
  counters_->setWordWrap(true);
  review_ = new QLabel;
  review_->setObjectName(QStringLiteral("reviewLabel"));
  review_->setWordWrap(true);

  auto* buttons = new QGridLayout;
  int index = 0;
  for (const auto& spec : buttonSpecs()) {
    auto* b = new QPushButton(tr(spec.text));
    b->setObjectName(QString::fromLatin1(spec.object_name));
    // The keys belong to the shortcuts, so a focused button never eats Space.
    b->setFocusPolicy(Qt::NoFocus);
    b->setMinimumHeight(36);
    b->setEnabled(false);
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
  // Space is record and stop: one key for the operator's free hand.
  auto* space = new QShortcut(QKeySequence(Qt::Key_Space), this);
  connect(space, &QShortcut::activated, this, [this] {
    if (!view_) return;
    if (allowed(*view_, SessionEvent::Start))
      sendEvent(SessionEvent::Start);
    else if (allowed(*view_, SessionEvent::Stop))
      sendEvent(SessionEvent::Stop);
  });

  auto* side = new QWidget;
  auto* side_layout = new QVBoxLayout(side);
  side_layout->setContentsMargins(0, 0, 0, 0);
  side_layout->addWidget(prompt_);
  side_layout->addWidget(countdown_);
  side_layout->addWidget(status_);
  side_layout->addLayout(buttons);
  side_layout->addWidget(review_);
  side_layout->addWidget(counters_);
  side_layout->addWidget(preflight_box);
  side_layout->addStretch(1);

  progress_ = new QTableWidget(0, 5);
  progress_->setObjectName(QStringLiteral("progressTable"));
  progress_->setHorizontalHeaderLabels(
      {tr("#"), tr("Condition"), tr("Repetition"), tr("Status"), tr("Takes")});
  progress_->horizontalHeader()->setStretchLastSection(true);
  progress_->verticalHeader()->hide();
  progress_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  progress_->setSelectionMode(QAbstractItemView::NoSelection);
  progress_->setFocusPolicy(Qt::NoFocus);
  progress_->verticalHeader()->setDefaultSectionSize(24);
  auto* progress_box = new QGroupBox(tr("This session's cells"));
  (new QVBoxLayout(progress_box))->addWidget(progress_);

  auto* upper = new QSplitter(Qt::Horizontal);
  upper->addWidget(live_);
  upper->addWidget(side);
  upper->setStretchFactor(0, 3);
  upper->setStretchFactor(1, 2);
  auto* vertical = new QSplitter(Qt::Vertical);
  vertical->addWidget(upper);
  vertical->addWidget(progress_box);
  vertical->setStretchFactor(0, 3);
  vertical->setStretchFactor(1, 1);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(vertical, 1);

  connect(begin_, &QPushButton::clicked, this, [this] {
    if (session_)
      endSession();
    else
      beginSession();
  });
  connect(refresh_, &QPushButton::clicked, this, &SessionPage::refreshDevices);
  connect(pairing_, &QComboBox::currentIndexChanged, this, [this] { fillProgress(); });
  for (auto* task : {opener_, closer_, lister_})
    connect(task, &BackgroundTask::finished, this, &SessionPage::updateControls);
  connect(opener_, &BackgroundTask::failed, this, [this](const QString& message) {
    if (link_) link_->release();
    link_.reset();
    status_->setText(tr("The session could not begin: %1").arg(message));
    showError(this, tr("Session"), message);
  });
  connect(lister_, &BackgroundTask::failed, this, [this](const QString& message) {
    status_->setText(tr("Listing devices failed: %1").arg(message));
  });

  timer_.setInterval(kTimerMs);
  connect(&timer_, &QTimer::timeout, this, &SessionPage::onTimer);
  updateControls();
}

SessionPage::~SessionPage() {
  timer_.stop();
  if (link_) link_->release();
  endSession();
}

void SessionPage::setDocument(StudyDocument* document) {
  if (document_ != document) endSession();
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) {
    connect(document_, &StudyDocument::planChanged, this, [this] {
      fillPairings();
      fillProgress();
    });
    connect(document_, &StudyDocument::participantsChanged, this, &SessionPage::fillPairings);
  }
  fillPairings();
  fillProgress();
  updateControls();
}

void SessionPage::setSessionOptions(const capture::SessionOptions& options) {
  options_ = options;
  duration_->setValue(options.duration_s);
}

void SessionPage::setDeviceUri(const QString& uri) {
  uri_->setCurrentText(uri);
}

QString SessionPage::deviceUri() const {
  return uri_->currentText().trimmed();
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

bool SessionPage::listingDevices() const {
  return lister_->running();
}

QPushButton* SessionPage::button(SessionEvent event) const {
  for (const auto& [e, b] : buttons_)
    if (e == event) return b;
  return nullptr;
}

void SessionPage::beginSession() {
  // Listing reads the devices' modes, which disturbs a stream being opened: one at a time.
  if (!document_ || session_ || busy() || lister_->running()) return;
  if (pairing_->currentIndex() < 0) {
    showError(this, tr("Session"), tr("The study has no pairing to record."));
    return;
  }
  const std::string uri = deviceUri().toStdString();
  if (uri.empty()) {
    showError(this, tr("Session"), tr("Enter a device URI (e.g. %1).").arg(kDefaultUri));
    return;
  }
  const Id pairing = pairing_->currentData().toLongLong();
  const std::filesystem::path path = document_->path();
  capture::SessionOptions options = options_;
  options.duration_s = duration_->value();
  auto link = std::make_shared<SessionLink>();
  link->page = this;
  link_ = link;
  status_->setText(tr("Opening %1 ...").arg(QString::fromStdString(uri)));
  opener_->run<std::shared_ptr<capture::Session>>(
      [path, uri, options, pairing, link](TaskContext&) {
        auto session = std::make_shared<capture::Session>(
            path, [uri] { return capture::open_tracker(uri); }, options);
        session->set_on_change([link] { link->notify(); });
        session->choose_pairing(pairing);
        return session;
      },
      [this](std::shared_ptr<capture::Session> session) { adopt(std::move(session)); });
  updateControls();
}

void SessionPage::adopt(std::shared_ptr<capture::Session> session) {
  session_ = std::move(session);
  view_.reset();
  shown_state_.reset();
  shown_depth_ = nullptr;
  dirty_ = true;
  timer_.start();
  refresh();
  updateControls();
  emit opened();
}

void SessionPage::endSession() {
  timer_.stop();
  if (link_) link_->release();
  link_.reset();
  if (session_) {
    // Closing ends a take under way and joins the capture thread: off the GUI thread.
    auto holder = std::make_shared<std::shared_ptr<capture::Session>>(std::move(session_));
    if (!closer_->start([holder](TaskContext&) { holder->reset(); })) holder->reset();
    emit closed();
  }
  session_.reset();
  view_.reset();
  shown_state_.reset();
  live_->clear();
  prompt_->clear();
  countdown_->clear();
  review_->clear();
  counters_->clear();
  preflight_->setRowCount(0);
  if (document_) document_->reloadTakes();
  updateControls();
}

void SessionPage::refreshDevices() {
  if (lister_->running() || session_ || opener_->running()) return;
  refresh_->setEnabled(false);
  lister_->run<capture::DeviceListing>(
      [](TaskContext&) { return capture::list_devices(true); },
      [this](capture::DeviceListing listing) {
        const QString current = uri_->currentText();
        uri_->clear();
        uri_->addItem(QString::fromLatin1(kDefaultUri));
        for (const auto& device : listing.devices) {
          const QString uri = QString::fromStdString(device.uri);
          if (uri_->findText(uri) < 0) {
            uri_->addItem(uri);
            uri_->setItemData(uri_->count() - 1,
                              QString::fromStdString(device.vendor + " " + device.name),
                              Qt::ToolTipRole);
          }
        }
        uri_->setCurrentText(current);
        if (!listing.openni_error.empty())
          status_->setText(tr("OpenNI2: %1").arg(QString::fromStdString(listing.openni_error)));
        else if (!session_)
          status_->setText(
              tr("%1 OpenNI2 device(s), %2 Kinect(s) on USB%3")
                  .arg(listing.devices.size())
                  .arg(listing.usb.kinects.size())
                  .arg(listing.usb.warnings.empty()
                           ? QString()
                           : QStringLiteral(": ") +
                                 QString::fromStdString(listing.usb.warnings.front())));
        emit devicesListed(static_cast<int>(listing.devices.size()));
      });
  updateControls();
}

bool SessionPage::sendEvent(SessionEvent event) {
  if (!session_) return false;
  bool accepted = false;
  try {
    accepted = session_->handle(event);
  } catch (const std::exception& e) {
    showError(this, tr("Session"), QString::fromStdString(e.what()));
  }
  dirty_ = true;
  refresh();
  return accepted;
}

void SessionPage::onSessionChanged() {
  if (link_) link_->pending = false;
  dirty_ = true;
}

void SessionPage::onTimer() {
  if (!session_) return;
  try {
    session_->tick();
  } catch (const std::exception& e) {
    status_->setText(tr("Session error: %1").arg(QString::fromStdString(e.what())));
  }
  // The countdown and the elapsed time move without a new frame.
  const bool timed =
      view_ && (view_->state == SessionState::Countdown || view_->state == SessionState::Recording);
  if (dirty_ || timed) refresh();
}

void SessionPage::refresh() {
  if (!session_) return;
  dirty_ = false;
  view_ = session_->view();
  const capture::SessionView& view = *view_;

  if (shown_state_ != view.state) {
    // The session wrote cell and take statuses through its own connection: re-read them.
    shown_state_ = view.state;
    if (document_) document_->reloadTakes();
  }

  QString status = stateText(view.state);
  if (!view.live.sensor_open) {
    status += QStringLiteral(" — ") +
              tr("<b>sensor not streaming</b>%1; the session goes on and reconnects by itself")
                  .arg(view.live.error.empty()
                           ? QString()
                           : QStringLiteral(": ") +
                                 QString::fromStdString(view.live.error).toHtmlEscaped());
    status_->setStyleSheet(QStringLiteral("color: #b00000;"));
  } else {
    status_->setStyleSheet({});
  }
  if (!view.message.empty())
    status += QStringLiteral("<br>") + QString::fromStdString(view.message).toHtmlEscaped();
  status_->setText(status);

  if (view.prompt) {
    const auto& p = *view.prompt;
    prompt_->setText(tr("<b>%1 · cell %2 of %3 · attempt %4</b><br>%5")
                         .arg(QString::fromStdString(p.condition))
                         .arg(p.cell_number)
                         .arg(p.cell_total)
                         .arg(p.attempt)
                         .arg(QString::fromStdString(p.text).toHtmlEscaped()));
  } else {
    prompt_->setText(view.state == SessionState::Finished
                         ? tr("<b>Every cell of this pairing is done.</b>")
                         : QString());
  }

  switch (view.state) {
    case SessionState::Countdown:
      countdown_->setText(
          QString::number(std::max(1, static_cast<int>(std::ceil(view.countdown_left_s)))));
      break;
    case SessionState::Recording:
      countdown_->setText(view.duration_s > 0
                              ? tr("● %1 / %2 s")
                                    .arg(view.recording_elapsed_s, 0, 'f', 1)
                                    .arg(view.duration_s, 0, 'f', 1)
                              : tr("● %1 s").arg(view.recording_elapsed_s, 0, 'f', 1));
      break;
    default:
      countdown_->clear();
  }

  if (view.state == SessionState::Review && view.last_take) {
    const auto& t = *view.last_take;
    QString text = tr("Take %1: <b>%2</b>, %3 frames, %4 s")
                       .arg(t.take_id)
                       .arg(QString::fromStdString(take_status_code(t.status)))
                       .arg(t.frames)
                       .arg(t.seconds, 0, 'f', 1);
    if (!t.note.empty()) text += QStringLiteral("<br>") + QString::fromStdString(t.note);
    for (const auto& w : t.warnings)
      text += QStringLiteral("<br>⚠ ") + QString::fromStdString(w).toHtmlEscaped();
    review_->setText(text);
  } else {
    review_->clear();
  }

  showPreflight(view.preflight);
  showCounters(view);
  showLive(view);
  for (const auto& [event, b] : buttons_) b->setEnabled(allowed(view, event));
  fillProgress();
}

void SessionPage::showPreflight(const capture::PreflightReport& report) {
  preflight_->setRowCount(static_cast<int>(report.checks.size()));
  for (int row = 0; row < static_cast<int>(report.checks.size()); ++row) {
    const auto& check = report.checks[static_cast<std::size_t>(row)];
    const QString values[] = {QString::fromStdString(check.name),
                              check.ok ? tr("ok") : tr("failed"),
                              QString::fromStdString(check.detail)};
    for (int column = 0; column < 3; ++column) {
      auto* item = preflight_->item(row, column);
      if (!item) {
        item = new QTableWidgetItem;
        preflight_->setItem(row, column, item);
      }
      item->setText(values[column]);
      if (column == 1) item->setForeground(check.ok ? QColor(0, 130, 0) : QColor(190, 0, 0));
    }
  }
}

void SessionPage::showCounters(const capture::SessionView& view) {
  const auto& r = view.live.take_report;
  counters_->setText(
      tr("Frames: %1 from the sensor · recorded %2 · <b>dropped %3</b> · queued %4<br>"
         "Tracking lost: <b>A %5</b> frames, <b>B %6</b> frames · id changes %7 · "
         "extra bodies %8 frames · disconnects %9")
          .arg(view.live.frames)
          .arg(view.recorder.committed)
          .arg(view.recorder.dropped)
          .arg(view.recorder.queued)
          .arg(r.frames_a_absent)
          .arg(r.frames_b_absent)
          .arg(r.id_changes)
          .arg(r.frames_with_extra_bodies)
          .arg(view.live.disconnects));
}

void SessionPage::showLive(const capture::SessionView& view) {
  const auto* depth = view.live.depth.get();
  if (depth != shown_depth_) {
    shown_depth_ = depth;
    live_->setDepth(depth);
  }
  if (!view.live.latest || view.live.layout.empty()) {
    live_->setSkeletons({}, {});
    return;
  }
  const Layout* layout = nullptr;
  try {
    layout = &layout_by_name(view.live.layout);
  } catch (const std::invalid_argument&) {
    live_->setSkeletons({}, {});
    return;
  }
  const int width = depth ? depth->width : 512;
  const int height = depth ? depth->height : 424;
  const Frame& frame = view.live.latest->frame;
  live_->setSkeletons(projectSkeleton(*layout, frame.a, width, height),
                      projectSkeleton(*layout, frame.b, width, height));
}

void SessionPage::fillPairings() {
  const QVariant current = pairing_->currentData();
  pairing_->clear();
  if (!document_) return;
  for (const auto& p : document_->snapshot().pairings)
    pairing_->addItem(document_->participantCode(p.participant_a) + QStringLiteral("–") +
                          document_->participantCode(p.participant_b),
                      QVariant::fromValue<qlonglong>(p.id));
  const int row = pairing_->findData(current);
  if (row >= 0) pairing_->setCurrentIndex(row);
}

void SessionPage::fillProgress() {
  if (!document_ || pairing_->currentIndex() < 0) {
    progress_->setRowCount(0);
    return;
  }
  const Id pairing =
      view_ && view_->pairing_id ? *view_->pairing_id : pairing_->currentData().toLongLong();
  const auto& snapshot = document_->snapshot();
  std::vector<const PlanCell*> cells;
  for (const auto& cell : snapshot.cells)
    if (cell.pairing_id == pairing) cells.push_back(&cell);
  const Id current = view_ && view_->prompt ? view_->prompt->cell_id : 0;
  progress_->setRowCount(static_cast<int>(cells.size()));
  for (int row = 0; row < static_cast<int>(cells.size()); ++row) {
    const PlanCell& cell = *cells[static_cast<std::size_t>(row)];
    QString condition = QStringLiteral("?");
    for (const auto& c : snapshot.conditions)
      if (c.id == cell.condition_id) condition = QString::fromStdString(c.code());
    const auto takes = std::count_if(snapshot.takes.begin(), snapshot.takes.end(),
                                     [&](const Take& t) { return t.plan_cell_id == cell.id; });
    const QString values[] = {QString::number(row + 1), condition, QString::number(cell.repetition),
                              QString::fromStdString(cell_status_code(cell.status)),
                              QString::number(takes)};
    for (int column = 0; column < 5; ++column) {
      auto* item = progress_->item(row, column);
      if (!item) {
        item = new QTableWidgetItem;
        progress_->setItem(row, column, item);
      }
      item->setText(values[column]);
      item->setData(Qt::UserRole, QVariant::fromValue<qlonglong>(cell.id));
      const QColor colour = cell.id == current ? QColor(170, 200, 250) : statusColour(cell.status);
      item->setData(Qt::BackgroundRole, colour.isValid() ? QVariant(QBrush(colour)) : QVariant());
      QFont font = item->font();
      font.setBold(cell.id == current);
      item->setFont(font);
      if (cell.id == current && column == 0) progress_->scrollToItem(item);
    }
  }
}

void SessionPage::updateControls() {
  const bool idle = !session_ && !busy();
  pairing_->setEnabled(idle && document_);
  uri_->setEnabled(idle);
  duration_->setEnabled(idle);
  begin_->setText(session_ ? tr("End session") : tr("Begin session"));
  begin_->setEnabled(document_ && !opener_->running() && !lister_->running() &&
                     (session_ || pairing_->count() > 0));
  refresh_->setEnabled(idle && !lister_->running());
  if (!session_)
    for (const auto& [event, b] : buttons_) b->setEnabled(false);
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
