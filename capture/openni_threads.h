// Threads that wait on OpenNI2 streams, kept for the life of the process. Debian's OpenNI2
// remembers every thread that ever waited for a frame and later probes those thread ids with
// pthread_kill; once such a thread has exited that probe crashes the process (seen here with
// glibc 2.36). So readers never exit: a finished reader goes back to the pool and the next
// stream's reader runs on it.
#pragma once

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>

namespace pairlab::capture {

class OpenniThreads {
 public:
  struct Ticket {
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    void wait();
  };
  // Runs `job` on an idle pooled thread (a new one when all are busy).
  static std::shared_ptr<Ticket> run(std::function<void()> job);
};

}  // namespace pairlab::capture
