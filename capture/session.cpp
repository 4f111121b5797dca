#include "capture/session.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <ctime>
#include <mutex>
#include <set>

#include "capture/session_order.h"
#include "capture/take_depth.h"
#include "capture/virtual_tracker.h"
#include "dataset/cell_take.h"
#include "dataset/study.h"
#include "dataset/timeouts.h"

namespace pairlab::capture {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", s);
  return text;
}

std::string hand_words(Hand hand) {
  switch (hand) {
    case Hand::Left:
      return "left hand";
    case Hand::Right:
      return "right hand";
    case Hand::Both:
      return "both hands";
  }
  return "?";
}

}  // namespace

std::string session_state_name(SessionState state) {
  switch (state) {
    case SessionState::ChoosePairing:
      return "choose-pairing";
    case SessionState::Preparing:
      return "preparing";
    case SessionState::Countdown:
      return "countdown";
    case SessionState::Recording:
      return "recording";
    case SessionState::Review:
      return "review";
    case SessionState::Finished:
      return "finished";
  }
  return "?";
}

std::string session_event_name(SessionEvent event) {
  switch (event) {
    case SessionEvent::Start:
      return "start";
    case SessionEvent::StartAnyway:
      return "start-anyway";
    case SessionEvent::Stop:
      return "stop";
    case SessionEvent::Accept:
      return "accept";
    case SessionEvent::Retake:
      return "retake";
    case SessionEvent::Skip:
      return "skip";
    case SessionEvent::UndoSkip:
      return "undo-skip";
    case SessionEvent::UndoAccept:
      return "undo-accept";
  }
  return "?";
}

std::optional<SessionEvent> session_event_from_name(const std::string& name) {
  for (auto event : {SessionEvent::Start, SessionEvent::StartAnyway, SessionEvent::Stop,
                     SessionEvent::Accept, SessionEvent::Retake, SessionEvent::Skip,
                     SessionEvent::UndoSkip, SessionEvent::UndoAccept}) {
    if (session_event_name(event) == name) return event;
  }
  return std::nullopt;
}

struct Session::Impl {
  std::filesystem::path path;
  SessionOptions options;
  Study study;
  std::unique_ptr<LiveCapture> live;

  mutable std::mutex mutex;  // everything below, and every use of `study`
  SessionState state = SessionState::ChoosePairing;
  std::optional<Id> pairing_id;
  Pairing pairing;
  std::vector<Id> order;
  std::set<Id> skipped;
  std::vector<Id> skipped_now;  // this session's skips, latest last: what UndoSkip undoes
  // This session's accepts, latest last: what UndoAccept undoes (the cell, its status before
  // and the take that was accepted).
  struct Accepted {
    Id cell = 0;
    CellStatus before = CellStatus::Recorded;
    SessionTakeSummary take;
  };
  std::vector<Accepted> accepted_now;
  std::optional<SessionPrompt> prompt;
  Clock::time_point countdown_end;
  Clock::time_point record_start;
  std::shared_ptr<Recorder> recorder;
  std::string recording_key;
  std::string recording_depth;  // the take's oni_path as stored, empty when none was asked
  RecorderStats last_stats;
  std::optional<SessionTakeSummary> last_take;
  // Takes that ended while the disk refused even their final status: they read `recording`
  // in the file until this connection can write `interrupted` (retried at every event).
  std::vector<Id> unsettled_takes;
  std::string message;
  bool resumed = false;
  int accepted = 0;

  std::atomic<bool> device_lost{false};
  std::mutex lost_mutex;
  std::string lost_reason;

  std::mutex callback_mutex;
  std::function<void()> on_change;

  Impl(const std::filesystem::path& p, SessionOptions o)
      : path(p), options(std::move(o)), study(Study::open(p)) {}

  void notify() {
    std::function<void()> callback;
    {
      std::lock_guard lock(callback_mutex);
      callback = on_change;
    }
    if (callback) callback();
  }

  void store(const std::string& name, const std::string& value) {
    study.set_setting(session_setting_key(*pairing_id, name), value);
  }
  std::optional<std::string> stored(const std::string& name) const {
    return study.setting(session_setting_key(*pairing_id, name));
  }
  void store_skipped() { store("skipped", join_ids({skipped.begin(), skipped.end()})); }

  void count_accepted() {
    accepted = 0;
    for (Id id : order) {
      if (study.plan_cell(id).status == CellStatus::Accepted) ++accepted;
    }
  }

  SessionPrompt make_prompt(Id cell_id) const {
    const PlanCell cell = study.plan_cell(cell_id);
    const Condition condition = study.condition(cell.condition_id);
    SessionPrompt p;
    p.cell_id = cell_id;
    p.cell_number =
        static_cast<int>(std::find(order.begin(), order.end(), cell_id) - order.begin()) + 1;
    p.cell_total = static_cast<int>(order.size());
    p.repetition = cell.repetition;
    const auto takes = study.takes_of_cell(cell_id);
    p.attempt = next_attempt(study, cell_id);
    p.a = study.participant(pairing.participant_a);
    p.b = study.participant(pairing.participant_b);
    p.hands = condition.hands;
    p.height = condition.height;
    p.condition = condition.code();
    const char* a_side =
        options.capture.pairing.a_side > 0 ? "the sensor's left" : "the sensor's right";
    p.text = "Cell " + std::to_string(p.cell_number) + "/" + std::to_string(p.cell_total) + " (" +
             p.condition + ", repetition " + std::to_string(p.repetition) + ", take " +
             std::to_string(p.attempt) + "): A " + p.a.code + " on " + a_side + ", " +
             hand_words(p.hands.a) + "; B " + p.b.code + ", " + hand_words(p.hands.b) +
             "; fists meet " + height_code(p.height);
    if (!takes.empty() && takes.back().status == TakeStatus::Interrupted) {
      p.text += " (the last take was interrupted)";
    }
    return p;
  }

  // What the prompt asks of the participants is what the virtual Kinect's performers act; a
  // real pair hears the operator and the tracker ignores it.
  void ask_to_perform() {
    live->perform(virtual_cell_query(prompt->a, prompt->b, prompt->hands, prompt->height,
                                     prompt->repetition));
  }

  void show_prompt(Id cell_id) {
    prompt = make_prompt(cell_id);
    ask_to_perform();
  }

  void go_to_next_cell() {
    for (Id id : order) {
      if (skipped.count(id)) continue;
      if (study.plan_cell(id).status == CellStatus::Accepted) continue;
      show_prompt(id);
      state = SessionState::Preparing;
      return;
    }
    prompt.reset();
    state = SessionState::Finished;
    message = std::to_string(accepted) + " of " + std::to_string(order.size()) + " cells accepted" +
              (skipped.empty() ? "" : ", " + std::to_string(skipped.size()) + " skipped");
  }

  SessionTakeSummary summary_of_stored(Id take_id) const {
    const Take take = study.take(take_id);
    SessionTakeSummary s;
    s.take_id = take_id;
    s.key = take.key;
    s.status = take.status;
    s.frames = study.frame_count(take_id);
    s.seconds = s.frames / (take.fps > 0 ? take.fps : options.fps);
    s.depth = take.oni_path;
    if (take.status == TakeStatus::Interrupted) s.note = "interrupted";
    return s;
  }

  // Writes `interrupted` for the takes whose status could not be written; keeps those the
  // disk still refuses for the next try.
  void settle_takes() {
    std::vector<Id> still;
    for (Id id : unsettled_takes) {
      try {
        study.set_take_status(id, TakeStatus::Interrupted);
      } catch (const std::exception&) {
        still.push_back(id);
      }
    }
    unsettled_takes = std::move(still);
  }

  void begin_recording() {
    settle_takes();
    Take take = cell_take(study, cell_people(study, prompt->cell_id));
    take.fps = options.fps;
    const LiveSnapshot live_now = live->snapshot();
    take.layout = live_now.layout.empty() ? "kinect_v2" : live_now.layout;
    take.source_detail = live_now.description;
    take.tracker = live_now.tracker;
    take.tracker_detail = live_now.description;
    take.source = live_now.description.rfind("pairlab-virtual://", 0) == 0 ? TakeSource::Virtual
                                                                           : TakeSource::Live;
    take.status = TakeStatus::Recording;
    take.started_at = utc_now_iso();
    // The take's depth is kept where `pairlab record` keeps it, when PairLab's tracker reads a
    // stream of ours. The take's row names the file before the file begins, so no crash can
    // leave a file that no take names.
    std::filesystem::path depth_file;
    if (options.capture.depth && options.capture.depth->connected()) {
      const DepthFile depth = new_depth_file(path.string(), take.key);
      take.oni_path = depth.stored;
      depth_file = depth.file;
    }

    RecorderOptions recorder_options = options.recorder;
    recorder_options.fps = options.fps;
    {
      std::lock_guard lock(lost_mutex);
      lost_reason.clear();
    }
    device_lost = false;
    recorder = std::make_shared<Recorder>(path, take, std::move(recorder_options));
    // The performers start the take when the recording starts, as a pair does on "go", so the
    // take holds one whole performance from its first frame.
    ask_to_perform();
    live->attach(recorder, depth_file);
    recording_key = take.key;
    recording_depth = take.oni_path;
    record_start = options.now();
    state = SessionState::Recording;
    message = "recording take " + take.key;
  }

  void end_recording(const std::optional<std::string>& interrupted_because) {
    auto taken = live->detach();
    const LiveSnapshot live_now = live->snapshot();
    const TakeDepth depth = live->take_depth();
    SessionTakeSummary s;
    s.take_id = recorder->take_id();
    s.key = recording_key;
    try {
      s.status =
          interrupted_because ? recorder->interrupt(*interrupted_because) : recorder->finish();
    } catch (const RecorderError& e) {
      s.status = TakeStatus::Interrupted;
      s.note = e.what();
    }
    if (interrupted_because) s.note = *interrupted_because;
    if (s.status == TakeStatus::Recording) {
      // The recorder could not write the take's end: it is over all the same.
      unsettled_takes.push_back(s.take_id);
      s.status = TakeStatus::Interrupted;
    }
    s.recorder = recorder->stats();
    s.frames = static_cast<int>(s.recorder.committed);
    s.seconds = seconds_between(record_start, options.now());
    s.pairs = live_now.take_report;
    s.warnings = s.pairs.warnings();
    if (s.recorder.dropped > 0) {
      s.warnings.push_back(std::to_string(s.recorder.dropped) +
                           " frames dropped: the disk did not keep up");
    }
    if (s.status == TakeStatus::Interrupted) {
      s.warnings.insert(s.warnings.begin(),
                        "take interrupted" + (s.note.empty() ? "" : ": " + s.note));
    }
    last_stats = s.recorder;
    recorder.reset();
    taken.reset();
    if (!depth.file.empty()) s.depth = recording_depth;
    // The take itself is settled (its frames committed, its status written by the recorder).
    // The session's own bookkeeping may fail on the same full disk: the review must still
    // come, so the operator reads why and can retake once space returns.
    try {
      // A complete take has made its pending cell recorded already (Study::set_take_status).
      settle_takes();
      store("review", std::to_string(s.take_id));
    } catch (const std::exception& e) {
      s.warnings.push_back(std::string("the session's progress was not saved: ") + e.what());
    }
    if (!depth.not_kept.empty()) {
      // The file is deleted (it would not line up with the take's frames): the take no longer
      // names it.
      s.warnings.push_back("its depth was not kept, so it cannot be retracked: " + depth.not_kept);
      try {
        study.set_take_oni_path(s.take_id, "");
      } catch (const std::exception& e) {
        s.warnings.push_back("the take still names its deleted depth " + recording_depth + ": " +
                             e.what());
      }
    }
    if (std::find(unsettled_takes.begin(), unsettled_takes.end(), s.take_id) !=
        unsettled_takes.end()) {
      s.warnings.push_back(
          "the study still says this take is recording: it is marked "
          "interrupted once the disk accepts writes again");
    }
    last_take = s;
    state = SessionState::Review;
    message = s.status == TakeStatus::Complete ? "take complete: accept, retake or skip"
                                               : "take interrupted: retake or skip";
  }

  std::vector<SessionEvent> allowed() const {
    std::vector<SessionEvent> undo;
    if (!skipped_now.empty()) undo.push_back(SessionEvent::UndoSkip);
    if (!accepted_now.empty()) undo.push_back(SessionEvent::UndoAccept);
    switch (state) {
      case SessionState::Preparing: {
        std::vector<SessionEvent> events{SessionEvent::Start, SessionEvent::StartAnyway,
                                         SessionEvent::Skip};
        events.insert(events.end(), undo.begin(), undo.end());
        return events;
      }
      case SessionState::Finished:
        return undo;
      case SessionState::Countdown:
        return {SessionEvent::Stop};
      case SessionState::Recording:
        return {SessionEvent::Stop};
      case SessionState::Review:
        if (last_take && last_take->status == TakeStatus::Complete) {
          return {SessionEvent::Accept, SessionEvent::Retake, SessionEvent::Skip};
        }
        return {SessionEvent::Retake, SessionEvent::Skip};
      default:
        return {};
    }
  }

  PreflightReport preflight() const {
    PreflightOptions preflight_options = options.preflight;
    preflight_options.a_side = options.capture.pairing.a_side;
    // A stream silent for half a second has stalled on a working computer; an instrumented build
    // whose tracker takes that long for a frame has not (dataset/timeouts.h).
    preflight_options.max_frame_age_s *= timeout_scale();
    return run_preflight(live->preflight_input(), preflight_options);
  }

  bool refuse(const std::string& why) {
    message = why;
    return false;
  }

  bool handle(SessionEvent event) {
    if (!unsettled_takes.empty()) settle_takes();
    const auto ok = allowed();
    if (std::find(ok.begin(), ok.end(), event) == ok.end()) {
      return refuse(session_event_name(event) + " is not possible while " +
                    session_state_name(state));
    }
    switch (event) {
      case SessionEvent::Start:
      case SessionEvent::StartAnyway: {
        const PreflightReport report = preflight();
        if (!report.ok()) {
          if (event == SessionEvent::Start) return refuse("not ready: " + report.summary());
          if (!report.checks.empty() && !report.checks[0].ok) {
            return refuse("cannot start without a sensor: " + report.summary());
          }
        }
        message = report.ok() ? "countdown" : "started despite: " + report.summary();
        if (options.countdown_s <= 0.0) {
          begin_recording();
        } else {
          countdown_end = options.now() + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(options.countdown_s));
          state = SessionState::Countdown;
        }
        return true;
      }
      case SessionEvent::Stop:
        if (state == SessionState::Countdown) {
          state = SessionState::Preparing;
          message = "countdown cancelled";
        } else if (const double took = seconds_between(record_start, options.now());
                   took < options.min_take_s) {
          end_recording("stopped after " + seconds_text(took) + ", under the minimum take length " +
                        seconds_text(options.min_take_s));
        } else {
          end_recording(std::nullopt);
        }
        return true;
      case SessionEvent::Accept:
        accepted_now.push_back(
            {prompt->cell_id, study.plan_cell(prompt->cell_id).status, *last_take});
        study.set_cell_status(prompt->cell_id, CellStatus::Accepted);
        store("review", "");
        ++accepted;
        message = "accepted take " + std::to_string(last_take->take_id);
        last_take.reset();
        go_to_next_cell();
        return true;
      case SessionEvent::Retake:
        store("review", "");
        last_take.reset();
        show_prompt(prompt->cell_id);
        state = SessionState::Preparing;
        message = "retake: the earlier take is kept";
        return true;
      case SessionEvent::Skip:
        skipped.insert(prompt->cell_id);
        skipped_now.push_back(prompt->cell_id);
        store_skipped();
        store("review", "");
        last_take.reset();
        message = "skipped " + prompt->condition;
        go_to_next_cell();
        return true;
      case SessionEvent::UndoSkip: {
        const Id cell = skipped_now.back();
        skipped_now.pop_back();
        skipped.erase(cell);
        store_skipped();
        show_prompt(cell);
        state = SessionState::Preparing;
        message = "skip undone: " + prompt->condition + " again";
        return true;
      }
      case SessionEvent::UndoAccept: {
        const Accepted undone = accepted_now.back();
        study.transaction([&] {
          study.set_cell_status(undone.cell, undone.before);
          store("review", std::to_string(undone.take.take_id));
        });
        accepted_now.pop_back();
        --accepted;
        show_prompt(undone.cell);
        last_take = undone.take;
        state = SessionState::Review;
        message = "accept undone: " + prompt->condition + " is back in review";
        return true;
      }
    }
    return false;
  }

  void choose_pairing(Id id) {
    if (state == SessionState::Countdown || state == SessionState::Recording) {
      throw SessionError("finish the take under way before choosing another pairing");
    }
    std::vector<Id> cells;
    try {
      pairing = study.pairing(id);
      for (const auto& cell : study.plan_cells()) {
        if (cell.pairing_id == id) cells.push_back(cell.id);
      }
    } catch (const StudyError& e) {
      throw SessionError("pairing " + std::to_string(id) + " in " + path.string() + ": " +
                         e.what());
    }
    if (cells.empty()) {
      throw SessionError("pairing " + std::to_string(id) + " has no plan cells in " +
                         path.string());
    }
    pairing_id = id;
    last_take.reset();
    resumed = false;
    order.clear();
    if (auto stored_order = stored("cells"); stored_order && !stored_order->empty()) {
      auto previous = split_ids(*stored_order, session_setting_key(id, "cells"));
      std::vector<Id> a = previous, b = cells;
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      if (a == b) {
        order = previous;
        resumed = true;
      }
    }
    if (order.empty()) {
      const bool shuffle = options.order == ConditionOrder::Shuffled;
      order = shuffle ? shuffled_cells(cells, options.seed) : cells;
      study.transaction([&] {
        store("order", shuffle ? "shuffled" : "plan");
        store("seed", std::to_string(options.seed));
        store("cells", join_ids(order));
        store("skipped", "");
        store("review", "");
      });
    }
    skipped.clear();
    skipped_now.clear();
    accepted_now.clear();
    if (auto stored_skipped = stored("skipped")) {
      for (Id cell : split_ids(*stored_skipped, session_setting_key(id, "skipped"))) {
        skipped.insert(cell);
      }
    }
    count_accepted();
    message = resumed ? "resumed the session of pairing " + std::to_string(id)
                      : "session of pairing " + std::to_string(id) + " started";
    if (auto review = stored("review"); review && !review->empty()) {
      const auto ids = split_ids(*review, session_setting_key(id, "review"));
      if (!ids.empty()) {
        const Take take = study.take(ids[0]);
        if (take.plan_cell_id &&
            study.plan_cell(*take.plan_cell_id).status != CellStatus::Accepted) {
          show_prompt(*take.plan_cell_id);
          last_take = summary_of_stored(ids[0]);
          state = SessionState::Review;
          message += "; take " + take.key + " awaits review";
          return;
        }
      }
    }
    go_to_next_cell();
  }

  void tick() {
    const auto now = options.now();
    if (state == SessionState::Countdown && now >= countdown_end) {
      try {
        begin_recording();
      } catch (const std::exception& e) {
        state = SessionState::Preparing;
        message = std::string("could not start the take: ") + e.what();
      }
    } else if (state == SessionState::Recording) {
      if (device_lost.exchange(false)) {
        std::string why;
        {
          std::lock_guard lock(lost_mutex);
          why = lost_reason;
        }
        end_recording("device lost: " + why);
      } else if (auto failed = recorder->error()) {
        // Nothing more of this take can be saved: stop now rather than let the performers
        // go on for the rest of the take while the disk refuses every frame.
        end_recording("saving failed: " + *failed);
      } else if (options.duration_s > 0.0 &&
                 seconds_between(record_start, now) >= options.duration_s) {
        end_recording(std::nullopt);
      }
    }
  }

  SessionView view() const {
    SessionView v;
    v.state = state;
    v.pairing_id = pairing_id;
    v.prompt = prompt;
    v.live = live->snapshot();
    if (state == SessionState::Preparing) v.preflight = preflight();
    const auto now = options.now();
    if (state == SessionState::Countdown) {
      v.countdown_left_s = std::max(0.0, seconds_between(now, countdown_end));
    }
    v.duration_s = options.duration_s;
    if (state == SessionState::Recording) {
      v.recording_elapsed_s = seconds_between(record_start, now);
      v.recorder = recorder->stats();
    } else {
      v.recorder = last_stats;
    }
    v.last_take = last_take;
    v.cells_total = static_cast<int>(order.size());
    v.cells_accepted = accepted;
    v.cells_skipped = static_cast<int>(skipped.size());
    if (!skipped_now.empty()) v.undo_skip_cell = skipped_now.back();
    if (!accepted_now.empty()) v.undo_accept_cell = accepted_now.back().cell;
    v.resumed = resumed;
    v.message = message;
    v.allowed = allowed();
    return v;
  }
};

Session::Session(const std::filesystem::path& study_path, TrackerFactory tracker,
                 SessionOptions options)
    : impl_(std::make_unique<Impl>(study_path, std::move(options))) {
  impl_->study.mark_stale_recordings_interrupted();
  LiveCaptureOptions capture = impl_->options.capture;
  auto chained_frame = capture.on_frame;
  auto chained_lost = capture.on_device_lost;
  Impl* impl = impl_.get();
  capture.on_frame = [impl, chained_frame] {
    if (chained_frame) chained_frame();
    impl->notify();
  };
  capture.on_device_lost = [impl, chained_lost](const std::string& why) {
    {
      std::lock_guard lock(impl->lost_mutex);
      impl->lost_reason = why;
    }
    impl->device_lost = true;
    if (chained_lost) chained_lost(why);
    impl->notify();
  };
  impl_->live = std::make_unique<LiveCapture>(std::move(tracker), std::move(capture));
}

Session::~Session() {
  {
    std::lock_guard lock(impl_->mutex);
    if (impl_->state == SessionState::Recording) {
      try {
        impl_->end_recording(std::string("the session was closed during the take"));
      } catch (const std::exception&) {
        // The take stays `recording`; the next opening of the study marks it interrupted.
      }
    }
    try {
      impl_->settle_takes();
    } catch (const std::exception&) {
    }
  }
  impl_->live.reset();
}

void Session::choose_pairing(Id pairing_id) {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->choose_pairing(pairing_id);
  }
  impl_->notify();
}

bool Session::handle(SessionEvent event) {
  bool accepted;
  {
    std::lock_guard lock(impl_->mutex);
    try {
      accepted = impl_->handle(event);
    } catch (const std::exception& e) {
      impl_->message = session_event_name(event) + " failed: " + e.what();
      accepted = false;
    }
  }
  impl_->notify();
  return accepted;
}

void Session::tick() {
  SessionState before;
  SessionState after;
  {
    std::lock_guard lock(impl_->mutex);
    before = impl_->state;
    impl_->tick();
    after = impl_->state;
  }
  if (before != after) impl_->notify();
}

SessionView Session::view() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->view();
}

void Session::set_on_change(std::function<void()> callback) {
  std::lock_guard lock(impl_->callback_mutex);
  impl_->on_change = std::move(callback);
}

}  // namespace pairlab::capture
