#include "capture/nite2_tracker.h"

#include <dlfcn.h>

#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <mutex>

#include "capture/nite2_tracker_abi.h"

namespace pairlab::capture {
namespace {

// NiTE keeps process-wide state between niteInitialize and niteShutdown.
std::atomic<bool> g_instance_alive{false};

std::string status_name(NiteStatus status) {
  switch (status) {
    case NITE_STATUS_OK:
      return "NITE_STATUS_OK";
    case NITE_STATUS_ERROR:
      return "NITE_STATUS_ERROR";
    case NITE_STATUS_BAD_USER_ID:
      return "NITE_STATUS_BAD_USER_ID";
    case NITE_STATUS_OUT_OF_FLOW:
      return "NITE_STATUS_OUT_OF_FLOW";
    default:
      return "NiteStatus " + std::to_string(status);
  }
}

struct LibraryCloser {
  void operator()(void* handle) const {
    if (handle != nullptr) dlclose(handle);
  }
};
using Library = std::unique_ptr<void, LibraryCloser>;

}  // namespace

std::vector<std::filesystem::path> nite2_search_paths() {
  std::vector<std::filesystem::path> paths;
  if (const char* explicit_path = std::getenv("PAIRLAB_NITE2_LIBRARY")) {
    paths.emplace_back(explicit_path);
  }
  // NiTE's installer script exports NITE2_REDIST64 pointing at its Redist folder.
  if (const char* redist = std::getenv("NITE2_REDIST64")) {
    paths.push_back(std::filesystem::path(redist) / "libNiTE2.so");
  }
  paths.emplace_back("/usr/local/lib/libNiTE2.so");
  paths.emplace_back("/usr/lib/libNiTE2.so");
  paths.emplace_back("/usr/lib/x86_64-linux-gnu/libNiTE2.so");
  paths.emplace_back("libNiTE2.so");
  return paths;
}

JointState nite2_joint_state(float confidence, const Nite2Options& options) {
  if (!(confidence >= options.not_tracked_below)) return JointState::NotTracked;  // NaN too
  if (confidence < options.inferred_below) return JointState::Inferred;
  return JointState::Tracked;
}

struct Nite2Tracker::Impl {
  Nite2Options options;
  Library library;
  std::filesystem::path path;
  NiteVersion version{};
  NiteUserTrackerHandle tracker = nullptr;
  NiteUserTrackerCallbacks callbacks{};
  bool initialised = false;

  niteShutdown_fn shutdown = nullptr;
  niteShutdownUserTracker_fn shutdown_tracker = nullptr;
  niteStartSkeletonTracking_fn start_skeleton = nullptr;
  niteUnregisterUserTrackerCallbacks_fn unregister_callbacks = nullptr;
  niteReadUserTrackerFrame_fn read_frame = nullptr;
  niteUserTrackerFrameRelease_fn release_frame = nullptr;

  std::mutex mutex;
  std::condition_variable ready_cv;
  bool ready = false;

  static void on_ready(void* cookie) {
    auto* self = static_cast<Impl*>(cookie);
    {
      std::lock_guard lock(self->mutex);
      self->ready = true;
    }
    self->ready_cv.notify_one();
  }

  template <typename Fn>
  Fn symbol(const char* name) {
    void* found = dlsym(library.get(), name);
    if (found == nullptr) {
      throw TrackerError("NiTE2 library " + path.string() + " lacks the symbol " + name +
                         ": it is not NiTE 2 or a different version");
    }
    return reinterpret_cast<Fn>(found);
  }

  void load() {
    const auto candidates =
        options.library_paths.empty() ? nite2_search_paths() : options.library_paths;
    std::string tried;
    for (const auto& candidate : candidates) {
      dlerror();
      if (void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL)) {
        library.reset(handle);
        path = candidate;
        return;
      }
      const char* why = dlerror();
      tried += "\n  " + candidate.string() + ": " + (why ? why : "not loadable");
    }
    throw TrackerError(
        "NiTE2 (libNiTE2.so) was not found; it is installed separately from PairLab. Tried:" +
        tried + "\nInstall NiTE 2 or set PAIRLAB_NITE2_LIBRARY to its libNiTE2.so.");
  }

  void check(NiteStatus status, const std::string& call, const std::string& hint = {}) {
    if (status == NITE_STATUS_OK) return;
    throw TrackerError(call + " failed with " + status_name(status) + " (NiTE2 " + path.string() +
                       ")" + (hint.empty() ? "" : ": " + hint));
  }
};

Nite2Tracker::Nite2Tracker(Nite2Options options) : impl_(std::make_unique<Impl>()) {
  if (g_instance_alive.exchange(true)) {
    throw TrackerError("a NiTE2 tracker is already running in this process; NiTE allows one");
  }
  auto& d = *impl_;
  d.options = std::move(options);
  try {
    d.load();
    auto initialize = d.symbol<niteInitialize_fn>("niteInitialize");
    auto get_version = d.symbol<niteGetVersion_fn>("niteGetVersion");
    auto create_tracker = d.symbol<niteInitializeUserTracker_fn>("niteInitializeUserTracker");
    auto register_callbacks =
        d.symbol<niteRegisterUserTrackerCallbacks_fn>("niteRegisterUserTrackerCallbacks");
    d.shutdown = d.symbol<niteShutdown_fn>("niteShutdown");
    d.shutdown_tracker = d.symbol<niteShutdownUserTracker_fn>("niteShutdownUserTracker");
    d.start_skeleton = d.symbol<niteStartSkeletonTracking_fn>("niteStartSkeletonTracking");
    d.unregister_callbacks =
        d.symbol<niteUnregisterUserTrackerCallbacks_fn>("niteUnregisterUserTrackerCallbacks");
    d.read_frame = d.symbol<niteReadUserTrackerFrame_fn>("niteReadUserTrackerFrame");
    d.release_frame = d.symbol<niteUserTrackerFrameRelease_fn>("niteUserTrackerFrameRelease");

    d.check(initialize(), "niteInitialize");
    d.initialised = true;
    d.version = get_version();
    d.check(create_tracker(&d.tracker), "niteInitializeUserTracker",
            "NiTE could not start its user tracker. Usually its data folder NiTE2/ (the .dat "
            "files and NiTE.ini shipped in NiTE's Redist) is not in the working directory or "
            "beside libNiTE2.so, or no depth device is open");
    d.callbacks.readyForNextFrame = &Impl::on_ready;
    d.check(register_callbacks(d.tracker, &d.callbacks, &d), "niteRegisterUserTrackerCallbacks");
  } catch (...) {
    if (d.tracker != nullptr) d.shutdown_tracker(d.tracker);
    if (d.initialised) d.shutdown();
    g_instance_alive = false;
    throw;
  }
}

Nite2Tracker::~Nite2Tracker() {
  auto& d = *impl_;
  d.unregister_callbacks(d.tracker, &d.callbacks);
  d.shutdown_tracker(d.tracker);
  d.shutdown();
  g_instance_alive = false;
}

const Layout& Nite2Tracker::layout() const {
  return nite2_layout();
}

std::string Nite2Tracker::description() const {
  const auto& v = impl_->version;
  return "NiTE2 " + std::to_string(v.major) + "." + std::to_string(v.minor) + "." +
         std::to_string(v.maintenance) + "." + std::to_string(v.build) + " (" +
         impl_->path.string() + ")";
}

const std::filesystem::path& Nite2Tracker::library_path() const {
  return impl_->path;
}

std::optional<BodyFrame> Nite2Tracker::next_frame(std::chrono::milliseconds timeout) {
  auto& d = *impl_;
  {
    std::unique_lock lock(d.mutex);
    if (!d.ready_cv.wait_for(lock, timeout, [&] { return d.ready; })) return std::nullopt;
    d.ready = false;
  }
  NiteUserTrackerFrame* frame = nullptr;
  d.check(d.read_frame(d.tracker, &frame), "niteReadUserTrackerFrame",
          "the depth stream stopped or the device was lost");
  const long long arrival = host_now_us();
  BodyFrame out;
  out.sequence = frame->frameIndex;
  out.device_time_us = static_cast<long long>(frame->timestamp);
  out.host_time_us = arrival;
  const Layout& layout = nite2_layout();
  const float x_sign = d.options.flip_x ? -1.0f : 1.0f;
  for (int u = 0; u < frame->userCount; ++u) {
    const NiteUserData& user = frame->pUser[u];
    if (user.state & NITE_USER_STATE_NEW) d.start_skeleton(d.tracker, user.id);
    if ((user.state & NITE_USER_STATE_LOST) || user.skeleton.state != NITE_SKELETON_TRACKED) {
      continue;
    }
    TrackedBody body;
    body.id = user.id;
    body.pose = Pose(layout.joint_count());
    for (int j = 0; j < PAIRLAB_NITE_JOINT_COUNT; ++j) {
      const NiteSkeletonJoint& joint = user.skeleton.joints[j];
      const int index = joint.jointType;
      if (index < 0 || index >= layout.joint_count()) continue;
      body.pose.state[index] = nite2_joint_state(joint.positionConfidence, d.options);
      body.pose.position.col(index) =
          Eigen::Vector3f(x_sign * joint.position.x, joint.position.y, joint.position.z) * 0.001f;
    }
    out.bodies.push_back(std::move(body));
  }
  d.release_frame(d.tracker, frame);
  return out;
}

}  // namespace pairlab::capture
