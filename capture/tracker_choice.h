// Which skeleton tracker turns a device's (or a recording's) depth into bodies: the one rule
// `pairlab devices`, `session`, `record`, `retrack` and the studio's Session page share.
//
//   pairlab  PairLab's own depth tracker (tracker/, capture/pairlab_tracker.h) over the depth of
//            any OpenNI2 device, the virtual Kinect or an .oni recording;
//   nite2    NiTE2, when its library is installed (capture/nite2_tracker.h); it tracks OpenNI's
//            default device itself, so it cannot run on a chosen URI's stream or a recording;
//   virtual  the virtual Kinect's ground truth: pairlab-virtual:// URIs only.
//
// Default: `virtual` on pairlab-virtual:// URIs (what they always gave), else NiTE2 where it is
// installed, else PairLab's.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "capture/body_tracker.h"
#include "capture/depth_stream.h"

namespace pairlab::capture {

enum class TrackerChoice { Pairlab, Nite2, Virtual };

std::string tracker_choice_code(TrackerChoice choice);  // "pairlab", "nite2", "virtual"
// Throws RefusedInput naming the text and the choices.
TrackerChoice tracker_choice_from_code(const std::string& code);
// "pairlab|nite2|virtual", for help texts.
std::string tracker_choice_codes();

bool is_virtual_kinect_uri(const std::string& uri);
// Where the NiTE2 library is, searching nite2_search_paths(); nullopt when it is not installed.
std::optional<std::filesystem::path> installed_nite2();

TrackerChoice default_tracker(const std::string& uri);
// Why `choice` cannot run on `uri` (naming neither: the caller's message does), or nullopt.
std::optional<std::string> why_tracker_cannot_run(const std::string& uri, TrackerChoice choice);
// The trackers that can run on `uri`, the default first.
std::vector<TrackerChoice> trackers_for(const std::string& uri);
// "virtual (default), pairlab": what `pairlab devices` prints per device.
std::string trackers_text(const std::string& uri);

struct TrackerRequest {
  std::optional<TrackerChoice> choice;  // empty: default_tracker(uri)
  std::filesystem::path tracker_file;   // PairLab's tracker; empty: default_tracker_file()
  // Also record the depth stream, lossless, to this .oni (pairlab only: the stream is ours).
  std::filesystem::path oni_path;
  // PairLab's depth stream connects to it, so a session can keep one .oni per take while the
  // stream runs (capture/depth_stream.h); the other trackers read no stream of ours and leave
  // it unconnected.
  std::shared_ptr<DepthKeeper> depth_keeper;
};

// Opens the chosen tracker on `uri`. A choice that cannot run there is refused with
// RefusedInput naming the URI, the choice and why; a tracker that fails to open throws what it
// throws (TrackerError naming the device or library).
std::unique_ptr<BodyTracker> open_tracker(const std::string& uri, const TrackerRequest& request);
// The default choice, as every caller had before the choice existed.
std::unique_ptr<BodyTracker> open_tracker(const std::string& uri);

}  // namespace pairlab::capture
