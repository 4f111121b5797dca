#include "formats/eaf_tiers.h"

#include <algorithm>
#include <cmath>

namespace pairlab::formats {

FrameTimes::FrameTimes(const std::vector<Frame>& frames, double fps) {
  for (const Frame& f : frames) start_ms.push_back(std::llround(f.time_s * 1000.0));
  end_ms = (start_ms.empty() ? 0 : start_ms.back()) + std::llround(1000.0 / fps);
}

long long FrameTimes::end_of(int frame) const {
  const auto next = static_cast<std::size_t>(frame) + 1;
  return next < start_ms.size() ? start_ms[next] : end_ms;
}

int FrameTimes::frame_at(long long ms) const {
  const auto after = std::lower_bound(start_ms.begin(), start_ms.end(), ms);
  if (after == start_ms.begin()) return 0;
  if (after == start_ms.end()) return static_cast<int>(start_ms.size()) - 1;
  const auto before = after - 1;
  return static_cast<int>((ms - *before <= *after - ms ? before : after) - start_ms.begin());
}

int FrameTimes::last_frame_before(long long ms) const {
  const auto after = std::lower_bound(start_ms.begin(), start_ms.end(), ms);
  return std::max(0, static_cast<int>(after - start_ms.begin()) - 1);
}

}  // namespace pairlab::formats
