// The Session page's protocol flow: a session begun, its events sent, its state, prompt, plan
// progress and buttons shown as the capture thread changes it, and the session ended.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEventLoop>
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
#include "app/studio/session_page.h"
#include "app/studio/session_tables.h"
#include "app/studio/session_worker.h"
#include "app/studio/study_document.h"
#include "app/studio/study_settings.h"
#include "capture/device_list.h"
#include "capture/virtual_tracker.h"
#include "dataset/study.h"

namespace pairlab::studio {

using capture::SessionEvent;
using capture::SessionState;

namespace {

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

}  // namespace

void SessionPage::beginSession() {
  // Listing reads the devices' modes, which disturbs a stream being opened: one at a time.
  if (!document_ || worker_) return;
  if (busy() || lister_->running()) {
    // Never a click that does nothing without a word.
    status_->setText(lister_->running() ? tr("Reading the device list; Begin once it is done.")
                                        : tr("The last session is still closing; Begin again."));
    return;
  }
  if (pairing_->currentIndex() < 0) {
    showError(this, tr("Session"), tr("The study has no pairing to record."));
    return;
  }
  const std::string uri = deviceUri().toStdString();
  if (uri.empty()) {
    showError(this, tr("Session"), tr("Enter a device URI (e.g. %1).").arg(kDefaultUri));
    return;
  }
  capture::TrackerRequest tracker;
  if (const QString code = tracker_->currentData().toString(); !code.isEmpty())
    tracker.choice = capture::tracker_choice_from_code(code.toStdString());
  const Id pairing = pairing_->currentData().toLongLong();
  const std::filesystem::path path = document_->path();
  rememberPairing();
  capture::SessionOptions options = options_;
  options.duration_s = duration_->value();
  // The same rule as `pairlab session`: the keeper is connected only by PairLab's depth stream.
  capture::TrackerRequest session_tracker = tracker;
  if (keep_depth_->isChecked()) {
    session_tracker.depth_keeper = std::make_shared<capture::DepthKeeper>();
    options.capture.depth = session_tracker.depth_keeper;
  }
  auto link = std::make_shared<SessionLink>();
  link->page = this;
  link_ = link;
  status_->setText(tr("Opening %1 ...").arg(QString::fromStdString(uri)));
  opener_->run<std::shared_ptr<SessionWorker>>(
      [path, uri, tracker, session_tracker, options, pairing, link](TaskContext&) {
        // The device is tried once before the session exists: a wrong address is one clear
        // message, never an open session whose Record does nothing.
        if (uri.rfind("pairlab-virtual://", 0) != 0) {
          const auto listing = capture::list_devices(false);
          const bool known = std::any_of(listing.devices.begin(), listing.devices.end(),
                                         [&](const auto& d) { return d.uri == uri; });
          if (!known) {
            std::string found;
            for (const auto& d : listing.devices) found += (found.empty() ? "" : ", ") + d.uri;
            throw std::runtime_error("no OpenNI2 device at " + uri +
                                     " (found: " + (found.empty() ? std::string("none") : found) +
                                     "; Refresh devices lists them)");
          }
        }
        try {
          capture::probe_tracker(uri, tracker);
        } catch (const std::exception& e) {
          throw std::runtime_error("the device " + uri + " could not be opened: " + e.what());
        }
        auto session = std::make_shared<capture::Session>(
            path, [uri, session_tracker] { return capture::open_tracker(uri, session_tracker); },
            options);
        session->choose_pairing(pairing);
        return std::make_shared<SessionWorker>(
            std::move(session), std::chrono::milliseconds(kTimerMs), [link] { link->notify(); });
      },
      [this](std::shared_ptr<SessionWorker> worker) { adopt(std::move(worker)); });
  updateControls();
}

void SessionPage::adopt(std::shared_ptr<SessionWorker> worker) {
  worker_ = std::move(worker);
  view_.reset();
  shown_state_.reset();
  seen_takes_.clear();
  began_at_ = std::chrono::steady_clock::now();
  summary_->hide();
  status_->setStyleSheet({});
  shown_depth_ = nullptr;
  dirty_ = true;
  timer_.start();
  refresh();
  updateControls();
  emit opened();
}

void SessionPage::endSession() {
  timer_.stop();
  stopReplay();
  if (link_) link_->release();
  link_.reset();
  // An event still waiting for its answer gets none: the worker finishes it before it closes.
  if (waiting_) waiting_->quit();
  if (worker_) {
    // Closing finishes the events sent, ends a take under way and joins the capture thread and
    // the worker: off the GUI thread. What the session did is taken from its last copy.
    if (const auto latest = worker_->latest(); latest.view) view_ = latest.view;
    auto holder = std::make_shared<std::shared_ptr<SessionWorker>>(std::move(worker_));
    if (!closer_->start([holder](TaskContext&) { holder->reset(); })) holder->reset();
    // What this session did stays on screen after it ended.
    summary_->setText(summaryText());
    summary_->show();
    emit closed();
  }
  worker_.reset();
  view_.reset();
  shown_state_.reset();
  live_->clear();
  prompt_->clear();
  state_->clear();
  countdown_->clear();
  review_->clear();
  counters_->clear();
  preflight_model_->set({});
  if (document_) document_->refreshTakes();
  updateControls();
}

bool SessionPage::sendEvent(SessionEvent event) {
  if (!worker_) return false;
  if (waiting_) {
    // Never an event sent inside another: the operator presses it again once this one landed.
    status_->setText(tr("Still writing the last step to the study; press it again once done."));
    return false;
  }
  const std::uint64_t ticket = worker_->send(event);
  std::optional<SessionWorker::Answer> answer = worker_->answer(ticket);
  if (!answer) {
    QEventLoop loop;
    waiting_ = &loop;
    waiting_ticket_ = ticket;
    loop.exec();
    waiting_ = nullptr;
    // The session may have ended meanwhile (End session, another study opened).
    if (!worker_) return false;
    answer = worker_->answer(ticket);
    if (!answer) return false;
  }
  if (!answer->error.empty()) showError(this, tr("Session"), QString::fromStdString(answer->error));
  // A skip (or its undo) can leave the state as it was; the cells' words change all the same.
  if (answer->accepted && document_ &&
      (event == SessionEvent::Skip || event == SessionEvent::UndoSkip ||
       event == SessionEvent::UndoAccept))
    document_->refreshTakes();
  dirty_ = true;
  refresh();
  return answer->accepted;
}

void SessionPage::onSessionChanged() {
  if (link_) link_->pending = false;
  dirty_ = true;
  if (waiting_ && worker_ && worker_->answer(waiting_ticket_)) waiting_->quit();
}

void SessionPage::onTimer() {
  if (dirty_) refresh();
}

void SessionPage::refresh() {
  if (!worker_) return;
  dirty_ = false;
  SessionWorker::Published latest = worker_->latest();
  if (!latest.view) return;
  view_ = std::move(latest.view);
  const capture::SessionView& view = *view_;

  if (shown_state_ != view.state) {
    // The session wrote cell and take statuses through its own connection: re-read them.
    if (shown_state_ == SessionState::Review) stopReplay();
    shown_state_ = view.state;
    if (document_) document_->refreshTakes();
  }
  if (view.last_take) noteTake(*view.last_take);

  QString status;
  if (!view.live.sensor_open) {
    status = tr("<b>sensor not streaming</b>%1; the session goes on and reconnects by itself")
                 .arg(view.live.error.empty()
                          ? QString()
                          : QStringLiteral(": ") +
                                QString::fromStdString(view.live.error).toHtmlEscaped());
    status_->setStyleSheet(QStringLiteral("color: #b00000;"));
  } else {
    status_->setStyleSheet({});
  }
  if (!latest.tick_error.empty())
    status +=
        (status.isEmpty() ? QString() : QStringLiteral("<br>")) +
        tr("Session error: %1").arg(QString::fromStdString(latest.tick_error).toHtmlEscaped());
  if (!view.message.empty())
    status += (status.isEmpty() ? QString() : QStringLiteral("<br>")) +
              QString::fromStdString(view.message).toHtmlEscaped();
  status_->setText(status);

  showState(view);
  showPrompt(view);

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
  countdown_->setVisible(!countdown_->text().isEmpty());

  if (view.state == SessionState::Review && view.last_take) {
    const auto& t = *view.last_take;
    const QString name =
        t.key.empty() ? tr("Take %1").arg(t.take_id) : QString::fromStdString(t.key);
    QString text = tr("%1: <b>%2</b>, %3 frames, %4 s")
                       .arg(name.toHtmlEscaped())
                       .arg(QString::fromStdString(take_status_code(t.status)))
                       .arg(t.frames)
                       .arg(t.seconds, 0, 'f', 1);
    if (!t.depth.empty())
      text += QStringLiteral("<br>") +
              tr("depth kept in %1").arg(QString::fromStdString(t.depth).toHtmlEscaped());
    for (const auto& w : t.warnings)
      text += QStringLiteral("<br>⚠ ") + QString::fromStdString(w).toHtmlEscaped();
    if (t.warnings.empty() && !t.note.empty())
      text += QStringLiteral("<br>") + QString::fromStdString(t.note).toHtmlEscaped();
    review_->setText(text);
  } else {
    review_->clear();
  }
  review_->setVisible(!review_->text().isEmpty());

  if (view.state == SessionState::Finished) {
    summary_->setText(summaryText());
    summary_->show();
  } else {
    summary_->hide();
  }

  showPreflight(view.preflight);
  showCounters(view);
  if (!replaying()) showLive(view);
  for (const auto& [event, b] : buttons_) {
    b->setEnabled(eventAllowed(view, event));
    // Undo skip and undo accept are only there when there is one to undo.
    if (event == SessionEvent::UndoSkip || event == SessionEvent::UndoAccept)
      b->setVisible(eventAllowed(view, event));
  }
  replay_->setEnabled(view.state == SessionState::Review && view.last_take &&
                      view.last_take->frames > 0);
  fillProgress();
}

void SessionPage::showState(const capture::SessionView& view) {
  QString text = stateText(view.state);
  QString colour = QStringLiteral("#202020");
  if (view.state == SessionState::Preparing) {
    // The state follows the checks: ready when every check is ok, else what is awaited.
    QStringList failed;
    for (const auto& check : view.preflight.checks)
      if (!check.ok) failed << QString::fromStdString(check.name);
    if (!view.live.sensor_open) {
      text = tr("No signal from the sensor");
      colour = QStringLiteral("#b00000");
    } else if (failed.isEmpty() && !view.preflight.checks.empty()) {
      text = tr("Ready: Space records");
      colour = QStringLiteral("#007000");
    } else {
      text = tr("Waiting for: %1 (F starts anyway)").arg(failed.join(QStringLiteral(", ")));
      colour = QStringLiteral("#a06000");
    }
    tabs_->setTabText(
        1, failed.isEmpty() ? tr("Pre-flight ✓") : tr("Pre-flight ✗ %1").arg(failed.size()));
  } else if (view.state == SessionState::Recording) {
    colour = QStringLiteral("#b00000");
  } else if (view.state == SessionState::Review && view.last_take &&
             view.last_take->status != TakeStatus::Complete) {
    text = tr("Take interrupted: retake or skip");
    colour = QStringLiteral("#b00000");
  }
  state_->setText(text);
  state_->setStyleSheet(QStringLiteral("color: %1;").arg(colour));
}

void SessionPage::showPrompt(const capture::SessionView& view) {
  if (view.prompt) {
    const auto& p = *view.prompt;
    prompt_->setHtml(tr("<b>%1 · cell %2 of %3 · attempt %4</b><br>%5")
                         .arg(QString::fromStdString(p.condition))
                         .arg(p.cell_number)
                         .arg(p.cell_total)
                         .arg(p.attempt)
                         .arg(QString::fromStdString(p.text).toHtmlEscaped()));
  } else {
    prompt_->setHtml(view.state == SessionState::Finished
                         ? tr("<b>Every cell of this pairing is done.</b>")
                         : QString());
  }
}

void SessionPage::noteTake(const capture::SessionTakeSummary& take) {
  seen_takes_[take.take_id] = SeenTake{take.status, take.recorder.dropped};
}

QString SessionPage::summaryText() const {
  int complete = 0, interrupted = 0;
  long long dropped = 0;
  for (const auto& [id, t] : seen_takes_) {
    (t.status == TakeStatus::Complete ? complete : interrupted) += 1;
    dropped += t.dropped;
  }
  const auto minutes =
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::steady_clock::now() - began_at_)
          .count();
  QString cells;
  if (view_)
    cells = tr("%1 of %2 cells accepted, %3 skipped")
                .arg(view_->cells_accepted)
                .arg(view_->cells_total)
                .arg(view_->cells_skipped);
  return tr("<b>Session summary</b>: %1 · %2 takes recorded (%3 complete, %4 interrupted) · "
            "%5 frames dropped · %6 min %7 s")
      .arg(cells)
      .arg(seen_takes_.size())
      .arg(complete)
      .arg(interrupted)
      .arg(dropped)
      .arg(minutes / 60)
      .arg(minutes % 60);
}

void SessionPage::fillProgress() {
  if (!document_ || pairing_->currentIndex() < 0) {
    progress_model_->set({}, 0);
    return;
  }
  const Id pairing =
      view_ && view_->pairing_id ? *view_->pairing_id : pairing_->currentData().toLongLong();
  const auto& snapshot = document_->snapshot();
  std::vector<SessionCellRow> rows;
  for (const auto& cell : snapshot.cells) {
    if (cell.pairing_id != pairing) continue;
    SessionCellRow row;
    row.cell_id = cell.id;
    row.condition = "?";
    for (const auto& c : snapshot.conditions)
      if (c.id == cell.condition_id) row.condition = c.code();
    row.repetition = cell.repetition;
    row.status = cell.status;
    row.skipped = snapshot.isSkipped(cell);
    row.takes = std::count_if(snapshot.takes.begin(), snapshot.takes.end(),
                              [&](const Take& t) { return t.plan_cell_id == cell.id; });
    rows.push_back(std::move(row));
  }
  progress_model_->set(std::move(rows), view_ && view_->prompt ? view_->prompt->cell_id : 0);
  if (const int current = progress_model_->currentRow(); current >= 0)
    progress_->scrollTo(progress_model_->index(current, 0));
}

void SessionPage::updateControls() {
  const bool idle = !worker_ && !busy();
  pairing_->setEnabled(idle && document_);
  uri_->setEnabled(idle);
  tracker_->setEnabled(idle);
  keep_depth_->setEnabled(idle);
  duration_->setEnabled(idle);
  begin_->setText(worker_ ? tr("End session") : tr("Begin session"));
  begin_->setEnabled(document_ && !opener_->running() && !lister_->running() &&
                     (worker_ || pairing_->count() > 0));
  refresh_->setEnabled(idle && !lister_->running());
  if (!worker_)
    for (const auto& [event, b] : buttons_) b->setEnabled(false);
}

}  // namespace pairlab::studio
