// The paper's four metrics (docs/method.md, section "Metrics") plus smoothness, per clip.
// Positions are metres inside; the values are reported in cm (and frames).
//   rmse_cm             sqrt(mean over frames f>=1 and known joints of |ŷ-y|²)
//   bone_std_cm         per bone of the kinematic tree, std over frames of its generated length;
//                       mean over bones
//   contact_frame_error |f̂_col - f_col|, f_col = argmin_f d(x_hands, y_hands),
//                       f̂_col = argmin_f d(x_hands, ŷ_hands)
//   hand_error_cm       |ŷ_hand - y_hand| at f_col (both hands: the mean of the two)
//   jerk_cm             mean |third difference| of generated joint positions (cm per frame³)
//   max_jump_cm         largest frame-to-frame move of any generated joint
// d is the named hands' distance of dataset/contact_frame.h, the simulator's truth's and the
// suggestion's too: for both hands the mean of the two facing pairs (x.left with y.right,
// x.right with y.left), so a both-hands clip has one contact frame. Joints unknown
// in the target's frame, or excluded by the model, count nowhere. Frame 0 is the start pose
// (given, not generated) and is left out of RMSE.
#pragma once

#include <string>
#include <vector>

#include "dataset/layout.h"
#include "trainer/clip.h"

namespace pairlab::trainer {

struct ClipMetrics {
  double rmse_cm = 0.0;
  double bone_std_cm = 0.0;
  double contact_frame_error = 0.0;
  double hand_error_cm = 0.0;
  double jerk_cm = 0.0;
  double max_jump_cm = 0.0;
};

// Names as stored in the study, in the order of ClipMetrics.
const std::vector<std::string>& metric_names();
std::vector<double> metric_values(const ClipMetrics& m);

ClipMetrics clip_metrics(const Layout& layout, const Clip& clip, const std::vector<Pose>& generated,
                         const std::vector<bool>& excluded);

}  // namespace pairlab::trainer
