// Threads that call OpenNI2, kept for the life of the process. Debian's OpenNI2 (2.2.0.33+dfsg)
// remembers every thread that ever called one of its functions: each call first clears that
// thread's entry in a per-thread error log, and a thread's first call probes every remembered
// thread id with pthread_kill(id, 0) to drop dead ones. Once a remembered thread has exited and
// glibc (2.36) has unmapped its descriptor, that probe segfaults, inside whatever OpenNI2 call
// the new thread made (seen as a crash in oniWaitForAnyStream from the Sensor's reader). So no
// thread that calls OpenNI2 may exit: the Sensor's readers and the session's capture thread run
// here, and a finished job returns its thread to the pool for the next one.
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
