// A joint lies inside its limb: its depth is the limb's visible surface plus the limb's radius.
// The forest learnt that offset on capsules; clothes (a loose shirt, trousers standing off the
// legs) bring the surface nearer the sensor, and the forest voted the clothed body's joints 2-6 cm
// too near. The radius is measured instead, per frame, from the person's own silhouette: the
// width of the limb's pixels across the bone's direction, in metres at the surface's depth.
#pragma once

#include <vector>

#include "tracker/forest.h"
#include "tracker/joints.h"

namespace pairlab::tracker {

// Moves each elbow, wrist, hand (its tip and thumb) and knee the depth shows along its pixel's
// ray to the surface's depth plus the measured radius, where the silhouette gives one (the limb
// seen across, not end-on, not cut by the partner, the move within what clothes can explain).
// The trunk, shoulders, hips, ankles and feet keep the forest's depth (docs/tracker.md).
void place_joints_inside_limbs(std::vector<JointGuess>& joints, const PersonView& view,
                               const CameraModel& camera);

}  // namespace pairlab::tracker
