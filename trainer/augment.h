// Motion-specific data augmentation for small studies (the paper's second open problem): each
// epoch every training clip is replaced by a randomly changed copy that is still a valid fist
// bump of the same two people, so a network trained on tens of takes sees more variety than
// its takes hold. The settings are hyper-parameters (method.h), stored with the run.
//
// The changes, each with its own setting:
//   mirror      the scene reflected through the vertical plane through both persons' roots:
//               each person's left and right swap, so RL becomes LR and RR becomes LL;
//   rotation    about the vertical through the pair's midpoint (the sensor's view changes);
//   time warp   a smooth monotone re-timing (faster, slower, earlier or later reach);
//   bone scale  one factor per person for all bones (taller, shorter), feet kept on the floor;
//   translation a horizontal shift of the pair.
// Joint states travel with the joints (a mirrored Inferred left hand is an Inferred right hand;
// a re-timed frame between a known and an unknown one is unknown).
#pragma once

#include <random>
#include <vector>

#include "dataset/layout.h"
#include "trainer/clip.h"
#include "trainer/method.h"

namespace pairlab::trainer {

Clip mirror_clip(const Layout& layout, const Clip& clip);
Clip rotate_clip(const Layout& layout, const Clip& clip, double radians);
// Frame f of the result samples the source at time F·w(f/F), w(u) = (u + bend·sin(πu)/π)/speed
// clamped to the clip; |bend| < 1 keeps it monotone.
Clip warp_clip(const Clip& clip, double speed, double bend);
// Scales every bone of one person (target = false: the input person) by `factor` about the
// floor point below its root.
Clip scale_person(const Layout& layout, const Clip& clip, bool target, double factor);
Clip translate_clip(const Clip& clip, const Eigen::Vector3f& shift);

// One random draw of all enabled changes (hyper.augment must be on to change anything).
Clip augment_clip(const Layout& layout, const Clip& clip, const HyperParameters& hyper,
                  std::mt19937& rng);
// The training clips of one epoch: deterministic for (hyper.seed, epoch).
std::vector<Clip> augmented_epoch(const Layout& layout, const std::vector<Clip>& clips,
                                  const HyperParameters& hyper, int epoch);

// B mirrored in its own sagittal plane (the vertical plane through its root facing A), left
// and right swapped: the other valid answer when B may use either hand (trainer/loss.h,
// multi-answer loss).
std::vector<Pose> mirrored_partner(const Layout& layout, const Clip& clip);

}  // namespace pairlab::trainer
