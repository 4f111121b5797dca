#include "trainer/contact_frame.h"

#include <algorithm>
#include <limits>

namespace pairlab::trainer {

std::vector<HandPair> contact_hand_pairs(const Layout& layout, const Clip& clip) {
  auto joint = [&](Hand h) { return h == Hand::Left ? layout.hand_left : layout.hand_right; };
  if (clip.input_hand == Hand::Both || clip.target_hand == Hand::Both) {
    return {{layout.hand_left, layout.hand_right}, {layout.hand_right, layout.hand_left}};
  }
  return {{joint(clip.input_hand), joint(clip.target_hand)}};
}

int closest_frame(const std::vector<Pose>& x, const std::vector<Pose>& p, const HandPair& h) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < std::min(x.size(), p.size()); ++f) {
    if (!x[f].known(h.x) || !p[f].known(h.y)) continue;
    const double d = (x[f].position.col(h.x) - p[f].position.col(h.y)).norm();
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(f);
    }
  }
  return best;
}

std::vector<int> contact_frames(const Layout& layout, const Clip& clip,
                                const std::vector<Pose>& partner) {
  std::vector<int> frames;
  for (const HandPair& h : contact_hand_pairs(layout, clip))
    frames.push_back(closest_frame(clip.input, partner, h));
  return frames;
}

}  // namespace pairlab::trainer
