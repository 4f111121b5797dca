#include "tracker/depth_tracker.h"

#include <algorithm>
#include <stdexcept>

#include "dataset/errors.h"
#include "dataset/layout.h"
#include "sim/body.h"
#include "tracker/arms_at_rest.h"
#include "tracker/hand_reach.h"
#include "tracker/hands_apart.h"
#include "tracker/joints.h"
#include "tracker/kinematics.h"
#include "tracker/legs.h"
#include "tracker/limb_depth.h"
#include "tracker/misplaced_hands.h"
#include "tracker/persons.h"
#include "tracker/sides.h"
#include "tracker/tracker_file.h"
#include "tracker/trunk_depth.h"

namespace pairlab::tracker {

CameraModel camera_of(const DepthImage& depth) {
  CameraModel k = CameraModel::kinect_v2(depth.width, depth.height);
  if (depth.fx > 0.0 && depth.fy > 0.0) {
    k.fx = depth.fx;
    k.fy = depth.fy;
  }
  return k;
}

// What carries over from frame to frame: the floor, and per person its id, where it stood and
// its skeleton's clean-up (bone lengths, the last joints).
class TrackingState {
 public:
  struct Track {
    int id = 0;
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    int missed = 0;
    Skeleton skeleton;
    HandReach reach;
    TrunkDepth trunk;
    ArmsAtRest rest;
    Pose last_pose;
  };
  std::optional<Plane> floor;
  std::vector<Track> tracks;
  int next_id = 1;
};

namespace {

// A person who stepped more than this between two frames (33 ms) is someone else.
constexpr float kSamePersonM = 0.6f;
// A person unseen for this many frames is forgotten; back later, they get a new id.
constexpr int kForgetAfter = 30;

// The hands the depth showed of every other person in view, as last tracked.
std::vector<Eigen::Vector3f> partner_hands(const TrackingState& state, int id) {
  std::vector<Eigen::Vector3f> hands;
  for (const auto& other : state.tracks) {
    if (other.id == id || other.missed > 1 || other.last_pose.joint_count() < sim::kJoints)
      continue;
    for (int h : {sim::kHandLeft, sim::kHandRight})
      if (other.last_pose.state[static_cast<std::size_t>(h)] == JointState::Tracked)
        hands.push_back(other.last_pose.position.col(h));
  }
  return hands;
}

}  // namespace

DepthTracker DepthTracker::load(const std::filesystem::path& tracker_file) {
  TrackerFile file = read_tracker_file(tracker_file);
  return DepthTracker(std::make_shared<const Forest>(std::move(file.forest)),
                      "PairLab tracker " + std::to_string(kTrackerFormat) + " (sha256 " +
                          file.sha256.substr(0, 8) + ")");
}

DepthTracker::DepthTracker(std::shared_ptr<const Forest> forest, std::string description)
    : forest_(std::move(forest)),
      description_(std::move(description)),
      state_(std::make_unique<TrackingState>()) {}

DepthTracker::DepthTracker(DepthTracker&&) noexcept = default;
DepthTracker& DepthTracker::operator=(DepthTracker&&) noexcept = default;
DepthTracker::~DepthTracker() = default;

void DepthTracker::reset() {
  state_ = std::make_unique<TrackingState>();
}

std::string DepthTracker::description() const {
  return description_;
}

std::vector<TrackedBody> DepthTracker::track(const DepthImage& depth, const CameraModel& camera) {
  if (depth.width != camera.width || depth.height != camera.height ||
      depth.mm.size() != static_cast<std::size_t>(depth.width) * depth.height)
    throw InternalError("a depth image of " + std::to_string(depth.width) + "x" +
                        std::to_string(depth.height) + " for a camera of " +
                        std::to_string(camera.width) + "x" + std::to_string(camera.height));
  TrackingState& state = *state_;
  std::vector<LastPerson> previous;
  for (const auto& t : state.tracks)
    if (t.missed == 0) previous.push_back({t.centre, t.last_pose});
  Persons persons = find_persons(depth, camera, previous, state.floor);
  state.floor = persons.floor;

  // Ids by nearest centre, nearest pairs first.
  const std::size_t n = std::min<std::size_t>(persons.found.size(), 250);
  std::vector<int> track_of(n, -1);
  std::vector<bool> taken(state.tracks.size(), false);
  struct Pair {
    float distance;
    std::size_t person, track;
  };
  std::vector<Pair> pairs;
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t t = 0; t < state.tracks.size(); ++t)
      pairs.push_back({(persons.found[p].centre - state.tracks[t].centre).norm(), p, t});
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& x, const Pair& y) { return x.distance < y.distance; });
  for (const Pair& pair : pairs) {
    if (pair.distance > kSamePersonM * static_cast<float>(1 + state.tracks[pair.track].missed))
      break;
    if (track_of[pair.person] >= 0 || taken[pair.track]) continue;
    track_of[pair.person] = static_cast<int>(pair.track);
    taken[pair.track] = true;
  }
  for (auto& t : state.tracks) ++t.missed;
  for (std::size_t p = 0; p < n; ++p) {
    if (track_of[p] < 0) {
      track_of[p] = static_cast<int>(state.tracks.size());
      TrackingState::Track track;
      track.id = state.next_id++;
      state.tracks.push_back(std::move(track));
    }
    auto& t = state.tracks[static_cast<std::size_t>(track_of[p])];
    t.centre = persons.found[p].centre;
    t.missed = 0;
  }

  std::vector<TrackedBody> bodies;
  for (std::size_t p = 0; p < n; ++p) {
    PersonView view{depth.mm.data(),
                    persons.owner.data(),
                    depth.width,
                    depth.height,
                    camera.fx,
                    camera.fy,
                    static_cast<std::uint8_t>(1 + p)};
    std::vector<JointGuess> guesses = vote_joints(*forest_, view, camera);
    check_shown(guesses, view, camera);
    place_joints_inside_limbs(guesses, view, camera);
    if (state.floor) fit_legs_to_stature(guesses, *state.floor);
    std::optional<Eigen::Vector3f> partner;
    for (std::size_t q = 0; q < n; ++q) {
      const auto& other = persons.found[q].centre;
      if (q != p && (!partner || (other - persons.found[p].centre).norm() <
                                     (*partner - persons.found[p].centre).norm()))
        partner = other;
    }
    const Eigen::Vector3f up = state.floor ? state.floor->normal : Eigen::Vector3f::UnitY();
    const Eigen::Vector3f facing = facing_of(guesses, persons.found[p].centre, partner, up);
    to_own_sides(guesses, persons.found[p].centre, facing, up);
    auto& t = state.tracks[static_cast<std::size_t>(track_of[p])];
    t.trunk.place(guesses, facing, up);
    report_far_shoulder_in_front_unseen(guesses, facing, up);
    bodies.push_back(t.skeleton.update(guesses));
    t.last_pose = bodies.back().pose;
    report_unseen_arm_joints_not_tracked(bodies.back());
    t.reach.put_out(bodies.back());
    put_misplaced_hands_right(bodies.back(), view, camera, t.reach.trunk_m());
    t.reach.put_out_under_hidden_shoulders(bodies.back());
    t.rest.place_unseen(bodies.back(), facing, up, t.reach.trunk_m(), partner_hands(state, t.id));
    bodies.back().id = t.id;
  }
  keep_hands_apart(bodies);
  state.tracks.erase(std::remove_if(state.tracks.begin(), state.tracks.end(),
                                    [](const auto& t) { return t.missed > kForgetAfter; }),
                     state.tracks.end());
  std::sort(bodies.begin(), bodies.end(),
            [](const TrackedBody& a, const TrackedBody& b) { return a.id < b.id; });
  return bodies;
}

}  // namespace pairlab::tracker
