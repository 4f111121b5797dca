#include "capture/tracker_choice.h"

#include <dlfcn.h>

#include "capture/depth_stream.h"
#include "capture/nite2_tracker.h"
#include "capture/pairlab_tracker.h"
#include "capture/take_depth.h"
#include "capture/virtual_tracker.h"
#include "dataset/errors.h"

namespace pairlab::capture {
namespace {

// An .oni recording (Sensor::open plays any path that is not a URI).
bool is_recording(const std::string& uri) {
  return uri.find("://") == std::string::npos;
}

}  // namespace

std::string tracker_choice_code(TrackerChoice choice) {
  switch (choice) {
    case TrackerChoice::Pairlab:
      return "pairlab";
    case TrackerChoice::Nite2:
      return "nite2";
    case TrackerChoice::Virtual:
      return "virtual";
  }
  return "pairlab";
}

std::string tracker_choice_codes() {
  return "pairlab|nite2|virtual";
}

TrackerChoice tracker_choice_from_code(const std::string& code) {
  for (TrackerChoice c : {TrackerChoice::Pairlab, TrackerChoice::Nite2, TrackerChoice::Virtual}) {
    if (tracker_choice_code(c) == code) return c;
  }
  throw RefusedInput("tracker '" + code + "' is none of " + tracker_choice_codes());
}

bool is_virtual_kinect_uri(const std::string& uri) {
  return uri.rfind("pairlab-virtual://", 0) == 0;
}

std::optional<std::filesystem::path> installed_nite2() {
  for (const auto& candidate : nite2_search_paths()) {
    if (candidate.has_parent_path()) {
      std::error_code ec;
      if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
      continue;
    }
    // The bare name: only the dynamic loader knows where it would find it.
    if (void* handle = dlopen(candidate.c_str(), RTLD_LAZY | RTLD_LOCAL)) {
      dlclose(handle);
      return candidate;
    }
  }
  return std::nullopt;
}

TrackerChoice default_tracker(const std::string& uri) {
  if (is_virtual_kinect_uri(uri)) return TrackerChoice::Virtual;
  if (!is_recording(uri) && installed_nite2()) return TrackerChoice::Nite2;
  return TrackerChoice::Pairlab;
}

std::optional<std::string> why_tracker_cannot_run(const std::string& uri, TrackerChoice choice) {
  switch (choice) {
    case TrackerChoice::Virtual:
      if (is_virtual_kinect_uri(uri)) return std::nullopt;
      return "the virtual Kinect's ground truth exists only for pairlab-virtual:// URIs";
    case TrackerChoice::Nite2:
      if (is_recording(uri)) return "NiTE2 tracks OpenNI's default device, never a recording";
      if (is_virtual_kinect_uri(uri)) {
        return "NiTE2 tracks OpenNI's default device, not the virtual Kinect's URI";
      }
      if (!installed_nite2()) {
        std::string tried;
        for (const auto& path : nite2_search_paths()) {
          tried += (tried.empty() ? "" : ", ") + path.string();
        }
        return "NiTE2 is not installed (looked for " + tried + ")";
      }
      return std::nullopt;
    case TrackerChoice::Pairlab:
      return std::nullopt;  // any depth; a missing tracker file is refused when it is loaded
  }
  return std::nullopt;
}

std::vector<TrackerChoice> trackers_for(const std::string& uri) {
  const TrackerChoice first = default_tracker(uri);
  std::vector<TrackerChoice> out{first};
  for (TrackerChoice c : {TrackerChoice::Virtual, TrackerChoice::Pairlab, TrackerChoice::Nite2}) {
    if (c != first && !why_tracker_cannot_run(uri, c)) out.push_back(c);
  }
  return out;
}

std::string trackers_text(const std::string& uri) {
  std::string text;
  for (TrackerChoice c : trackers_for(uri)) {
    text += text.empty() ? tracker_choice_code(c) + " (default)" : ", " + tracker_choice_code(c);
  }
  return text;
}

std::unique_ptr<BodyTracker> open_tracker(const std::string& uri, const TrackerRequest& request) {
  const TrackerChoice choice = request.choice.value_or(default_tracker(uri));
  const std::string named = "--tracker " + tracker_choice_code(choice) + " on " + uri;
  if (auto why = why_tracker_cannot_run(uri, choice)) throw RefusedInput(named + ": " + *why);
  if (!request.oni_path.empty() && choice != TrackerChoice::Pairlab) {
    throw RefusedInput(named + ": only PairLab's tracker reads the depth it could keep as .oni");
  }
  switch (choice) {
    case TrackerChoice::Virtual:
      return std::make_unique<VirtualTracker>(uri);
    case TrackerChoice::Nite2:
      return std::make_unique<Nite2Tracker>();
    case TrackerChoice::Pairlab:
      break;
  }
  const std::filesystem::path file =
      request.tracker_file.empty() ? default_tracker_file() : request.tracker_file;
  auto depth = std::make_unique<DepthStream>(uri, request.oni_path, request.depth_keeper);
  try {
    return open_pairlab_tracker(std::move(depth), file);
  } catch (...) {
    // The stream (closed by now: open_pairlab_tracker owned it) began the file; a tracker that
    // cannot load records no take into it.
    remove_unkept_depth(request.oni_path, false);
    throw;
  }
}

std::unique_ptr<BodyTracker> open_tracker(const std::string& uri) {
  return open_tracker(uri, TrackerRequest{});
}

}  // namespace pairlab::capture
