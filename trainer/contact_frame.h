// The contact frame of a clip as the metrics define it (trainer/metrics.h): the frame where the
// input person's annotated hand comes closest to the partner's, f_col with the real partner and
// f̂_col with a generated one. The metrics and the studio's playback markers both call this.
#pragma once

#include <vector>

#include "dataset/layout.h"
#include "trainer/clip.h"

namespace pairlab::trainer {

// A joint of the input person (x) and one of the partner (y).
struct HandPair {
  int x = 0;
  int y = 0;
};

// The clip's annotated hands as joint pairs: one pair, or for both hands the two crossed pairs
// (x.left with y.right, x.right with y.left).
std::vector<HandPair> contact_hand_pairs(const Layout& layout, const Clip& clip);

// argmin over frames of |x_f,hx - p_f,hy| where both joints are known; -1 if no frame has both.
int closest_frame(const std::vector<Pose>& x, const std::vector<Pose>& p, const HandPair& h);

// One contact frame per hand pair of contact_hand_pairs(), `partner` against clip.input.
std::vector<int> contact_frames(const Layout& layout, const Clip& clip,
                                const std::vector<Pose>& partner);

}  // namespace pairlab::trainer
