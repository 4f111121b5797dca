// Suggestions for a take: the contact frame and the hand each person used, each with a
// confidence in [0, 1]. The contact frame follows the paper (docs/method.md, metric 3): the frame
// where the two persons' hands are closest. Raw Kinect hands jitter by a few centimetres and
// drop out, so the distance of every hand pair is cleaned before the minimum is taken:
//   1. per frame the distance of each (hand of A, hand of B) pair, weighted 1 when both hands
//      are tracked, `inferred_weight` when one is inferred, 0 (missing) when one is untracked;
//      the contact is timed on a point between the hand and its wrist (`wrist_share`), the
//      hand decision and the distances shown on the hand joints themselves;
//   2. a weighted median over +-median_half_window frames removes single-frame glitches;
//   3. a weighted local quadratic fit over +-fit_half_window frames (Savitzky-Golay with gaps)
//      removes jitter and bridges short losses;
//   4. a first estimate is the minimum of the closest pair of any two hands;
//   5. the hand of each person is decided there (below);
//   6. the contact frame is found on the decided hands' distance (dataset/contact_frame.h, the
//      definition of the truth and the metrics too; where they meet in two pairs and one is
//      clearly tracked better, that pair's alone): its minimum, then moved back to the
//      first frame of the final approach within `arrival_m` of that minimum. Fists arrive
//      fast and then rest or recoil slowly, so the lowest point of the rest is decided by
//      jitter while the arrival is sharp.
// The hand of a person is the one that reached toward the partner: its forward travel (along
// the horizontal line between the two persons' chests) from the take's start to contact, and
// its distance to the partner's nearest hand there. Both hands (B) when the weaker hand
// travels at least `both_ratio` as far as the stronger one and both come close to the partner.
// The take's planned hands (its grid cell's condition, what the operator prompted), when given,
// decide where the tracked evidence is weak: a tracker can place a hand it does not see at the
// partner's fist or leave it hanging. A person's hands differ from the plan only when the
// joints that say so are Tracked around contact (at least `clear_tracked` of the frames): the
// planned hand hung (travelled less than `both_ratio` of the other) for a single hand; the
// other hand reached and touched too for both. The protocol has both persons use both hands or
// neither, so a pair of one both-hands and one single-hand person is taken back to the plan for
// whichever of them deviates from it.
// Frames and the reported contact frame use Frame::index (the take's original numbering).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dataset/layout.h"
#include "dataset/pose.h"
#include "dataset/types.h"

namespace pairlab::annotate {

struct SuggestOptions {
  double inferred_weight = 0.3;
  int median_half_window = 2;
  int fit_half_window = 3;
  // Contact: the first frame of the final approach within this of the minimum distance.
  double arrival_m = 0.008;
  // Frames around the first estimate searched on the decided hands' distance.
  int refine_window = 12;
  // Half-width, in frames, of the window around contact that the hand decision looks at.
  int hand_window = 3;
  double both_ratio = 0.55;
  // A hand farther than this from the partner's nearest hand at contact did not touch.
  double touch_distance_m = 0.25;
  // Evidence against the planned hands counts when the hands saying so are Tracked in at least
  // this share of the frames around contact.
  double clear_tracked = 0.8;
  // Where the hands meet in two pairs, the contact is timed on one alone when it was Tracked
  // (both hands) in at least this larger share of the frames around contact than the other...
  double pair_tracked_margin = 0.6;
  // ...or, Tracked alike, came at least this much closer.
  double pair_closer_m = 0.05;
  // The contact is timed on the point this share of the way from each hand joint to its wrist
  // (the hand alone where the wrist is unknown or the layout has none). In the hold after a
  // bump a depth tracker draws both hand joints into the fists' merged pixels and their
  // distance keeps falling after the contact, while the wrists behind them hold; halfway keeps
  // the hands' sharp arrival and halves the drift
  // (docs/decisions/2026-12-25-suggestions-timed-on-the-fist.md).
  double wrist_share = 0.5;
};

struct ContactSuggestion {
  int frame = 0;            // Frame::index
  double distance_m = 0.0;  // cleaned hand-to-hand distance at that frame
  double confidence = 0.0;  // 0..1
};

struct HandEvidence {
  double reach_m = 0.0;     // forward reach toward the partner at contact
  double travel_m = 0.0;    // reach at contact minus reach at the take's start
  double distance_m = 0.0;  // to the partner's nearest hand around contact
  double tracked = 0.0;     // share of the frames around contact the hand was Tracked
  bool seen = false;        // the hand had data around contact
};

struct HandSuggestion {
  Hand hand = Hand::Right;
  double confidence = 0.0;
  bool from_plan = false;  // the evidence was too weak to differ from the planned hand
  HandEvidence left;
  HandEvidence right;
};

struct Suggestion {
  std::optional<ContactSuggestion> contact;  // empty when no frame has both persons' hands
  std::optional<HandSuggestion> hand_a;
  std::optional<HandSuggestion> hand_b;
  // The cleaned distance of the closest hand pair per frame (NaN where unknown), for plots.
  std::vector<double> distance_m;
};

// Cleaned distance between one hand of A and one hand of B, per frame (NaN where unknown),
// each measured from the point `wrist_share` of the way from the hand joint to its wrist.
std::vector<double> hand_distance(const Layout& layout, const std::vector<Frame>& frames,
                                  Hand hand_a, Hand hand_b, double wrist_share,
                                  const SuggestOptions& options = {});

// `planned`: the take's planned hands (Take::hands), when it has them.
Suggestion suggest(const Layout& layout, const std::vector<Frame>& frames,
                   const SuggestOptions& options = {},
                   const std::optional<HandCombination>& planned = std::nullopt);

// The suggestion as an annotation under the reserved annotator "suggested". Its confidence is
// the lowest of the three; the note spells out each one.
Annotation suggestion_annotation(Id take_id, const Suggestion& suggestion);

}  // namespace pairlab::annotate
