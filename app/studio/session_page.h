// The Session page: what the operator uses on recording day. It drives a capture::Session (the
// protocol state machine, docs/recording.md) over the chosen pairing and device, and shows the
// live depth picture with both skeletons, the pre-flight checks, the prompt, the countdown, this
// session's progress over the plan, and the dropped-frame and tracking-loss counters.
//
// Threads: the Session lives on its own thread (SessionWorker), since its events and ticks write
// the study and may wait on a busy file. The worker publishes a copy of the view after each
// change and signals the page (a queued, coalesced call); a 33 ms timer on the GUI thread repaints
// from the latest copy. An event waits for its answer in a local event loop, the window
// answering meanwhile. Opening and closing a session (OpenNI2, the study connection, the capture
// thread, the worker) and listing devices run in BackgroundTasks.
//
// Layout (docs/studio.md): the live picture over a tab of this session's cells, pre-flight and
// counters on the left; the prompt (PromptView: the largest type that fits), the countdown, the
// state, the buttons and the review on the right. Replay reads the take under review on a
// worker and plays it in the live picture before the operator accepts it.
#pragma once

#include <QString>
#include <QTimer>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "app/studio/page.h"
#include "capture/session.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QEventLoop;
class QLabel;
class QPushButton;
class QTableView;
class QTabWidget;

namespace pairlab::studio {

class BackgroundTask;
class PreflightModel;
class SessionCellsModel;
class LiveView;
class PromptView;
struct SessionLink;
class SessionWorker;

class SessionPage : public Page {
  Q_OBJECT
 public:
  static constexpr const char* kDefaultUri = "pairlab-virtual://kinect/0?seed=1";

  explicit SessionPage(QWidget* parent = nullptr);
  ~SessionPage() override;

  void setDocument(StudyDocument* document) override;

  // Countdown, take length, order, ...: used for the next session begun (the page's take-length
  // box overrides duration_s).
  void setSessionOptions(const capture::SessionOptions& options);
  void setDeviceUri(const QString& uri);
  QComboBox* trackerBox() const { return tracker_; }
  // Each take keeps its depth (.oni) for retracking when PairLab's tracker reads it; on by
  // default, as `pairlab session` without --no-oni.
  QCheckBox* keepDepthBox() const { return keep_depth_; }
  QString deviceUri() const;
  bool selectPairing(Id pairing_id);

  // Opens the session for the chosen pairing on the chosen device (on a worker); `opened` or an
  // error dialog follows.
  void beginSession();
  void endSession();
  bool sessionOpen() const { return worker_ != nullptr; }
  bool busy() const;
  bool listingDevices() const;
  // Starts a job listing OpenNI2 devices into the device box (not while a session is open).
  void refreshDevices();

  // Sends an event as the buttons and shortcuts do and waits for the session's answer (the
  // window answering meanwhile); false when it is not allowed now, or while the last event is
  // still being written.
  bool sendEvent(capture::SessionEvent event);
  // An event sent is waiting for the session's answer (the study may be busy).
  bool waitingForTheSession() const { return waiting_ != nullptr; }

  // What the page last pulled from the session (tests, the status line).
  const std::optional<capture::SessionView>& lastView() const { return view_; }
  LiveView* liveView() const { return live_; }
  QPushButton* button(capture::SessionEvent event) const;
  QTableView* progressTable() const { return progress_; }
  QTableView* preflightTable() const { return preflight_; }
  PromptView* promptView() const { return prompt_; }
  QLabel* stateLabel() const { return state_; }
  QLabel* summaryLabel() const { return summary_; }
  QPushButton* replayButton() const { return replay_; }

  // Plays the take under review in the live picture (frames read on a worker); false when no
  // take is under review.
  bool replayTake();
  void stopReplay();
  bool replaying() const;
  // Frames the last (or current) replay has shown.
  int replayedFrames() const { return replayed_frames_; }

  // The take length a Stop must reach before the take counts as complete (capture's
  // SessionOptions::min_take_s); the page's default keeps a stray Space from ending a take.
  static constexpr double kDefaultMinTakeS = 1.5;
  // The sensor's rate: the session is ticked and the page repainted at it.
  static constexpr int kTimerMs = 33;

 signals:
  void opened();
  void closed();
  void devicesListed(int count);
  void replayFinished();

 private slots:
  void onSessionChanged();

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void onTimer();
  void refresh();
  void fillPairings();
  // The chosen pairing is the one the study opens with next time (study_settings.h).
  void rememberPairing();
  void fillProgress();
  void showPreflight(const capture::PreflightReport& report);
  void showCounters(const capture::SessionView& view);
  void showLive(const capture::SessionView& view);
  void updateControls();
  void adopt(std::shared_ptr<SessionWorker> worker);
  void showState(const capture::SessionView& view);
  void showPrompt(const capture::SessionView& view);
  void noteTake(const capture::SessionTakeSummary& take);
  QString summaryText() const;
  void onReplayTimer();

  StudyDocument* document_ = nullptr;
  capture::SessionOptions options_;
  std::shared_ptr<SessionWorker> worker_;
  // The event waiting for its answer (sendEvent's local loop), if any.
  QEventLoop* waiting_ = nullptr;
  std::uint64_t waiting_ticket_ = 0;
  std::shared_ptr<SessionLink> link_;
  std::optional<capture::SessionView> view_;
  std::optional<capture::SessionState> shown_state_;
  const void* shown_depth_ = nullptr;
  bool dirty_ = false;
  bool listed_once_ = false;
  QTimer timer_;
  BackgroundTask* opener_;
  BackgroundTask* closer_;
  BackgroundTask* lister_;
  BackgroundTask* replayer_;
  QTimer replay_timer_;
  std::vector<Frame> replay_frames_;
  std::string replay_layout_;
  QString replay_key_;
  int replay_index_ = -1;
  int replayed_frames_ = 0;

  // This session's takes as they came to review (id -> status, frames dropped), for the
  // end-of-session summary.
  struct SeenTake {
    TakeStatus status;
    long long dropped;
  };
  std::map<Id, SeenTake> seen_takes_;
  std::chrono::steady_clock::time_point began_at_;

  QComboBox* pairing_;
  QComboBox* uri_;
  QComboBox* tracker_;  // capture/tracker_choice.h; data: its code, empty for the default
  QCheckBox* keep_depth_;
  QPushButton* refresh_;
  QDoubleSpinBox* duration_;
  QPushButton* begin_;
  LiveView* live_;
  QLabel* status_;
  PromptView* prompt_;
  QLabel* state_;
  QLabel* countdown_;
  QLabel* summary_;
  QPushButton* replay_;
  QTabWidget* tabs_;
  QTableView* preflight_;
  PreflightModel* preflight_model_;
  QLabel* counters_;
  QLabel* review_;
  QTableView* progress_;
  SessionCellsModel* progress_model_;
  std::vector<std::pair<capture::SessionEvent, QPushButton*>> buttons_;
};

}  // namespace pairlab::studio
