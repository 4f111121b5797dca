#include "annotate/suggest.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "annotate/signal.h"
#include "dataset/contact_frame.h"

namespace pairlab::annotate {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int hand_joint(const Layout& layout, Hand hand) {
  return hand == Hand::Left ? layout.hand_left : layout.hand_right;
}

double joint_weight(const Pose& pose, int joint, double inferred_weight) {
  if (joint < 0 || joint >= pose.joint_count()) return 0.0;
  switch (pose.state[joint]) {
    case JointState::Tracked:
      return 1.0;
    case JointState::Inferred:
      return inferred_weight;
    case JointState::NotTracked:
      break;
  }
  return 0.0;
}

// The hand's wrist: its parent joint when that is a wrist, else the hand itself.
int wrist_joint(const Layout& layout, int hand) {
  if (hand < 0) return hand;
  const int parent = layout.parent[hand];
  if (parent >= 0 && layout.joints[parent].find("Wrist") != std::string::npos) return parent;
  return hand;
}

// The point `share` of the way from the hand to its wrist; the hand where the wrist is unknown.
Eigen::Vector3f fist_point(const Pose& pose, int hand, int wrist, double share) {
  if (share <= 0.0 || wrist == hand || !pose.known(wrist)) return pose.position.col(hand);
  const float s = static_cast<float>(share);
  return (1.0f - s) * pose.position.col(hand) + s * pose.position.col(wrist);
}

// The point between the shoulders: where a person's reach is measured from.
int chest_joint(const Layout& layout) {
  for (const char* name : {"SpineShoulder", "Neck", "SpineMid", "Torso"}) {
    const int j = layout.index_of(name);
    if (j >= 0) return j;
  }
  return layout.root;
}

double clamp01(double x) {
  return std::clamp(std::isfinite(x) ? x : 0.0, 0.0, 1.0);
}

double median_of(std::vector<double> values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  if (values.empty()) return kNaN;
  const auto mid = values.begin() + static_cast<long>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

const Pose& pose_a(const Frame& f) {
  return f.a;
}
const Pose& pose_b(const Frame& f) {
  return f.b;
}

// Forward reach of `hand` of the person picked by `self` toward the other person, per frame.
std::vector<double> reach(const Layout& layout, const std::vector<Frame>& frames,
                          const Pose& (*self)(const Frame&), const Pose& (*other)(const Frame&),
                          Hand hand) {
  const int chest = chest_joint(layout);
  const int h = hand_joint(layout, hand);
  std::vector<double> out(frames.size(), kNaN);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const Pose& me = self(frames[f]);
    const Pose& partner = other(frames[f]);
    if (!me.known(chest) || !me.known(h) || !partner.known(chest)) continue;
    Eigen::Vector3f toward = partner.position.col(chest) - me.position.col(chest);
    toward.y() = 0.0f;  // reach is horizontal: people differ in height
    const float norm = toward.norm();
    if (norm < 1e-3f) continue;
    out[f] = static_cast<double>((me.position.col(h) - me.position.col(chest)).dot(toward / norm));
  }
  return out;
}

std::vector<double> smooth_series(const std::vector<double>& raw, const std::vector<double>& weight,
                                  const SuggestOptions& options) {
  const auto median = weighted_median(raw, weight, options.median_half_window);
  return local_polynomial(median, weight, options.fit_half_window, 2);
}

HandSuggestion decide_hand(const HandEvidence& left, const HandEvidence& right,
                           const SuggestOptions& options) {
  HandSuggestion out;
  out.left = left;
  out.right = right;
  if (!left.seen && !right.seen) {
    out.confidence = 0.0;
    return out;
  }
  if (left.seen != right.seen) {
    out.hand = left.seen ? Hand::Left : Hand::Right;
    out.confidence = 0.3;
    return out;
  }
  const bool left_touches = left.distance_m <= options.touch_distance_m;
  const bool right_touches = right.distance_m <= options.touch_distance_m;
  const double strong = std::max(left.travel_m, right.travel_m);
  const double weak = std::min(left.travel_m, right.travel_m);
  const Hand stronger = left.travel_m >= right.travel_m ? Hand::Left : Hand::Right;
  if (strong < 0.05) {
    // Nobody reached: fall back on which hand ended closest to the partner.
    out.hand = left.distance_m <= right.distance_m ? Hand::Left : Hand::Right;
    out.confidence = 0.2;
    return out;
  }
  const double ratio = std::max(0.0, weak) / strong;
  if (ratio >= options.both_ratio && left_touches && right_touches) {
    out.hand = Hand::Both;
    out.confidence = clamp01(0.5 + (ratio - options.both_ratio) / (1.0 - options.both_ratio));
    return out;
  }
  out.hand = stronger;
  const bool stronger_touches = stronger == Hand::Left ? left_touches : right_touches;
  const bool other_touches = stronger == Hand::Left ? right_touches : left_touches;
  if (!stronger_touches && other_touches) {
    out.hand = stronger == Hand::Left ? Hand::Right : Hand::Left;
    out.confidence = 0.3;
    return out;
  }
  out.confidence = clamp01(0.5 + (options.both_ratio - ratio) / options.both_ratio);
  if (!stronger_touches) out.confidence *= 0.5;
  return out;
}

Hand other_hand(Hand hand) {
  return hand == Hand::Left ? Hand::Right : Hand::Left;
}

const HandEvidence& evidence_of(const HandSuggestion& s, Hand hand) {
  return hand == Hand::Left ? s.left : s.right;
}

// Whether the evidence says, through Tracked joints, that the person's hands were not the
// planned ones: a tracker reports a hand it cannot see as Inferred, often at the partner's fist
// (the far hand's votes come from the near fist) or hanging (the far arm behind the trunk).
bool clearly_not_planned(const HandSuggestion& s, Hand planned, const SuggestOptions& options) {
  const double strong = std::max(s.left.travel_m, s.right.travel_m);
  const auto tracked = [&](const HandEvidence& e) { return e.tracked >= options.clear_tracked; };
  const auto hung = [&](const HandEvidence& e) {
    return tracked(e) && std::max(0.0, e.travel_m) < options.both_ratio * strong;
  };
  const auto touched = [&](const HandEvidence& e) {
    return tracked(e) && e.distance_m <= options.touch_distance_m;
  };
  if (planned == Hand::Both) return hung(s.left) || hung(s.right);
  const HandEvidence& mine = evidence_of(s, planned);
  const HandEvidence& other = evidence_of(s, other_hand(planned));
  if (s.hand == Hand::Both) return touched(other) && !hung(other);
  return hung(mine) && touched(other);
}

void take_plan(HandSuggestion& s, Hand planned) {
  s.hand = planned;
  s.from_plan = true;
  // The plan is what was asked, not what was seen: a reviewer should look.
  s.confidence = std::min(s.confidence, 0.4);
}

void weigh_plan(HandSuggestion& a, HandSuggestion& b, const HandCombination& planned,
                const SuggestOptions& options) {
  if (a.hand != planned.a && !clearly_not_planned(a, planned.a, options)) take_plan(a, planned.a);
  if (b.hand != planned.b && !clearly_not_planned(b, planned.b, options)) take_plan(b, planned.b);
  if ((a.hand == Hand::Both) == (b.hand == Hand::Both)) return;
  if (a.hand != planned.a) take_plan(a, planned.a);
  if (b.hand != planned.b) take_plan(b, planned.b);
}

int side_of(Hand h) {
  return h == Hand::Left ? 0 : 1;
}

// The decided hands' cleaned distance per frame, by the one definition (dataset/contact_frame.h).
std::vector<double> named_distance(const std::vector<double> (&pair)[2][2], Hand a, Hand b) {
  const std::size_t n = pair[0][0].size();
  std::vector<double> out(n, kNaN);
  for (std::size_t f = 0; f < n; ++f) {
    out[f] = named_hands_distance(
        a, b, [&](Hand ha, Hand hb) { return pair[side_of(ha)][side_of(hb)][f]; });
  }
  return out;
}

struct PairSeen {
  MeetingHands hands;
  double tracked = 0.0;  // share of the frames around contact both hands were Tracked
  double closest_m = std::numeric_limits<double>::infinity();  // its cleaned minimum there
};

// Where the decided hands meet in two pairs (both hands each, or both against one), the pairs
// meet in the same frame (the simulator's truth: the contact of each pair alone is the contact
// of their mean in every two-handed take of seeds 41-43), but a tracker often loses one of them
// where the fists' pixels merge: NotTracked, or Tracked and stalled a fist short of the
// partner's. The contact is then timed on the pair seen meeting alone: the one Tracked in
// clearly more of the frames around contact, else the one coming clearly closer.
std::vector<double> timing_distance(const Layout& layout, const std::vector<Frame>& frames,
                                    const std::vector<double> (&pair)[2][2], Hand a, Hand b,
                                    int rough, const SuggestOptions& options) {
  const std::vector<MeetingHands> meeting = meeting_hands(a, b);
  if (meeting.size() < 2) return named_distance(pair, a, b);
  const int n = static_cast<int>(frames.size());
  const int from = std::max(0, rough - options.refine_window);
  const int to = std::min(n - 1, rough + options.refine_window);
  std::vector<PairSeen> seen;
  for (const MeetingHands& m : meeting) {
    PairSeen p{m};
    const std::vector<double>& d = pair[side_of(m.a)][side_of(m.b)];
    const int ja = hand_joint(layout, m.a);
    const int jb = hand_joint(layout, m.b);
    int tracked = 0, count = 0;
    for (int f = std::max(0, rough - options.hand_window);
         f <= std::min(n - 1, rough + options.hand_window); ++f, ++count) {
      if (joint_weight(frames[f].a, ja, 0.0) > 0.0 && joint_weight(frames[f].b, jb, 0.0) > 0.0)
        ++tracked;
    }
    p.tracked = count ? static_cast<double>(tracked) / count : 0.0;
    for (int f = from; f <= to; ++f)
      if (std::isfinite(d[f])) p.closest_m = std::min(p.closest_m, d[f]);
    seen.push_back(p);
  }
  const PairSeen& x = seen[0];
  const PairSeen& y = seen[1];
  const PairSeen* alone = nullptr;
  if (std::abs(x.tracked - y.tracked) >= options.pair_tracked_margin)
    alone = x.tracked > y.tracked ? &x : &y;
  else if (std::abs(x.closest_m - y.closest_m) >= options.pair_closer_m)
    alone = x.closest_m < y.closest_m ? &x : &y;
  if (!alone || !std::isfinite(alone->closest_m)) return named_distance(pair, a, b);
  return pair[side_of(alone->hands.a)][side_of(alone->hands.b)];
}

}  // namespace

std::vector<double> hand_distance(const Layout& layout, const std::vector<Frame>& frames,
                                  Hand hand_a, Hand hand_b, double wrist_share,
                                  const SuggestOptions& options) {
  const int ja = hand_joint(layout, hand_a);
  const int jb = hand_joint(layout, hand_b);
  const int wa = wrist_joint(layout, ja);
  const int wb = wrist_joint(layout, jb);
  std::vector<double> raw(frames.size(), kNaN);
  std::vector<double> weight(frames.size(), 0.0);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const double w = joint_weight(frames[f].a, ja, options.inferred_weight) *
                     joint_weight(frames[f].b, jb, options.inferred_weight);
    if (w <= 0.0) continue;
    weight[f] = w;
    raw[f] = static_cast<double>((fist_point(frames[f].a, ja, wa, wrist_share) -
                                  fist_point(frames[f].b, jb, wb, wrist_share))
                                     .norm());
  }
  return smooth_series(raw, weight, options);
}

Suggestion suggest(const Layout& layout, const std::vector<Frame>& frames,
                   const SuggestOptions& options, const std::optional<HandCombination>& planned) {
  Suggestion out;
  const int n = static_cast<int>(frames.size());
  out.distance_m.assign(frames.size(), kNaN);
  if (n == 0) return out;

  // Cleaned distance of every hand pair; [a hand][b hand], Left = 0, Right = 1: between the
  // hand joints (`pair`, what the hands and the plots go by) and between the points the
  // contact is timed on (`timing`).
  std::vector<double> pair[2][2];
  std::vector<double> timing[2][2];
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < 2; ++k) {
      const Hand ha = i == 0 ? Hand::Left : Hand::Right;
      const Hand hb = k == 0 ? Hand::Left : Hand::Right;
      pair[i][k] = hand_distance(layout, frames, ha, hb, 0.0, options);
      timing[i][k] = hand_distance(layout, frames, ha, hb, options.wrist_share, options);
    }
  }
  std::vector<double> closest_timing(frames.size(), kNaN);
  for (int f = 0; f < n; ++f) {
    for (int i = 0; i < 2; ++i) {
      for (int k = 0; k < 2; ++k) {
        const double d = pair[i][k][f];
        if (std::isfinite(d) && !(out.distance_m[f] <= d)) out.distance_m[f] = d;
        const double t = timing[i][k][f];
        if (std::isfinite(t) && !(closest_timing[f] <= t)) closest_timing[f] = t;
      }
    }
  }
  int best = contact_frame(closest_timing);
  if (best < 0) return out;

  // A first estimate from the closest pair of any hands, good enough to judge the hands.
  const int rough = best;
  // Hands: evidence of each hand of each person around contact.
  auto evidence = [&](const Pose& (*self)(const Frame&), const Pose& (*other)(const Frame&),
                      Hand hand, bool person_a) {
    HandEvidence e;
    const auto r = reach(layout, frames, self, other, hand);
    const int w = options.hand_window;
    const int contact = rough;
    std::vector<double> at_contact;
    double nearest = std::numeric_limits<double>::infinity();
    const int mine = hand == Hand::Left ? 0 : 1;
    const int joint = hand_joint(layout, hand);
    int tracked = 0;
    for (int f = std::max(0, contact - w); f <= std::min(n - 1, contact + w); ++f) {
      at_contact.push_back(r[f]);
      const Pose& me = self(frames[f]);
      if (joint < me.joint_count() && me.state[joint] == JointState::Tracked) ++tracked;
      for (int k = 0; k < 2; ++k) {
        const double d = person_a ? pair[mine][k][f] : pair[k][mine][f];
        if (std::isfinite(d)) nearest = std::min(nearest, d);
      }
    }
    std::vector<double> at_start;
    for (int f = 0; f < n && at_start.size() < 10; ++f) {
      if (std::isfinite(r[f])) at_start.push_back(r[f]);
    }
    e.reach_m = median_of(at_contact);
    const double start = median_of(at_start);
    e.seen = std::isfinite(e.reach_m) && std::isfinite(nearest);
    e.travel_m = std::isfinite(start) ? e.reach_m - start : e.reach_m;
    e.distance_m = nearest;
    e.tracked = at_contact.empty()
                    ? 0.0
                    : static_cast<double>(tracked) / static_cast<double>(at_contact.size());
    if (!e.seen) e = HandEvidence{};
    return e;
  };
  out.hand_a = decide_hand(evidence(pose_a, pose_b, Hand::Left, true),
                           evidence(pose_a, pose_b, Hand::Right, true), options);
  out.hand_b = decide_hand(evidence(pose_b, pose_a, Hand::Left, false),
                           evidence(pose_b, pose_a, Hand::Right, false), options);
  // The contact is timed on the hands seen meeting even where the plan names others: a hand
  // the tracker mislabels (the far hand's votes from the near fist) still met at that moment,
  // while the plan's hand may be the one the tracker left somewhere else.
  const Hand seen_a = out.hand_a->hand;
  const Hand seen_b = out.hand_b->hand;
  if (planned) weigh_plan(*out.hand_a, *out.hand_b, *planned, options);

  // The contact frame proper, on the distance of the hands seen meeting (the paper's "hand" of
  // the clip), as dataset/contact_frame.h defines it for the truth and the metrics too.
  const std::vector<double> named =
      timing_distance(layout, frames, timing, seen_a, seen_b, rough, options);
  best = contact_frame(named, rough - options.refine_window, rough + options.refine_window);
  if (best < 0) best = rough;
  const std::vector<double>& d = std::isfinite(named[best]) ? named : closest_timing;
  const double minimum = d[best];
  // Fists arrive fast and then rest or recoil slowly, so after contact the distance stays
  // within jitter of its minimum for several frames: the first arrival near the minimum marks
  // the contact, not the (noise-driven) lowest point of the rest.
  int contact = best;
  while (contact > 0 && std::isfinite(d[contact - 1]) &&
         d[contact - 1] <= minimum + options.arrival_m) {
    --contact;
  }
  // Confidence: data around contact, a clear dip below the rest of the take, hands that meet.
  int known_near = 0;
  const int near = 5;
  for (int f = std::max(0, contact - near); f <= std::min(n - 1, contact + near); ++f) {
    const Pose& a = frames[f].a;
    const Pose& b = frames[f].b;
    const bool a_hand = a.known(layout.hand_left) || a.known(layout.hand_right);
    const bool b_hand = b.known(layout.hand_left) || b.known(layout.hand_right);
    if (a_hand && b_hand) ++known_near;
  }
  const double coverage = clamp01(static_cast<double>(known_near) / (2 * near + 1) / 0.8);
  // How close the hand joints themselves came, for the dip and the closeness.
  const std::vector<double> hands =
      timing_distance(layout, frames, pair, seen_a, seen_b, rough, options);
  const double at_contact =
      std::isfinite(hands[contact]) ? hands[contact] : out.distance_m[contact];
  const double depth = clamp01((median_of(out.distance_m) - at_contact) / 0.2);
  const double closeness = clamp01(1.0 - (at_contact - 0.10) / 0.20);
  // A sharp arrival pins the frame; a slow one (fists meeting almost at rest) leaves the
  // arrival within jitter over several frames.
  const int before = std::max(0, contact - 2);
  const double drop = std::isfinite(d[before]) ? d[before] - d[contact] : 0.0;
  const double sharpness = clamp01(0.5 + drop / 0.12);
  out.contact = ContactSuggestion{frames[contact].index, at_contact,
                                  coverage * depth * closeness * sharpness};

  return out;
}

Annotation suggestion_annotation(Id take_id, const Suggestion& suggestion) {
  Annotation a;
  a.take_id = take_id;
  a.annotator = kSuggestionAnnotator;
  double confidence = 1.0;
  char note[160];
  double c_contact = 0.0, c_a = 0.0, c_b = 0.0;
  if (suggestion.contact) {
    a.contact_frame = suggestion.contact->frame;
    c_contact = suggestion.contact->confidence;
  }
  if (suggestion.hand_a) {
    a.hand_a = suggestion.hand_a->hand;
    c_a = suggestion.hand_a->confidence;
  }
  if (suggestion.hand_b) {
    a.hand_b = suggestion.hand_b->hand;
    c_b = suggestion.hand_b->confidence;
  }
  confidence = std::min({c_contact, c_a, c_b});
  std::snprintf(note, sizeof note, "confidence: contact %.2f, hand A %.2f, hand B %.2f", c_contact,
                c_a, c_b);
  a.confidence = confidence;
  a.note = note;
  return a;
}

}  // namespace pairlab::annotate
