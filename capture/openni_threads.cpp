#include "capture/openni_threads.h"

#include <thread>
#include <vector>

namespace pairlab::capture {
namespace {

struct Worker {
  std::mutex mutex;
  std::condition_variable wake;
  std::function<void()> job;
  std::shared_ptr<OpenniThreads::Ticket> ticket;
  bool idle = true;
  std::thread thread;

  void loop() {
    while (true) {
      std::function<void()> next;
      std::shared_ptr<OpenniThreads::Ticket> done;
      {
        std::unique_lock lock(mutex);
        wake.wait(lock, [&] { return static_cast<bool>(job); });
        next = std::move(job);
        job = nullptr;
        done = ticket;
      }
      next();
      {
        std::lock_guard lock(done->mutex);
        done->done = true;
      }
      done->finished.notify_all();
      std::lock_guard lock(mutex);
      ticket.reset();
      idle = true;
    }
  }
};

struct Pool {
  std::mutex mutex;
  std::vector<Worker*> workers;  // never freed: the threads outlive every static destructor
};

Pool& pool() {
  static Pool* p = new Pool;
  return *p;
}

}  // namespace

void OpenniThreads::Ticket::wait() {
  std::unique_lock lock(mutex);
  finished.wait(lock, [&] { return done; });
}

std::shared_ptr<OpenniThreads::Ticket> OpenniThreads::run(std::function<void()> job) {
  auto ticket = std::make_shared<Ticket>();
  Pool& p = pool();
  std::lock_guard pool_lock(p.mutex);
  Worker* chosen = nullptr;
  for (Worker* w : p.workers) {
    std::lock_guard lock(w->mutex);
    if (w->idle) {
      chosen = w;
      break;
    }
  }
  if (chosen == nullptr) {
    chosen = new Worker;
    chosen->thread = std::thread([chosen] { chosen->loop(); });
    chosen->thread.detach();
    p.workers.push_back(chosen);
  }
  {
    std::lock_guard lock(chosen->mutex);
    chosen->idle = false;
    chosen->ticket = ticket;
    chosen->job = std::move(job);
  }
  chosen->wake.notify_one();
  return ticket;
}

}  // namespace pairlab::capture
