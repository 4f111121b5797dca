#include "dataset/contact_frame.h"

#include <algorithm>

namespace pairlab {

std::vector<MeetingHands> meeting_hands(Hand a, Hand b) {
  if (a == Hand::Both && b == Hand::Both)
    return {{Hand::Left, Hand::Right}, {Hand::Right, Hand::Left}};
  if (a == Hand::Both) return {{Hand::Left, b}, {Hand::Right, b}};
  if (b == Hand::Both) return {{a, Hand::Left}, {a, Hand::Right}};
  return {{a, b}};
}

double named_hands_distance(const Layout& layout, const Pose& a, const Pose& b, Hand hand_a,
                            Hand hand_b) {
  auto joint = [&](Hand h) { return h == Hand::Left ? layout.hand_left : layout.hand_right; };
  return named_hands_distance(hand_a, hand_b, [&](Hand ha, Hand hb) {
    const int ja = joint(ha), jb = joint(hb);
    if (!a.known(ja) || !b.known(jb)) return std::numeric_limits<double>::quiet_NaN();
    return static_cast<double>((a.position.col(ja) - b.position.col(jb)).norm());
  });
}

int contact_frame(const std::vector<double>& named_distance, int from, int to) {
  const int last = std::min(to, static_cast<int>(named_distance.size()) - 1);
  int best = -1;
  for (int f = std::max(0, from); f <= last; ++f) {
    const double d = named_distance[static_cast<std::size_t>(f)];
    if (std::isfinite(d) && (best < 0 || d < named_distance[static_cast<std::size_t>(best)]))
      best = f;
  }
  return best;
}

int contact_frame(const Layout& layout, const std::vector<Pose>& a, const std::vector<Pose>& b,
                  Hand hand_a, Hand hand_b) {
  std::vector<double> distance(std::min(a.size(), b.size()));
  for (std::size_t f = 0; f < distance.size(); ++f)
    distance[f] = named_hands_distance(layout, a[f], b[f], hand_a, hand_b);
  return contact_frame(distance);
}

}  // namespace pairlab
