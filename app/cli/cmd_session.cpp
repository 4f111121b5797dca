// pairlab session STUDY --pairing N: the recording protocol in a terminal. Keys arrive as lines
// on stdin (s start, f start anyway, x stop, a accept, r retake, k skip, p pre-flight, q quit);
// the session state machine (capture/session.h) does the rest, exactly as the studio's page.
#include <atomic>
#include <deque>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "capture/session.h"
#include "capture/tracker_choice.h"
#include "dataset/errors.h"

namespace pairlab::cli {
namespace {

using namespace capture;

struct SessionArgs {
  std::string study;
  Id pairing = 0;
  std::string uri = "pairlab-virtual://kinect/0";
  std::string order = "plan";
  unsigned seed = 0;
  double countdown_s = 3.0;
  double duration_s = 5.0;
  std::string tracker;  // empty: capture::default_tracker(uri)
  std::string tracker_file;
  bool no_oni = false;
};

// stdin lines, read on their own thread so the session keeps ticking while nobody types. The
// thread stays blocked in getline until stdin closes, so it shares its state, not `this`.
class LineReader {
 public:
  LineReader() : state_(std::make_shared<State>()) {
    std::thread([state = state_] {
      std::string line;
      while (std::getline(std::cin, line)) {
        std::lock_guard lock(state->mutex);
        state->lines.push_back(line);
      }
      state->closed = true;
    }).detach();
  }
  std::optional<std::string> next() {
    std::lock_guard lock(state_->mutex);
    if (state_->lines.empty()) return std::nullopt;
    std::string line = state_->lines.front();
    state_->lines.pop_front();
    return line;
  }
  bool closed() const { return state_->closed; }

 private:
  struct State {
    std::mutex mutex;
    std::deque<std::string> lines;
    std::atomic<bool> closed{false};
  };
  std::shared_ptr<State> state_;
};

std::optional<SessionEvent> event_for_key(const std::string& key) {
  if (key == "s" || key == "start") return SessionEvent::Start;
  if (key == "f" || key == "force") return SessionEvent::StartAnyway;
  if (key == "x" || key == "stop") return SessionEvent::Stop;
  if (key == "a" || key == "accept") return SessionEvent::Accept;
  if (key == "r" || key == "retake") return SessionEvent::Retake;
  if (key == "k" || key == "skip") return SessionEvent::Skip;
  if (key == "u" || key == "undo") return SessionEvent::UndoSkip;
  if (key == "z") return SessionEvent::UndoAccept;
  return session_event_from_name(key);
}

void print_preflight(const SessionView& v) {
  for (const auto& check : v.preflight.checks) {
    std::cout << "  [" << (check.ok ? "ok" : "--") << "] " << check.name << ": " << check.detail
              << "\n";
  }
}

void print_view(const SessionView& v) {
  std::cout << "[" << session_state_name(v.state) << "] " << v.message << "\n";
  switch (v.state) {
    case SessionState::Preparing:
      if (v.prompt) std::cout << "  " << v.prompt->text << "\n";
      std::cout << "  pre-flight: " << v.preflight.summary()
                << "  (s start, f start anyway, k skip, u undo skip, z undo accept, p pre-flight, "
                   "q quit)\n";
      break;
    case SessionState::Review:
      if (v.last_take) {
        const auto& t = *v.last_take;
        std::cout << "  take " << t.key << " (" << t.take_id << "): " << take_status_code(t.status)
                  << ", " << t.frames << " frames (" << format_fixed(t.seconds, 1) << " s), "
                  << t.recorder.dropped << " dropped\n";
        if (!t.depth.empty()) std::cout << "  depth kept in " << t.depth << "\n";
        for (const auto& w : t.warnings) std::cout << "  warning: " << w << "\n";
      }
      std::cout << "  (a accept, r retake, k skip, q quit)\n";
      break;
    case SessionState::Finished:
      std::cout << "  " << v.cells_accepted << "/" << v.cells_total << " accepted, "
                << v.cells_skipped << " skipped\n";
      break;
    default:
      break;
  }
  std::cout << std::flush;
}

void run_session(const SessionArgs& args) {
  open_study(args.study);  // a clear error for a missing file before any thread starts
  SessionOptions options;
  if (args.order == "shuffled") {
    options.order = ConditionOrder::Shuffled;
  } else if (args.order != "plan") {
    throw UsageError("--order must be plan or shuffled, not '" + args.order + "'");
  }
  options.seed = args.seed;
  options.countdown_s = args.countdown_s;
  options.duration_s = args.duration_s;
  const std::string uri = args.uri;
  TrackerRequest request;
  if (!args.tracker.empty()) request.choice = tracker_choice_from_code(args.tracker);
  request.tracker_file = args.tracker_file;
  // Refused here, before the session starts, not at every reconnect.
  const TrackerChoice choice = request.choice.value_or(default_tracker(uri));
  if (auto why = why_tracker_cannot_run(uri, choice)) {
    throw RefusedInput("--tracker " + tracker_choice_code(choice) + " on " + uri + ": " + *why);
  }
  // Each take keeps its depth as `record` does, when PairLab's tracker reads it (the keeper is
  // connected only by PairLab's depth stream).
  if (!args.no_oni) {
    request.depth_keeper = std::make_shared<DepthKeeper>();
    options.capture.depth = request.depth_keeper;
  }
  Session session(
      args.study, [uri, request] { return open_tracker(uri, request); }, options);
  try {
    session.choose_pairing(args.pairing);
  } catch (const SessionError& e) {
    throw UsageError(std::string("--pairing: ") + e.what());
  }

  LineReader input;
  SessionState shown_state = SessionState::ChoosePairing;
  std::string shown_message;
  std::string shown_preflight;
  int shown_countdown = -1;
  bool quit_when_idle = false;
  while (true) {
    session.tick();
    SessionView v = session.view();
    const bool busy = v.state == SessionState::Countdown || v.state == SessionState::Recording;
    if (v.state != shown_state || v.message != shown_message ||
        (v.state == SessionState::Preparing && v.preflight.summary() != shown_preflight)) {
      print_view(v);
      shown_state = v.state;
      shown_message = v.message;
      shown_preflight = v.preflight.summary();
    }
    if (v.state == SessionState::Countdown) {
      const int left = static_cast<int>(v.countdown_left_s + 0.999);
      if (left != shown_countdown) std::cout << "  " << left << "..." << std::endl;
      shown_countdown = left;
    } else {
      shown_countdown = -1;
    }
    if (v.state == SessionState::Finished) break;
    if (quit_when_idle && !busy) break;
    if (auto line = input.next()) {
      if (*line == "q" || *line == "quit") {
        quit_when_idle = true;  // a take under way ends first (duration or x)
        if (busy) std::cout << "  quitting after this take\n" << std::flush;
      } else if (*line == "p") {
        print_preflight(v);
      } else if (auto event = event_for_key(*line)) {
        if (!session.handle(*event)) std::cout << "  " << session.view().message << std::endl;
      } else if (!line->empty()) {
        std::cout << "  unknown key '" << *line << "'" << std::endl;
      }
    } else if (input.closed()) {
      quit_when_idle = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void register_session(CLI::App& root) {
  auto* cmd =
      root.add_subcommand("session", "Run the recording protocol for a pairing in a terminal");
  auto args = std::make_shared<SessionArgs>();
  cmd->add_option("study", args->study, "Study file")->required();
  number_option(cmd, "--pairing", args->pairing, "Pairing id (see `pairlab info`)", 1)->required();
  cmd->add_option("--uri", args->uri,
                  "Device URI (pairlab-virtual://...: its ground truth by default)")
      ->capture_default_str();
  cmd->add_option("--tracker", args->tracker,
                  "Skeleton tracker: " + tracker_choice_codes() +
                      " (default: virtual for the virtual Kinect, else NiTE2 where installed, "
                      "else PairLab's; see `pairlab devices`)");
  cmd->add_option("--tracker-file", args->tracker_file,
                  "PairLab tracker file (default: the built one, or PAIRLAB_TRACKER_FILE)");
  cmd->add_flag("--no-oni", args->no_oni,
                "Keep no depth (with --tracker pairlab each take keeps its .oni beside the "
                "study, <study>-depth/<take>.oni, for `pairlab retrack`)");
  cmd->add_option("--order", args->order, "Condition order: plan or shuffled")
      ->capture_default_str();
  number_option(cmd, "--seed", args->seed, "Seed of the shuffled order (stored in the study)")
      ->capture_default_str();
  number_option(cmd, "--countdown", args->countdown_s, "Countdown before each take [s]", 0.0, 60.0)
      ->capture_default_str();
  number_option(cmd, "--duration", args->duration_s, "Take length [s]; 0: until x", 0.0, 3600.0)
      ->capture_default_str();
  cmd->callback([args] { run_session(*args); });
}

}  // namespace
PAIRLAB_COMMAND(register_session);
}  // namespace pairlab::cli
