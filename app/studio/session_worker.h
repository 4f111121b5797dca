// The Session page's capture::Session on a thread of its own. Session::handle and Session::tick
// write the study (take rows, cell statuses; ending a take waits for the recorder's commit), so
// on a busy file or a slow server they wait, up to the busy timeout: never on the GUI thread.
//
// The worker owns the session: it sends it the page's events one at a time in order, ticks it
// at the sensor's rate, and after each event (or each tick that changed something, or while
// time shows: countdown, recording) publishes a copy of its view. The page reads the copies
// (latest()) and never touches the Session. Destroying the worker finishes the events already
// sent, then ends the session on the worker's thread (a take under way is finished or kept as
// interrupted, as Session's destructor does) and joins: destroy it off the GUI thread.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "capture/session.h"

namespace pairlab::studio {

class SessionWorker {
 public:
  // What became of one event sent.
  struct Answer {
    bool accepted = false;
    std::string error;  // what handle() threw, empty when it did not
  };
  struct Published {
    std::optional<capture::SessionView> view;
    std::uint64_t version = 0;  // grows with every copy published
    std::string tick_error;     // what the last tick threw, empty when it did not
  };

  // `published` is called on the worker's thread after each copy published; it must not call
  // back into the worker.
  SessionWorker(std::shared_ptr<capture::Session> session, std::chrono::milliseconds tick,
                std::function<void()> published);
  ~SessionWorker();
  SessionWorker(const SessionWorker&) = delete;
  SessionWorker& operator=(const SessionWorker&) = delete;

  // Queues an event; its answer comes with the copy published after it (answer(ticket)).
  std::uint64_t send(capture::SessionEvent event);
  std::optional<Answer> answer(std::uint64_t ticket) const;
  Published latest() const;

 private:
  void run();
  void publish(std::optional<std::pair<std::uint64_t, Answer>> answer, std::string tick_error);

  std::shared_ptr<capture::Session> session_;
  const std::chrono::milliseconds tick_;
  const std::function<void()> published_;
  std::atomic<bool> changed_{true};

  mutable std::mutex mutex_;  // guards what follows; never held while the session works
  std::condition_variable wake_;
  std::deque<std::pair<std::uint64_t, capture::SessionEvent>> events_;
  std::uint64_t next_ticket_ = 1;
  std::uint64_t answered_ticket_ = 0;
  Answer answer_;
  Published latest_;
  bool stop_ = false;

  std::thread thread_;  // last: starts once everything above exists
};

}  // namespace pairlab::studio
