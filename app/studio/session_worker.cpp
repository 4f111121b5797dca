#include "app/studio/session_worker.h"

#include <exception>
#include <utility>

namespace pairlab::studio {

using capture::SessionState;

SessionWorker::SessionWorker(std::shared_ptr<capture::Session> session,
                             std::chrono::milliseconds tick, std::function<void()> published)
    : session_(std::move(session)), tick_(tick), published_(std::move(published)) {
  // The capture thread only marks a change; the worker's next tick publishes it.
  session_->set_on_change([this] { changed_ = true; });
  thread_ = std::thread([this] { run(); });
}

SessionWorker::~SessionWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::uint64_t SessionWorker::send(capture::SessionEvent event) {
  std::uint64_t ticket = 0;
  {
    std::lock_guard lock(mutex_);
    ticket = next_ticket_++;
    events_.emplace_back(ticket, event);
  }
  wake_.notify_all();
  return ticket;
}

std::optional<SessionWorker::Answer> SessionWorker::answer(std::uint64_t ticket) const {
  std::lock_guard lock(mutex_);
  if (answered_ticket_ < ticket) return std::nullopt;
  return answer_;
}

SessionWorker::Published SessionWorker::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

void SessionWorker::publish(std::optional<std::pair<std::uint64_t, Answer>> answer,
                            std::string tick_error) {
  changed_ = false;
  capture::SessionView view = session_->view();
  {
    std::lock_guard lock(mutex_);
    latest_.view = std::move(view);
    ++latest_.version;
    latest_.tick_error = std::move(tick_error);
    if (answer) {
      answered_ticket_ = answer->first;
      answer_ = std::move(answer->second);
    }
  }
  published_();
}

void SessionWorker::run() {
  auto next_tick = std::chrono::steady_clock::now();
  std::optional<SessionState> state;
  for (;;) {
    std::optional<std::pair<std::uint64_t, capture::SessionEvent>> event;
    {
      std::unique_lock lock(mutex_);
      wake_.wait_until(lock, next_tick, [&] { return stop_ || !events_.empty(); });
      if (!events_.empty()) {
        event = events_.front();
        events_.pop_front();
      } else if (stop_) {
        break;
      }
    }
    if (event) {
      Answer answer;
      try {
        answer.accepted = session_->handle(event->second);
      } catch (const std::exception& e) {
        answer.error = e.what();
      }
      publish(std::make_pair(event->first, std::move(answer)), {});
    } else {
      next_tick = std::chrono::steady_clock::now() + tick_;
      std::string error;
      try {
        session_->tick();
      } catch (const std::exception& e) {
        error = e.what();
      }
      // The countdown and the elapsed time move without a change.
      const bool timed = state == SessionState::Countdown || state == SessionState::Recording;
      if (changed_ || timed || !error.empty()) publish(std::nullopt, std::move(error));
    }
    std::lock_guard lock(mutex_);
    if (latest_.view) state = latest_.view->state;
  }
  // A take under way is finished or kept as interrupted here, on this thread, not the GUI's.
  session_->set_on_change({});
  session_.reset();
}

}  // namespace pairlab::studio
