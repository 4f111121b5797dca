#include "capture/body_tracker.h"

namespace pairlab::capture {

bool BodyTracker::perform(const std::string&) {
  return false;
}

long long host_now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace pairlab::capture
