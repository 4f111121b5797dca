#include "sim/choreography.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/random.h"

namespace pairlab::sim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Meeting points are kept within this fraction of full arm extension so the fists really meet.
constexpr double kComfortableReach = 0.92;

Sway make_sway(Rng& rng) {
  Sway s;
  // Quiet stance sways ~0.2-0.35 deg (0.5-1 cm at the shoulders) in pitch at 0.1-0.5 Hz, less in
  // roll, plus a faster ripple.
  const double pitch = rng.uniform(0.003, 0.006);
  const double roll = pitch * rng.uniform(0.4, 0.7);
  for (int k = 0; k < 2; ++k) {
    const double share = k == 0 ? 0.8 : 0.3;
    s.pitch_amplitude[k] = pitch * share;
    s.roll_amplitude[k] = roll * share;
    s.pitch_hz[k] = k == 0 ? rng.uniform(0.12, 0.45) : rng.uniform(0.6, 1.3);
    s.roll_hz[k] = k == 0 ? rng.uniform(0.12, 0.45) : rng.uniform(0.6, 1.3);
    s.pitch_phase[k] = rng.uniform(0.0, kTwoPi);
    s.roll_phase[k] = rng.uniform(0.0, kTwoPi);
  }
  return s;
}

// 0 before `start`, rises to 1 at `peak`, holds until `release`, falls to 0 at `end`.
double ramp(double t, double start, double peak, double release, double end) {
  if (t <= peak) return minimum_jerk((t - start) / std::max(1e-6, peak - start));
  if (t <= release) return 1.0;
  return 1.0 - minimum_jerk((t - release) / std::max(1e-6, end - release));
}

// Posture without the hands: what the rest of the body does at time t.
Posture body_posture(const PersonPlan& p, double t) {
  const double lambda = ramp(t, p.body_start_s, p.body_peak_s, p.body_release_s, p.body_end_s);
  Posture posture;
  posture.origin = p.origin + p.step * lambda;
  posture.forward = p.forward;
  const double clock = t + p.clock_offset_s;
  posture.sway_pitch = p.sway.pitch(clock);
  posture.sway_roll = p.sway.roll(clock);
  posture.lean = p.lean * lambda;
  posture.twist = p.twist * lambda;
  for (int s = 0; s < 2; ++s) {
    posture.swivel[s] = p.swivel_rest[s] + (p.swivel_reach[s] - p.swivel_rest[s]) * lambda;
  }
  return posture;
}

Eigen::Vector3d hand_at(const ArmMove& arm, const Eigen::Vector3d& rest, double t) {
  if (!arm.active || t <= arm.start_s || t >= arm.return_end_s) return rest;
  if (t < arm.arrive_s) {
    const double u = (t - arm.start_s) / (arm.arrive_s - arm.start_s);
    const double sigma = minimum_jerk(u * arm.truncation) / minimum_jerk(arm.truncation);
    return (1.0 - sigma) * rest + sigma * arm.contact + 4.0 * sigma * (1.0 - sigma) * arm.bulge;
  }
  if (t <= arm.contact_s) return arm.contact;
  if (t < arm.recoil_end_s) {
    const double u = (t - arm.contact_s) / (arm.recoil_end_s - arm.contact_s);
    return arm.contact + minimum_jerk(u) * (arm.recoil - arm.contact);
  }
  const double u = (t - arm.recoil_end_s) / (arm.return_end_s - arm.recoil_end_s);
  const double sigma = minimum_jerk(u);
  return (1.0 - sigma) * arm.recoil + sigma * rest + 2.0 * sigma * (1.0 - sigma) * arm.bulge;
}

double height_above_floor(Height height, const Body& a, const Body& b, Rng& rng) {
  const double mean = 0.5 * (a.height_m + b.height_m);
  switch (height) {
    case Height::High:
      return mean * 0.915 + rng.bounded_normal(0.0, 0.025);  // about head level
    case Height::Middle:
      return mean * 0.725 + rng.bounded_normal(0.0, 0.025);  // chest
    case Height::Low:
      return mean * 0.565 + rng.bounded_normal(0.0, 0.02);  // waist
  }
  return mean * 0.725;
}

}  // namespace

double minimum_jerk(double u) {
  if (u <= 0.0) return 0.0;
  if (u >= 1.0) return 1.0;
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

double Sway::pitch(double t) const {
  double v = 0;
  for (int k = 0; k < 2; ++k)
    v += pitch_amplitude[k] * std::sin(kTwoPi * pitch_hz[k] * t + pitch_phase[k]);
  return v;
}

double Sway::roll(double t) const {
  double v = 0;
  for (int k = 0; k < 2; ++k)
    v += roll_amplitude[k] * std::sin(kTwoPi * roll_hz[k] * t + roll_phase[k]);
  return v;
}

Posture posture_at(const PersonPlan& p, double t) {
  Posture posture = body_posture(p, t);
  for (int s = 0; s < 2; ++s) {
    const Eigen::Vector3d rest = hanging_hand(p.body, posture, static_cast<Side>(s));
    posture.hand[s] = hand_at(p.arms[s], rest, t);
  }
  return posture;
}

TakePlan plan_take(const TakeScenario& sc) {
  Rng rng(derive_seed(sc.seed, "choreography"));
  TakePlan plan;
  const double fps = sc.fps;
  const Hand hand_of[2] = {sc.hands.a, sc.hands.b};
  const bool both = sc.hands.a == Hand::Both;

  // ---- where they stand
  Placement place;
  place.distance_m = sc.sensor_distance_m;
  if (sc.placement) {
    place = *sc.placement;
  } else {
    place.centre_x_m = rng.bounded_normal(0.0, 0.04);
    place.distance_m = sc.sensor_distance_m + rng.bounded_normal(0.0, 0.04);
    place.separation_m = rng.uniform(0.9, 1.1);
    place.heading_error_rad = {rng.bounded_normal(0.0, 0.035), rng.bounded_normal(0.0, 0.035)};
  }
  const double floor_y = -sc.sensor_height_m;
  const Eigen::Vector3d centre(place.centre_x_m, floor_y, place.distance_m);
  // A stands at +x (the plan's convention) unless the realistic sensor's study lets the cell
  // put A on either side (its own draw, so the ideal study's takes are unchanged).
  Rng side_rng(derive_seed(sc.seed, "side"));
  const bool a_at_minus_x = sc.noise.enabled && sc.noise.either_side && side_rng.chance(0.5);
  const Eigen::Vector3d axis_ab =
      a_at_minus_x ? Eigen::Vector3d::UnitX() : Eigen::Vector3d(-Eigen::Vector3d::UnitX());
  for (int who = 0; who < 2; ++who) {
    PersonPlan& p = plan.people[who];
    p.body = who == 0 ? sc.a : sc.b;
    const Eigen::Vector3d toward = who == 0 ? axis_ab : Eigen::Vector3d(-axis_ab);
    p.origin = centre - toward * (place.separation_m / 2.0);
    const double e = place.heading_error_rad[who];
    p.forward = Eigen::Vector3d(toward.x() * std::cos(e) - toward.z() * std::sin(e), 0.0,
                                toward.x() * std::sin(e) + toward.z() * std::cos(e));
    p.clock_offset_s = sc.clock_offset_s;
    Rng sway_rng(sc.sway_from_body ? derive_seed(p.body.seed, "sway")
                                   : derive_seed(sc.seed, who == 0 ? "sway:a" : "sway:b"));
    p.sway = make_sway(sway_rng);
  }

  // ---- who leads, and when
  plan.leader = sc.leader >= 0 ? sc.leader : (rng.chance(0.5) ? 0 : 1);
  const int lead = plan.leader;
  plan.reaction_delay_s = std::clamp(rng.normal(0.22, 0.04), 0.15, 0.30);
  const double idle_before = rng.uniform(0.8, 1.3);
  // A non-dominant hand moves a little slower (Fitts-type handedness effect).
  auto slowness = [&](int who) {
    const Body& body = plan.people[who].body;
    if (hand_of[who] == Hand::Both) return 1.04;
    const Side side = hand_of[who] == Hand::Left ? Side::Left : Side::Right;
    return side == body.dominant_side() ? 1.0 : 1.08;
  };
  const ChoreographyStyle& style = sc.style;
  const double lead_duration = rng.uniform(0.7, 1.0) * slowness(lead) / style.speed;
  const double wait = rng.uniform(0.0, 0.10);
  const double lead_start = idle_before;
  const double lead_arrive = lead_start + lead_duration;
  // Contact on a frame: the truth then has the fists at their closest exactly at that frame.
  plan.contact_s = std::ceil((lead_arrive + wait) * fps - 1e-9) / fps;
  const double follow_start = lead_start + plan.reaction_delay_s;

  // ---- posture at contact: lean, twist and step toward the partner
  // Reaching down to waist level bends the trunk further.
  const double height_lean = sc.height == Height::Low ? 0.07 : 0.0;
  for (int who = 0; who < 2; ++who) {
    PersonPlan& p = plan.people[who];
    p.lean = (who == lead ? rng.uniform(0.06, 0.13) : rng.uniform(0.05, 0.10)) + height_lean;
    const double twist = rng.uniform(0.08, 0.20);
    p.twist = hand_of[who] == Hand::Both ? 0.0 : (hand_of[who] == Hand::Right ? twist : -twist);
    p.step = p.forward * rng.uniform(0.0, 0.04);
    // How a person holds the elbows at rest is a habit of the person, not of the take.
    Rng habit(derive_seed(p.body.seed, "habit"));
    for (int s = 0; s < 2; ++s) {
      p.swivel_rest[s] = habit.uniform(0.0, 0.15);
      p.swivel_reach[s] = rng.uniform(0.05, 0.35) + (sc.height == Height::High ? 0.15 : 0.0);
    }
    p.body_peak_s = plan.contact_s;
  }

  // Contact pairs: (A's side, B's side).
  std::vector<std::pair<Side, Side>> pairs;
  if (both) {
    pairs = {{Side::Right, Side::Left}, {Side::Left, Side::Right}};
  } else {
    auto side = [](Hand h) { return h == Hand::Left ? Side::Left : Side::Right; };
    pairs = {{side(sc.hands.a), side(sc.hands.b)}};
  }
  const double meet_y = floor_y + height_above_floor(sc.height, sc.a, sc.b, rng);
  const double reach_share = std::clamp(
      sc.a.arm_reach_m() / (sc.a.arm_reach_m() + sc.b.arm_reach_m()) + rng.bounded_normal(0, 0.03),
      0.3, 0.7);
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ();  // horizontal, perpendicular to A->B
  std::vector<double> pair_y, pair_lateral_noise, gaps;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    pair_y.push_back(meet_y + (k == 0 ? 0.0 : rng.bounded_normal(0.0, 0.012)));
    pair_lateral_noise.push_back(rng.bounded_normal(0.0, 0.015));
    gaps.push_back(rng.uniform(0.015, 0.035));
  }
  std::vector<std::array<Eigen::Vector3d, 2>> contacts(pairs.size());
  for (int iteration = 0; iteration < 6; ++iteration) {
    std::array<Posture, 2> at_contact;
    for (int who = 0; who < 2; ++who)
      at_contact[who] = body_posture(plan.people[who], plan.contact_s);
    std::array<double, 2> deficit = {0.0, 0.0};
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const Eigen::Vector3d sa = shoulder_position(sc.a, at_contact[0], pairs[k].first);
      const Eigen::Vector3d sb = shoulder_position(sc.b, at_contact[1], pairs[k].second);
      const double along = sa.dot(axis_ab) + (sb - sa).dot(axis_ab) * reach_share;
      // Two-handed bumps meet a little inside the shoulders' lines.
      const double lateral_a = sa.dot(across), lateral_b = sb.dot(across);
      double lateral = 0.5 * (lateral_a + lateral_b);
      if (both) lateral = lateral * 0.85 + 0.15 * place.distance_m;
      lateral += pair_lateral_noise[k];
      const Eigen::Vector3d meet =
          axis_ab * along + across * lateral + Eigen::Vector3d::UnitY() * pair_y[k];
      contacts[k][0] = meet - axis_ab * (gaps[k] / 2.0);
      contacts[k][1] = meet + axis_ab * (gaps[k] / 2.0);
      const Eigen::Vector3d shoulders[2] = {sa, sb};
      for (int who = 0; who < 2; ++who) {
        const double reach = plan.people[who].body.arm_reach_m() * kComfortableReach;
        deficit[who] = std::max(deficit[who], (contacts[k][who] - shoulders[who]).norm() - reach);
      }
    }
    if (deficit[0] <= 1e-4 && deficit[1] <= 1e-4) break;
    for (int who = 0; who < 2; ++who) {
      if (deficit[who] > 0)
        plan.people[who].step += plan.people[who].forward * (deficit[who] * 1.2);
    }
  }

  // ---- the arms
  double last_end = 0.0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    for (int who = 0; who < 2; ++who) {
      PersonPlan& p = plan.people[who];
      const Side side = who == 0 ? pairs[k].first : pairs[k].second;
      ArmMove& arm = p.arms[static_cast<int>(side)];
      arm.active = true;
      // The second arm of a two-handed bump sets off a few milliseconds after the first.
      const double lag = k == 0 ? 0.0 : rng.uniform(0.0, 0.03);
      arm.contact_s = plan.contact_s;
      arm.contact = contacts[k][who];
      if (who == lead) {
        arm.start_s = lead_start + lag;
        arm.arrive_s = std::min(lead_arrive, plan.contact_s);
        arm.truncation = 1.0;
      } else {
        arm.start_s = follow_start + lag;
        arm.arrive_s = plan.contact_s;
        arm.truncation = rng.uniform(0.8, 0.92);  // the follower strikes into the held fist
      }
      const double hold = rng.uniform(0.10, 0.22) * style.hold_scale;
      const Eigen::Vector3d toward = who == 0 ? axis_ab : Eigen::Vector3d(-axis_ab);
      arm.recoil_end_s = plan.contact_s + hold;
      arm.recoil = arm.contact - toward * rng.uniform(0.008, 0.025);
      // Fists that keep contact and rise: both move up together instead of bouncing apart.
      if (style.rise_after_contact_m > 0.0)
        arm.recoil = arm.contact + Eigen::Vector3d::UnitY() * style.rise_after_contact_m;
      arm.return_end_s = arm.recoil_end_s + rng.uniform(0.65, 1.0) / style.speed;
      // Paths curve a little outward-downward: the elbow leads the hand (the default approach).
      const Eigen::Vector3d outward = (side == Side::Left ? 1.0 : -1.0) * left_of(p.forward);
      Eigen::Vector3d curve = (outward * 0.7 - Eigen::Vector3d::UnitY() * 0.3).normalized();
      double size = rng.uniform(0.01, 0.05) * style.bulge_scale;
      if (style.approach == Approach::Above) {
        curve = (Eigen::Vector3d::UnitY() * 0.9 + outward * 0.1).normalized();
        size += 0.08 * style.bulge_scale;
      } else if (style.approach == Approach::Below) {
        curve = (-Eigen::Vector3d::UnitY() * 0.9 + outward * 0.1).normalized();
        size += 0.06 * style.bulge_scale;
      }
      arm.bulge = curve * size;
      last_end = std::max(last_end, arm.return_end_s);
    }
  }
  for (int who = 0; who < 2; ++who) {
    PersonPlan& p = plan.people[who];
    double start = 1e9, release = 0.0, end = 0.0;
    for (const ArmMove& arm : p.arms) {
      if (!arm.active) continue;
      start = std::min(start, arm.start_s);
      release = std::max(release, arm.recoil_end_s);
      end = std::max(end, arm.return_end_s);
    }
    p.body_start_s = std::max(0.0, start - 0.05);
    p.body_release_s = release;
    p.body_end_s = end;
  }
  const double idle_after = rng.uniform(0.8, 1.2);
  plan.frame_count = static_cast<int>(std::ceil((last_end + idle_after) * fps)) + 1;
  return plan;
}

}  // namespace pairlab::sim
