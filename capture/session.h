// The supervised recording session over a study's plan, as a state machine with explicit
// events, no GUI. The studio's Session page and `pairlab session` drive the same object:
// events in (handle()), time in (tick()), state + prompt + counters out (view()).
//
//   ChoosePairing --choose_pairing()--> Preparing (prompt shown, pre-flight live)
//   Preparing  --Start (pre-flight ok) / StartAnyway--> Countdown
//   Preparing  --Skip--> Preparing (next cell) | Finished
//   Countdown  --tick: countdown over--> Recording      Countdown --Stop--> Preparing
//   Recording  --tick: duration over / Stop--> Review (take complete)
//   Recording  --device lost--> Review (take interrupted; the session goes on)
//   Review     --Accept (complete takes only)--> Preparing (next cell) | Finished
//   Review     --Retake--> Preparing (same cell; the old take is kept)
//   Review     --Skip--> Preparing (next cell) | Finished
//   Preparing / Finished --UndoSkip (a cell skipped in this session)--> Preparing (that cell)
//   Preparing / Finished --UndoAccept (a cell accepted in this session)--> Review (that cell's
//                           take again; the cell's status as it was before Accept)
//
// A take the operator stops before min_take_s is kept but ends interrupted ("stopped after
// 0.5 s"): a stray key never offers a fragment for acceptance as a complete take.
//
// Progress lives in the study as it goes: plan cell statuses (recorded, accepted) and the
// settings session/<pairing>/{order,seed,skipped,review}; choosing the same pairing again
// (after a crash, or another day) resumes where it stopped, in the stored order.
//
// Threads: handle(), tick() and view() may be called from any thread (one lock inside).
// on_change fires after every change, on the caller's thread or the capture thread (every
// frame, device loss): it must not block; the studio turns it into a queued signal and reads
// view() on its timer. RecorderOptions::on_commit runs on the recorder's writer thread and must
// not call into the Session (ending a take waits for that thread under the Session's lock).
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "capture/preflight.h"
#include "capture/session_capture.h"
#include "dataset/types.h"

namespace pairlab::capture {

class SessionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class SessionState { ChoosePairing, Preparing, Countdown, Recording, Review, Finished };
std::string session_state_name(SessionState state);  // choose-pairing preparing ... finished

enum class SessionEvent { Start, StartAnyway, Stop, Accept, Retake, Skip, UndoSkip, UndoAccept };
// start start-anyway stop accept ... undo-skip undo-accept
std::string session_event_name(SessionEvent event);
std::optional<SessionEvent> session_event_from_name(const std::string& name);

enum class ConditionOrder { Plan, Shuffled };

struct SessionOptions {
  ConditionOrder order = ConditionOrder::Plan;
  unsigned seed = 0;  // for Shuffled; stored in the study with the order
  double countdown_s = 3.0;
  double duration_s = 5.0;  // 0: record until Stop
  // A take stopped (Stop) sooner than this ends interrupted; 0: any length is complete.
  double min_take_s = 0.0;
  double fps = 30.0;
  RecorderOptions recorder;    // fps is set from `fps`
  PreflightOptions preflight;  // a_side is taken from the pair assignment options
  LiveCaptureOptions capture;  // on_frame / on_device_lost are chained
  // The clock; replaceable so tests need not wait for real countdowns.
  std::function<std::chrono::steady_clock::time_point()> now = [] {
    return std::chrono::steady_clock::now();
  };
};

// What the participants are asked to do for the current plan cell.
struct SessionPrompt {
  Id cell_id = 0;
  int cell_number = 0;  // 1-based position in this pairing's order
  int cell_total = 0;
  int repetition = 1;
  int attempt = 1;  // takes of this cell so far + 1
  Participant a;    // stands on the side the plan says (a_side)
  Participant b;
  HandCombination hands;
  Height height = Height::Middle;
  std::string condition;  // "RR-high"
  std::string text;       // one line in the operator's words
};

struct SessionTakeSummary {
  Id take_id = 0;
  std::string key;  // the take's name, "P01-P02-RR-high-r1-t1"
  TakeStatus status = TakeStatus::Recording;
  int frames = 0;
  double seconds = 0.0;
  RecorderStats recorder;
  PairReport pairs;
  std::string note;  // why it was interrupted, recorder errors
  std::vector<std::string> warnings;
  // Where its depth is kept for retracking (Take::oni_path), empty when none is: the session
  // keeps one .oni per take when PairLab's tracker reads the depth (SessionOptions::capture's
  // depth keeper; capture/take_depth.h says where).
  std::string depth;
};

struct SessionView {
  SessionState state = SessionState::ChoosePairing;
  std::optional<Id> pairing_id;
  std::optional<SessionPrompt> prompt;  // Preparing .. Review
  PreflightReport preflight;
  double countdown_left_s = 0.0;
  double recording_elapsed_s = 0.0;
  double duration_s = 0.0;
  RecorderStats recorder;                       // of the take under way (or the last one)
  LiveSnapshot live;                            // latest frame, bodies, device
  std::optional<SessionTakeSummary> last_take;  // Review: the take to decide on
  int cells_total = 0;
  int cells_accepted = 0;
  int cells_skipped = 0;
  std::optional<Id> undo_skip_cell;    // the cell UndoSkip brings back, when there is one
  std::optional<Id> undo_accept_cell;  // the cell UndoAccept takes back into review
  bool resumed = false;                // progress for this pairing was found in the study
  std::string message;                 // the last refusal or notice, for the status line
  std::vector<SessionEvent> allowed;   // events handle() accepts now
};

class Session {
 public:
  // Opens its own connection to the study; the tracker comes from `tracker` (and again from it
  // after a device loss). Takes left `recording` by a crashed process become `interrupted`.
  Session(const std::filesystem::path& study_path, TrackerFactory tracker,
          SessionOptions options = {});
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Starts (or resumes) the protocol for a pairing. Throws SessionError when the pairing is
  // unknown or has no plan cells.
  void choose_pairing(Id pairing_id);
  // Returns false (and sets view().message) when the event is not allowed now.
  bool handle(SessionEvent event);
  // Advances countdown and recording by the clock and notices device loss; call it often
  // (the studio: its 30 Hz timer; the terminal: its loop).
  void tick();
  SessionView view() const;
  void set_on_change(std::function<void()> callback);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pairlab::capture
