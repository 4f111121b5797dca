// What the studio accepts as a participant before it writes one through the Study: the store's
// own rule (dataset/names.h: safe code alphabet, body height, calendar consent date), a code
// unique in the study ignoring case (so "p07" cannot sneak in beside "P07"), and a plausible
// standing height for this study. No Qt: the dialog and the tests share these rules.
#pragma once

#include <string>
#include <vector>

#include "dataset/types.h"

namespace pairlab::studio {

inline constexpr double kMinHeightM = 1.0;
inline constexpr double kMaxHeightM = 2.3;

// Every reason `candidate` may not be stored, in words for the user; empty when it may.
// `existing` are the study's participants; the candidate's own row (same non-zero id) is
// ignored, so editing a participant keeps its code.
std::vector<std::string> participant_problems(const Participant& candidate,
                                              const std::vector<Participant>& existing);

}  // namespace pairlab::studio
