#include "tracker/evaluation.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <stdexcept>

#include "dataset/errors.h"
#include "sim/body.h"
#include "sim/body_model.h"
#include "sim/depth_render.h"
#include "sim/performer.h"
#include "sim/random.h"
#include "tracker/training_scene.h"

namespace pairlab::tracker {
sim::TakeScenario evaluation_scenario(std::uint64_t seed, int take) {
  sim::Rng rng(sim::derive_seed(seed, "tracker evaluation take " + std::to_string(take)));
  sim::TakeScenario scenario;
  scenario.seed = static_cast<std::uint64_t>(rng.integer(1, 1 << 30));
  auto handedness = [&] { return rng.chance(0.1) ? Handedness::Left : Handedness::Right; };
  scenario.a = sim::make_body(rng.uniform(1.52, 1.92), handedness(), scenario.seed + 11);
  scenario.b = sim::make_body(rng.uniform(1.52, 1.92), handedness(), scenario.seed + 12);
  scenario.hands = HandCombination::all()[static_cast<std::size_t>(rng.integer(0, 4))];
  scenario.height = static_cast<Height>(rng.integer(0, 2));
  scenario.sensor_height_m = rng.uniform(0.8, 1.2);
  sim::Placement placement;
  placement.centre_x_m = rng.uniform(-0.3, 0.3);
  placement.distance_m = rng.uniform(2.5, 3.5);
  placement.separation_m = rng.uniform(0.85, 1.15);
  placement.heading_error_rad = {rng.normal(0.0, 0.1), rng.normal(0.0, 0.1)};
  scenario.placement = placement;
  scenario.sensor_distance_m = placement.distance_m;
  return scenario;
}

namespace {

std::vector<int> contact_hands(const Hand hand) {
  switch (hand) {
    case Hand::Left:
      return {sim::kHandLeft};
    case Hand::Right:
      return {sim::kHandRight};
    case Hand::Both:
      return {sim::kHandLeft, sim::kHandRight};
  }
  return {};
}

// This thread's CPU time: frames per second on one core, whatever else the machine runs.
double thread_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

Eigen::Vector3f centre(const Pose& pose) {
  return pose.position.col(sim::kSpineMid);
}

}  // namespace

std::vector<std::string> body_models() {
  return {"capsules"};
}

std::string Evaluation::line() const {
  char text[200];
  std::snprintf(text, sizeof text,
                "mean joint error %.1f cm, hands at contact %.1f cm, persons assigned %.1f %%, "
                "%.0f fps",
                mean_joint_error_m * 100, hands_at_contact_m * 100, persons_assigned * 100, fps);
  return text;
}

Evaluation evaluate(DepthTracker& tracker, const EvaluationOptions& o,
                    const std::function<void(const std::string&)>& progress) {
  const std::optional<sim::BodyModel> model = sim::body_model_from_name(o.body_model);
  if (!model) throw RefusedInput("unknown body model " + o.body_model);
  if (o.takes < 1 || o.takes > 1000) throw RefusedInput("--takes must be 1 to 1000");
  double joint_error = 0, hand_error = 0;
  long joints_tracked = 0, joints_reported = 0, hands = 0, assigned = 0;
  double seconds = 0;
  Evaluation out;
  std::vector<double> per_error(25, 0.0), per_tracked(25, 0.0), per_seen(25, 0.0),
      per_depth(25, 0.0);
  for (int t = 0; t < o.takes; ++t) {
    const sim::TakeScenario scenario = evaluation_scenario(o.seed, t);
    const sim::SimulatedTake take = sim::simulate_take(scenario);
    const CameraModel camera = CameraModel::kinect_v2(512, 424);
    const sim::DepthIntrinsics k;
    sim::DepthScene scene;
    scene.sensor_height_m = scenario.sensor_height_m;
    tracker.reset();
    std::map<int, int> person_of_id;  // tracker id -> 0 (A) or 1 (B), fixed at first sight
    for (std::size_t f = 0; f < take.truth.size(); f += static_cast<std::size_t>(o.frame_step)) {
      const Frame& truth = take.truth[f];
      DepthImage depth;
      depth.width = k.width;
      depth.height = k.height;
      // Each person keeps the clothes of their seed through the take.
      sim::render_bodies(*model, k, scene,
                         {{&truth.a, scenario.a.seed + 101}, {&truth.b, scenario.b.seed + 102}},
                         depth.mm);
      add_depth_noise(depth, sim::derive_seed(scenario.seed, "frame " + std::to_string(f)));
      const double start = thread_seconds();
      const std::vector<TrackedBody> bodies = tracker.track(depth, camera);
      seconds += thread_seconds() - start;
      ++out.frames;
      const Pose* persons[2] = {&truth.a, &truth.b};
      // Each body is the truth person nearest to its centre; the frame is assigned when both
      // persons have a body and each body is the person its id was first seen as.
      bool both = bodies.size() == 2;
      int seen[2] = {0, 0};
      for (const TrackedBody& body : bodies) {
        const auto c = body_centre(body.pose);
        if (!c) {
          both = false;
          continue;
        }
        const int p =
            (*c - centre(*persons[0])).norm() <= (*c - centre(*persons[1])).norm() ? 0 : 1;
        ++seen[p];
        const auto [it, inserted] = person_of_id.emplace(body.id, p);
        if (it->second != p) both = false;
        (void)inserted;
        const bool at_contact = static_cast<int>(f) == take.contact_frame;
        for (int j = 0; j < body.pose.joint_count(); ++j) {
          ++joints_reported;
          const auto ju = static_cast<std::size_t>(j);
          per_seen[ju] += 1;
          if (body.pose.state[ju] != JointState::Tracked) continue;
          ++joints_tracked;
          const double e = (body.pose.position.col(j) - persons[p]->position.col(j)).norm();
          joint_error += e;
          per_error[ju] += e;
          per_depth[ju] += body.pose.position(2, j) - persons[p]->position(2, j);
          per_tracked[ju] += 1;
        }
        if (at_contact) {
          for (int j : contact_hands(p == 0 ? take.hands.a : take.hands.b)) {
            if (!body.pose.known(j)) continue;
            hand_error += (body.pose.position.col(j) - persons[p]->position.col(j)).norm();
            ++hands;
          }
        }
      }
      if (both && seen[0] == 1 && seen[1] == 1) ++assigned;
    }
    if (progress)
      progress("take " + std::to_string(t + 1) + " of " + std::to_string(o.takes) + ": " +
               std::to_string(take.truth.size()) + " frames");
  }
  out.mean_joint_error_m = joints_tracked ? joint_error / static_cast<double>(joints_tracked) : NAN;
  out.hands_at_contact_m = hands ? hand_error / static_cast<double>(hands) : NAN;
  out.persons_assigned = out.frames ? static_cast<double>(assigned) / out.frames : 0;
  out.fps = seconds > 0 ? out.frames / seconds : 0;
  out.tracked_share =
      joints_reported ? static_cast<double>(joints_tracked) / static_cast<double>(joints_reported)
                      : 0;
  for (std::size_t j = 0; j < 25; ++j) {
    out.joint_error_m.push_back(per_tracked[j] > 0 ? per_error[j] / per_tracked[j] : NAN);
    out.joint_tracked.push_back(per_seen[j] > 0 ? per_tracked[j] / per_seen[j] : 0);
    out.joint_depth_bias_m.push_back(per_tracked[j] > 0 ? per_depth[j] / per_tracked[j] : NAN);
  }
  return out;
}

}  // namespace pairlab::tracker
