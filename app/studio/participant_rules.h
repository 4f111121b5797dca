// What the studio accepts as a participant before it writes one through the Study: a
// pseudonymous code unique in the study (ignoring case, so "p07" cannot sneak in beside "P07"),
// a plausible standing height, and a consent date in ISO form. No Qt: the dialog and the tests
// share these rules.
#pragma once

#include <string>
#include <vector>

#include "dataset/types.h"

namespace pairlab::studio {

inline constexpr double kMinHeightM = 1.0;
inline constexpr double kMaxHeightM = 2.3;

// True for a real calendar date written yyyy-mm-dd.
bool is_iso_date(const std::string& text);

// Every reason `candidate` may not be stored, in words for the user; empty when it may.
// `existing` are the study's participants; the candidate's own row (same non-zero id) is
// ignored, so editing a participant keeps its code.
std::vector<std::string> participant_problems(const Participant& candidate,
                                              const std::vector<Participant>& existing);

}  // namespace pairlab::studio
