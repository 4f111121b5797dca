// Pair assignment: which tracked body is person A and which is B, frame after frame. Pure
// geometry over BodyFrame (dataset/body_frame.h), shared by recording (capture/) and the NTU
// import (formats/), which therefore links no sensor code.
//
// Rules (docs/recording.md, "Pair assignment"):
// 1. Continuity first: a person keeps the body nearest to where they were last seen, if it is
//    within reach (reach_m + speed_m_per_s x time unseen). Tracker ids only break ties, so a
//    tracker that swaps ids between two people does not swap A and B.
// 2. Where they stand: a person with no recent position (start of the take, or unseen for
//    longer than lost_after_s) is found by side: A stands on the plan's side (a_side: +1 means
//    the sensor's left, +x) of B. A re-entering person with a new body id is found this way.
// 3. Bodies beyond A and B are ignored but flagged (a third person walking in); a person unseen
//    for longer than lost_after_s is flagged too. An absent person's pose is all NotTracked.
#pragma once

#include <string>
#include <vector>

#include "dataset/body_frame.h"
#include "dataset/layout.h"
#include "dataset/pose.h"

namespace pairlab {

struct PairAssignmentOptions {
  double lost_after_s = 0.5;   // unseen longer than this: lost (flagged, re-found by side)
  float reach_m = 0.5;         // how far a person may move between two frames and stay matched
  float speed_m_per_s = 2.0f;  // plus this much per second unseen
  int a_side = +1;             // +1: A on the sensor's left (+x) of B; -1: on its right
};

// What went wrong in a take, for the review screen and the take's note.
struct PairReport {
  int frames = 0;
  int frames_with_extra_bodies = 0;  // frames with more than two bodies in view
  int max_bodies = 0;
  int frames_a_absent = 0;
  int frames_b_absent = 0;
  double longest_gap_a_s = 0.0;  // longest stretch of the take without A
  double longest_gap_b_s = 0.0;
  int id_changes = 0;        // a person found under another body id (re-entry, tracker swap)
  bool third_body = false;   // a third body was in view
  bool person_lost = false;  // A or B unseen for longer than lost_after_s
  bool flagged() const { return third_body || person_lost; }
  // One sentence per problem, in the operator's words; empty when the take looks clean.
  std::vector<std::string> warnings() const;
};

struct PairedFrame {
  Frame frame;      // index and time_s count from restart_take(); a/b in the tracker's layout
  int body_a = -1;  // the tracker's body id used as A this frame, -1 when A is absent
  int body_b = -1;
  std::vector<int> extra_bodies;  // ids of the bodies that are neither A nor B
};

class PairAssigner {
 public:
  explicit PairAssigner(const Layout& layout, PairAssignmentOptions options = {});

  PairedFrame assign(const BodyFrame& frame);
  // Starts a new take: frame index and time from zero, the report cleared. Who is who is kept,
  // so the live view between takes and the take itself agree.
  void restart_take();
  const PairReport& report() const { return report_; }
  const PairAssignmentOptions& options() const { return options_; }
  const Layout& layout() const { return layout_; }

 private:
  struct Track {
    bool seen = false;
    Eigen::Vector3f last = Eigen::Vector3f::Zero();
    long long last_seen_us = 0;
    int body_id = -1;
  };
  struct Candidate {
    int body = 0;  // index into BodyFrame::bodies
    int id = 0;
    Eigen::Vector3f centre;
  };

  double unseen_s(const Track& track, long long now_us) const;
  void match_by_continuity(const std::vector<Candidate>& candidates, long long now_us,
                           int (&chosen)[2]) const;
  void match_by_side(const std::vector<Candidate>& candidates, long long now_us,
                     int (&chosen)[2]) const;
  void update_track(int person, const Candidate* candidate, long long now_us);

  const Layout& layout_;
  PairAssignmentOptions options_;
  Track tracks_[2];  // 0: A, 1: B
  PairReport report_;
  bool take_started_ = false;
  long long take_start_us_ = 0;
  int next_index_ = 0;
};

}  // namespace pairlab
