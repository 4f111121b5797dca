// Hands the votes put where no hand can be, after the clean-up of steps 8 and 9 (docs/tracker.md,
// step 10). The far wrist and hand of an arm the depth does not show, hanging behind the trunk,
// take their votes from the trunk and sit inside the trunk's silhouette at or behind its depth,
// where the depth cannot show them: they are NotTracked (and step 11 may put them at rest). A fist
// voted back past its wrist (its votes from the forearm) is put on the forearm's line at the hand's
// length beyond the wrist. The tip and thumb stay with their hand: they follow it where it was
// moved and are NotTracked with it.
#pragma once

#include "tracker/depth_tracker.h"
#include "tracker/forest.h"

namespace pairlab::tracker {

// `trunk_m` is the person's trunk (SpineBase to SpineShoulder) as HandReach measured it, 0 while
// unknown (the frame's own trunk is used where the depth shows it). `view` is the person's
// depth, the silhouette the far hand is looked for behind.
void put_misplaced_hands_right(TrackedBody& body, const PersonView& view, const CameraModel& camera,
                               float trunk_m);

}  // namespace pairlab::tracker
