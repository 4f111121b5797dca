// A stand-in for libNiTE2.so: exports the C functions PairLab's Nite2Tracker resolves, with
// the same signatures and structure layouts, and plays a fixed script of users. Like NiTE it
// refuses to create a user tracker when its data folder NiTE2/ (here: NiTE2/s.dat) is neither
// beside the library nor in the working directory.
//
// Script (OpenNI world coordinates, millimetres): user 1 stands at x = -400, user 2 at
// x = +400, both at z = 2500. Both are new in frame 0; a skeleton calibrates for one frame after
// niteStartSkeletonTracking, then is tracked. User 2 is lost at frame 40 and a new user 3
// appears at x = +450 in frame 55. After kFrames frames it signals once more and
// niteReadUserTrackerFrame fails, like a stream that ended. Joint j sits at (x + 10 j, 1000 - 50 j,
// 2500); RightHand has confidence 0.3, LeftFoot 0.05, every other joint 0.9.
#include <dlfcn.h>
#include <sys/stat.h>

#include <string>

#include "capture/nite2_tracker_abi.h"

namespace {

constexpr int kFrames = 90;
constexpr int kMaxUsers = 3;

struct ScriptedUser {
  NiteUserId id;
  float x_mm;
  int first_frame;
  int last_frame;  // the frame in which it is reported lost
  int tracking_requested_at = -1;
};

struct State {
  int initialised = 0;
  bool tracker = false;
  int next_frame = 0;
  int outstanding = 0;
  NiteUserTrackerCallbacks* callbacks = nullptr;
  void* cookie = nullptr;
  ScriptedUser users[kMaxUsers] = {
      {1, -400.0f, 0, 1000}, {2, 400.0f, 0, 40}, {3, 450.0f, 55, 1000}};
  NiteUserData data[kMaxUsers];
  NiteUserTrackerFrame frame;
};

State g;

bool file_exists(const std::string& path) {
  struct stat info;
  return stat(path.c_str(), &info) == 0;
}

std::string own_directory() {
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&own_directory), &info) == 0 || info.dli_fname == nullptr) {
    return ".";
  }
  std::string path = info.dli_fname;
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

float confidence_of(int joint) {
  if (joint == 7) return 0.3f;
  if (joint == 13) return 0.05f;
  return 0.9f;
}

void signal_ready() {
  if (g.callbacks != nullptr && g.callbacks->readyForNextFrame != nullptr &&
      g.next_frame <= kFrames) {
    g.callbacks->readyForNextFrame(g.cookie);
  }
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) NiteStatus niteInitialize() {
  ++g.initialised;
  return NITE_STATUS_OK;
}

__attribute__((visibility("default"))) void niteShutdown() {
  if (g.initialised > 0) --g.initialised;
}

__attribute__((visibility("default"))) NiteVersion niteGetVersion() {
  return {2, 2, 0, 99};
}

__attribute__((visibility("default"))) NiteStatus niteInitializeUserTracker(
    NiteUserTrackerHandle* handle) {
  if (g.initialised == 0) return NITE_STATUS_OUT_OF_FLOW;
  if (!file_exists(own_directory() + "/NiTE2/s.dat") && !file_exists("NiTE2/s.dat")) {
    return NITE_STATUS_ERROR;
  }
  g.tracker = true;
  g.next_frame = 0;
  for (auto& user : g.users) user.tracking_requested_at = -1;
  *handle = reinterpret_cast<NiteUserTrackerHandle>(&g);
  return NITE_STATUS_OK;
}

__attribute__((visibility("default"))) NiteStatus niteShutdownUserTracker(NiteUserTrackerHandle) {
  g.tracker = false;
  g.callbacks = nullptr;
  return NITE_STATUS_OK;
}

__attribute__((visibility("default"))) NiteStatus niteStartSkeletonTracking(NiteUserTrackerHandle,
                                                                            NiteUserId id) {
  for (auto& user : g.users) {
    if (user.id == id) {
      user.tracking_requested_at = g.next_frame - 1;
      return NITE_STATUS_OK;
    }
  }
  return NITE_STATUS_BAD_USER_ID;
}

__attribute__((visibility("default"))) NiteStatus niteRegisterUserTrackerCallbacks(
    NiteUserTrackerHandle, NiteUserTrackerCallbacks* callbacks, void* cookie) {
  g.callbacks = callbacks;
  g.cookie = cookie;
  signal_ready();
  return NITE_STATUS_OK;
}

__attribute__((visibility("default"))) void niteUnregisterUserTrackerCallbacks(
    NiteUserTrackerHandle, NiteUserTrackerCallbacks*) {
  g.callbacks = nullptr;
}

__attribute__((visibility("default"))) NiteStatus niteReadUserTrackerFrame(
    NiteUserTrackerHandle, NiteUserTrackerFrame** out) {
  if (!g.tracker || g.next_frame >= kFrames) return NITE_STATUS_ERROR;
  const int f = g.next_frame++;
  int count = 0;
  for (auto& user : g.users) {
    if (f < user.first_frame || f > user.last_frame) continue;
    NiteUserData& d = g.data[count++];
    d = NiteUserData{};
    d.id = user.id;
    d.centerOfMass = {user.x_mm, 500.0f, 2500.0f};
    d.state = NITE_USER_STATE_VISIBLE;
    if (f == user.first_frame) d.state |= NITE_USER_STATE_NEW;
    if (f == user.last_frame) d.state = NITE_USER_STATE_LOST;
    const int since = user.tracking_requested_at < 0 ? -1 : f - user.tracking_requested_at;
    d.skeleton.state = since < 1    ? NITE_SKELETON_NONE
                       : since == 1 ? NITE_SKELETON_CALIBRATING
                                    : NITE_SKELETON_TRACKED;
    for (int j = 0; j < PAIRLAB_NITE_JOINT_COUNT; ++j) {
      NiteSkeletonJoint& joint = d.skeleton.joints[j];
      joint.jointType = j;
      joint.position = {user.x_mm + 10.0f * static_cast<float>(j),
                        1000.0f - 50.0f * static_cast<float>(j), 2500.0f};
      joint.positionConfidence = confidence_of(j);
      joint.orientation = {0.0f, 0.0f, 0.0f, 1.0f};
      joint.orientationConfidence = 0.0f;
    }
  }
  g.frame = NiteUserTrackerFrame{};
  g.frame.userCount = count;
  g.frame.pUser = g.data;
  g.frame.timestamp = static_cast<unsigned long long>(f) * 33333ull;
  g.frame.frameIndex = f;
  *out = &g.frame;
  ++g.outstanding;
  signal_ready();
  return NITE_STATUS_OK;
}

__attribute__((visibility("default"))) NiteStatus niteUserTrackerFrameRelease(
    NiteUserTrackerHandle, NiteUserTrackerFrame*) {
  --g.outstanding;
  return NITE_STATUS_OK;
}

// Not NiTE: lets the tests check that every frame read was released and NiTE shut down.
__attribute__((visibility("default"))) int pairlab_standin_outstanding_frames() {
  return g.outstanding;
}
__attribute__((visibility("default"))) int pairlab_standin_initialised() {
  return g.initialised;
}
}
