// The trunk's depth from the neck's. Clothes (a shirt, a jacket) stand out from the trunk, and
// the forest, which learnt the capsules' bare trunk, votes a clothed trunk's joints nearer the
// sensor than they are (`tracker evaluate --per-joint`: SpineBase 5.6 cm, SpineMid 5.0 cm, the
// shoulders and hips 3-5 cm), while the neck and the head, which clothes leave bare, are 0.5 cm
// off. A person's spine lies in its own sagittal plane, and so does its neck: where the sensor
// sees the person from the side, as the protocol's pairs are seen, that plane's place along the
// sensor's rays is the neck's, and the trunk is moved back onto it. The clothes do not change
// within a take, so the move is the median of the person's frames so far.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tracker/joints.h"

namespace pairlab::tracker {

class TrunkDepth {
 public:
  // Moves the spine, the shoulders and the hips along their rays (away from the sensor only, at
  // most 10 cm) by the median of the moves that put the spine in the neck's sagittal plane.
  // `facing`: where the person faces, level; `up`: the floor's normal. A person seen from the
  // front (its sagittal plane along the rays, within 60 degrees) or whose neck the depth does
  // not show adds no frame of its own.
  void place(std::vector<JointGuess>& joints, const Eigen::Vector3f& facing,
             const Eigen::Vector3f& up);

 private:
  std::vector<float> moves_;  // metres along the ray, one per frame that measured it
};

// The shoulder away from the sensor, reported Tracked where the neck's sagittal plane says it
// cannot be: less far behind that plane than half of what the near shoulder is in front of it.
// Its votes then come from the trunk or the near shoulder (the depth-only session: the far
// shoulder Tracked 4-24 % of the frames, 13-19 cm nearer the sensor than it is, 18-23 cm off),
// and the arm it starts is not in view (docs/tracker.md, step 8). It becomes Inferred.
void report_far_shoulder_in_front_unseen(std::vector<JointGuess>& joints,
                                         const Eigen::Vector3f& facing, const Eigen::Vector3f& up);

}  // namespace pairlab::tracker
