// Wall-clock deadlines that hold on a slow machine. A deadline that decides an outcome (a
// sensor silent for 3 s has failed; the virtual Kinect's patience; a device away for 500 ms)
// is multiplied by one factor: PAIRLAB_TIMEOUT_SCALE when set (a number >= 1), else the build's
// default (1; 5 in the sanitizer and fuzz builds, whose code runs several times slower). So the
// same tests pass on a fast desktop and under ASan on a loaded 2-core CI machine, and a user on a
// slow computer can widen every deadline at once.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdlib>

// The compilers say when the sanitizers are on (GCC's macros; clang's __has_feature).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define PAIRLAB_DEFAULT_TIMEOUT_SCALE 5
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define PAIRLAB_DEFAULT_TIMEOUT_SCALE 5
#endif
#endif
#ifndef PAIRLAB_DEFAULT_TIMEOUT_SCALE
#define PAIRLAB_DEFAULT_TIMEOUT_SCALE 1
#endif

namespace pairlab {

// The factor a PAIRLAB_TIMEOUT_SCALE text asks for, or `fallback`: an unreadable value, one
// below 1 (deadlines are only ever widened) or above 1000 is ignored.
inline double parse_timeout_scale(const char* text, double fallback) {
  if (!text || !*text) return fallback;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end && *end == '\0' && std::isfinite(value) && value >= 1.0 && value <= 1000.0) return value;
  return fallback;
}

inline double timeout_scale() {
  static const double scale =
      parse_timeout_scale(std::getenv("PAIRLAB_TIMEOUT_SCALE"), PAIRLAB_DEFAULT_TIMEOUT_SCALE);
  return scale;
}

// How long a PostgreSQL server has to answer one statement before PairLab gives the
// connection up (docs/server.md, "When the server freezes"). A frozen server (SIGSTOP, a hung
// VM, a stalled disk) still has its kernel ACK every packet, so TCP keepalives never fire; this
// deadline is what bounds every statement. It is longer than the study's write lock wait
// (study_file::kBusyTimeoutMs, 10 s), so a writer queued behind others hears the server's own
// lock timeout first, and far longer than any one statement PairLab sends takes on a working
// server. Scaled like the others.
inline constexpr std::chrono::seconds kServerReplyTimeout{15};

template <class Rep, class Period>
std::chrono::milliseconds scaled(std::chrono::duration<Rep, Period> deadline) {
  const auto ms = std::chrono::duration_cast<std::chrono::duration<double, std::milli>>(deadline);
  return std::chrono::milliseconds(static_cast<long long>(std::ceil(ms.count() * timeout_scale())));
}

}  // namespace pairlab
