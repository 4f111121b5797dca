// Debian's OpenNI2 probes every thread that ever called it with pthread_kill, and crashes once
// such a thread has exited (capture/openni_threads.h). These tests check that the threads of
// ours that call OpenNI2 are still alive after their work is done.
#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include "capture/session_capture.h"
#include "capture/virtual_tracker.h"
#include "driver_support.h"

namespace pairlab::capture {
namespace {

using testing::virtual_uri;

bool thread_alive(long tid) {
  return std::filesystem::exists("/proc/self/task/" + std::to_string(tid));
}

// Condition-based, with a deadline generous enough for a machine shared by eight workers.
template <typename Condition>
bool wait_until(Condition condition, std::chrono::seconds deadline = std::chrono::seconds(30)) {
  const auto until = std::chrono::steady_clock::now() + deadline;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

TEST(OpenniThreads, TheSessionsCaptureThreadOutlivesTheSessionItOpenedTheSensorFor) {
  std::vector<long> capture_threads;
  for (int session = 0; session < 3; ++session) {
    std::atomic<long> tid{0};
    const std::string uri = virtual_uri("threads-" + std::to_string(session), "speed=0&depth=off");
    {
      LiveCapture live([&]() -> std::unique_ptr<BodyTracker> {
        tid = static_cast<long>(::syscall(SYS_gettid));
        return std::make_unique<VirtualTracker>(uri);
      });
      ASSERT_TRUE(wait_until([&] { return live.snapshot().frames > 0; }))
          << "no frame from " << uri << ": " << live.snapshot().error;
    }
    ASSERT_NE(tid.load(), 0);
    capture_threads.push_back(tid);
    // Before the fix the capture thread was joined here, and OpenNI2 kept its id.
    EXPECT_TRUE(thread_alive(tid)) << "session " << session << "'s capture thread exited";
  }
  for (long tid : capture_threads) EXPECT_TRUE(thread_alive(tid));
}

}  // namespace
}  // namespace pairlab::capture
