#include "dataset/pair_assignment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "dataset/errors.h"

namespace pairlab {
namespace {

// Prefer the body the tracker still calls by the same id when two are about equally near.
constexpr float kSameIdBonusM = 0.05f;

std::string seconds_text(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f s", s);
  return buffer;
}

}  // namespace

std::vector<std::string> PairReport::warnings() const {
  std::vector<std::string> out;
  if (third_body) {
    out.push_back("a third body was in view in " + std::to_string(frames_with_extra_bodies) +
                  " of " + std::to_string(frames) + " frames (up to " + std::to_string(max_bodies) +
                  " bodies)");
  }
  if (person_lost) {
    if (longest_gap_a_s > 0.0 && frames_a_absent > 0) {
      out.push_back("person A was not tracked for " + seconds_text(longest_gap_a_s) + " (" +
                    std::to_string(frames_a_absent) + " frames in all)");
    }
    if (longest_gap_b_s > 0.0 && frames_b_absent > 0) {
      out.push_back("person B was not tracked for " + seconds_text(longest_gap_b_s) + " (" +
                    std::to_string(frames_b_absent) + " frames in all)");
    }
  }
  return out;
}

PairAssigner::PairAssigner(const Layout& layout, PairAssignmentOptions options)
    : layout_(layout), options_(options) {}

void PairAssigner::restart_take() {
  report_ = PairReport{};
  take_started_ = false;
  next_index_ = 0;
}

double PairAssigner::unseen_s(const Track& track, long long now_us) const {
  const long long since = track.seen ? track.last_seen_us : take_start_us_;
  return static_cast<double>(now_us - since) * 1e-6;
}

void PairAssigner::match_by_continuity(const std::vector<Candidate>& candidates, long long now_us,
                                       int (&chosen)[2]) const {
  const int n = static_cast<int>(candidates.size());
  bool eligible[2];
  float reach[2];
  for (int p = 0; p < 2; ++p) {
    const double gap = unseen_s(tracks_[p], now_us);
    eligible[p] = tracks_[p].seen && gap <= options_.lost_after_s;
    reach[p] = options_.reach_m + options_.speed_m_per_s * static_cast<float>(std::max(0.0, gap));
  }
  auto cost = [&](int p, int c, float& out) {
    if (c < 0) return true;
    if (!eligible[p]) return false;
    const float d = (candidates[c].centre - tracks_[p].last).norm();
    if (d > reach[p]) return false;
    out += d - (candidates[c].id == tracks_[p].body_id ? kSameIdBonusM : 0.0f);
    return true;
  };
  int best_matches = -1;
  float best_cost = std::numeric_limits<float>::infinity();
  for (int a = -1; a < n; ++a) {
    for (int b = -1; b < n; ++b) {
      if (a >= 0 && a == b) continue;
      float total = 0.0f;
      if (!cost(0, a, total) || !cost(1, b, total)) continue;
      const int matches = (a >= 0) + (b >= 0);
      if (matches > best_matches || (matches == best_matches && total < best_cost)) {
        best_matches = matches;
        best_cost = total;
        chosen[0] = a;
        chosen[1] = b;
      }
    }
  }
}

void PairAssigner::match_by_side(const std::vector<Candidate>& candidates, long long now_us,
                                 int (&chosen)[2]) const {
  bool needs_side[2];
  for (int p = 0; p < 2; ++p) {
    needs_side[p] =
        chosen[p] < 0 && (!tracks_[p].seen || unseen_s(tracks_[p], now_us) > options_.lost_after_s);
  }
  std::vector<int> free;
  for (int c = 0; c < static_cast<int>(candidates.size()); ++c) {
    if (c != chosen[0] && c != chosen[1]) free.push_back(c);
  }
  if (free.empty()) return;
  // The two people stand next to each other in front of the sensor; a passer-by is further out.
  std::sort(free.begin(), free.end(), [&](int l, int r) {
    return std::abs(candidates[l].centre.x()) < std::abs(candidates[r].centre.x());
  });
  const float side_a = static_cast<float>(options_.a_side);
  if (needs_side[0] && needs_side[1]) {
    if (free.size() >= 2) {
      int first = free[0], second = free[1];
      if (side_a * candidates[first].centre.x() < side_a * candidates[second].centre.x()) {
        std::swap(first, second);
      }
      chosen[0] = first;
      chosen[1] = second;
    } else {
      chosen[side_a * candidates[free[0]].centre.x() >= 0.0f ? 0 : 1] = free[0];
    }
    return;
  }
  for (int p = 0; p < 2; ++p) {
    if (!needs_side[p]) continue;
    const int q = 1 - p;
    float reference = 0.0f;
    if (chosen[q] >= 0) {
      reference = candidates[chosen[q]].centre.x();
    } else if (tracks_[q].seen) {
      reference = tracks_[q].last.x();
    }
    const float side = p == 0 ? side_a : -side_a;
    int best = -1;
    float best_distance = std::numeric_limits<float>::infinity();
    for (int c : free) {
      const float offset = side * (candidates[c].centre.x() - reference);
      if (offset > 0.0f && offset < best_distance) {
        best = c;
        best_distance = offset;
      }
    }
    chosen[p] = best;
  }
}

void PairAssigner::update_track(int person, const Candidate* candidate, long long now_us) {
  Track& track = tracks_[person];
  int& absent = person == 0 ? report_.frames_a_absent : report_.frames_b_absent;
  double& longest = person == 0 ? report_.longest_gap_a_s : report_.longest_gap_b_s;
  if (candidate == nullptr) {
    ++absent;
    const long long since =
        track.seen ? std::max(track.last_seen_us, take_start_us_) : take_start_us_;
    longest = std::max(longest, static_cast<double>(now_us - since) * 1e-6);
    if (longest > options_.lost_after_s) report_.person_lost = true;
    return;
  }
  if (track.seen && track.body_id != candidate->id) ++report_.id_changes;
  track.seen = true;
  track.last = candidate->centre;
  track.last_seen_us = now_us;
  track.body_id = candidate->id;
}

PairedFrame PairAssigner::assign(const BodyFrame& frame) {
  const long long now_us = frame.device_time_us;
  if (!take_started_) {
    take_started_ = true;
    take_start_us_ = now_us;
  }
  std::vector<Candidate> candidates;
  for (int i = 0; i < static_cast<int>(frame.bodies.size()); ++i) {
    const auto& body = frame.bodies[i];
    if (body.pose.joint_count() != layout_.joint_count()) {
      // The tracker broke its promise of poses in its own layout: the device's failure.
      throw EnvironmentFailed(ErrorKind::Device, "body " + std::to_string(body.id) + " has " +
                                                     std::to_string(body.pose.joint_count()) +
                                                     " joints; layout " + layout_.name + " has " +
                                                     std::to_string(layout_.joint_count()));
    }
    if (auto centre = body_centre(body.pose)) candidates.push_back({i, body.id, *centre});
  }

  int chosen[2] = {-1, -1};
  match_by_continuity(candidates, now_us, chosen);
  match_by_side(candidates, now_us, chosen);

  PairedFrame out;
  out.frame.index = next_index_++;
  out.frame.time_s = static_cast<double>(now_us - take_start_us_) * 1e-6;
  out.frame.host_time_us = frame.host_time_us;
  out.frame.a = Pose(layout_.joint_count());
  out.frame.b = Pose(layout_.joint_count());
  for (int p = 0; p < 2; ++p) {
    const Candidate* c = chosen[p] >= 0 ? &candidates[chosen[p]] : nullptr;
    update_track(p, c, now_us);
    if (c == nullptr) continue;
    (p == 0 ? out.frame.a : out.frame.b) = frame.bodies[c->body].pose;
    (p == 0 ? out.body_a : out.body_b) = c->id;
  }
  for (int c = 0; c < static_cast<int>(candidates.size()); ++c) {
    if (c != chosen[0] && c != chosen[1]) out.extra_bodies.push_back(candidates[c].id);
  }

  ++report_.frames;
  const int bodies = static_cast<int>(candidates.size());
  report_.max_bodies = std::max(report_.max_bodies, bodies);
  if (bodies > 2) {
    ++report_.frames_with_extra_bodies;
    report_.third_body = true;
  }
  return out;
}

}  // namespace pairlab
