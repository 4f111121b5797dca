// Two persons' hands are never nearer than their flesh allows (docs/tracker.md step 12). Where
// two fists or palms touch, their pixels merge and both hands take votes from the merged blob:
// in the depth-only sessions the bumping hands went on closing after the contact, to 1 cm, and
// the contact's minimum came frames late.
#pragma once

#include <vector>

#include "tracker/depth_tracker.h"

namespace pairlab::tracker {

// Two hands of different persons both reported (Tracked or Inferred) whose centres lie nearer
// than this are pushed apart along the line between them, each by half of what is missing, with
// their tips and thumbs. Two palms pressed together (a high five) have their centres 2.5-3 cm
// apart, two fists meeting knuckle to knuckle more: no hand contact is nearer.
inline constexpr float kHandsApartM = 0.025f;

void keep_hands_apart(std::vector<TrackedBody>& bodies, float apart_m = kHandsApartM);

}  // namespace pairlab::tracker
