// The tiers PairLab writes into and reads from an ELAN document, and how a frame becomes a
// time and back. Shared by eaf_export.cpp and eaf_import.cpp.
#pragma once

#include <string>
#include <vector>

#include "dataset/pose.h"

namespace pairlab::formats {

inline constexpr const char* kEafTiers[] = {"contact", "hands", "flags", "trim", "review", "note"};
inline constexpr const char* kEafTakeProperty = "pairlab:take";
// Present with the value "left out" when the export left the notes out: importing the
// document back then keeps each annotator's note instead of storing it as erased.
inline constexpr const char* kEafNotesProperty = "pairlab:notes";
inline constexpr const char* kEafNotesLeftOut = "left out";

// Milliseconds of each frame's start (its timestamp) and of the take's end (the last frame's
// timestamp plus one frame period).
struct FrameTimes {
  std::vector<long long> start_ms;
  long long end_ms = 0;

  FrameTimes(const std::vector<Frame>& frames, double fps);
  long long begin_of(int frame) const { return start_ms[static_cast<std::size_t>(frame)]; }
  long long end_of(int frame) const;  // the next frame's start
  // The frame whose start is nearest to `ms`; for an annotation's begin.
  int frame_at(long long ms) const;
  // The last frame starting before `ms`; for an annotation's end.
  int last_frame_before(long long ms) const;
};

}  // namespace pairlab::formats
