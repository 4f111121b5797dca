// Retracking a take: its recorded depth (.oni) tracked again with PairLab's tracker, into a new
// version of the take's frames (dataset: Study::add_frame_version). The recorded frames stay as
// they are and stay in use until the user chooses the new version. What `pairlab retrack` and
// the studio's Takes page run.
//
// The file's frames are paired with the take's by order and device time: the take's frame i is
// the file's frame whose time since the file's first frame is the take's time_s (the recorder
// renumbers past a dropped frame, never reorders), so every frame index, and with it every
// label and annotation of the take, keeps meaning the same moment.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dataset/study_location.h"
#include "dataset/types.h"

namespace pairlab::capture {

// The user cancelled (RetrackOptions::progress returned false): nothing was written.
class RetrackCancelled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RetrackOptions {
  std::filesystem::path tracker_file;  // empty: default_tracker_file()
  bool use = false;                    // also make the new version the one the take reads
  // After each frame of the file: (frames tracked, frames in the file); false cancels.
  std::function<bool(int, int)> progress;
};

struct RetrackResult {
  Id take_id = 0;
  std::string take_key;
  int version = 0;
  int frames = 0;
  std::string tracker_detail;
  bool in_use = false;
  // The take was killed mid-recording and its depth never closed: retrack finished the file
  // first (capture/oni_finish.h), with depth_frames frames. untracked: the last frames of an
  // interrupted take that came after the last depth written, with no body in the new version.
  bool depth_finished = false;
  int depth_frames = 0;
  int untracked = 0;
  int reads_version = 1;  // the version the take reads now (version when in_use)
};

// Where a take's depth is: its oni_path, relative to the study file's folder when not absolute
// (`study` is a file or a postgresql:// location, as Study::open takes it).
std::filesystem::path take_depth_file(const std::filesystem::path& study, const Take& take);

// A depth file its recorder never closed (a take killed mid-recording) is finished first, in
// place and only once the finished file is checked (finish_unclosed_recording).
// Refused with RefusedInput, naming the take and the file, when the take has no .oni, the file
// is missing or does not line up with the take's frames, or the take is generated or still
// recording; nothing is written then. The new version is written in one transaction.
RetrackResult retrack_take(const std::filesystem::path& study, Id take_id,
                           const RetrackOptions& options);

// Marks interrupted the takes whose recording program is gone (a killed session, record or
// studio), as a session does when it opens the study, so a killed take is retracked as what it
// is. What `pairlab retrack` and the Takes page's Retrack… run first; one line per take marked,
// "take KEY: interrupted (the program recording it is gone)".
std::vector<std::string> mark_gone_recordings(const std::filesystem::path& study);

// What a retrack that stored its version says, one line each, in this order: the depth it
// finished ("its depth was never closed …: finished with its N frames"), the kept frames with
// no depth ("its last M frames have no depth …"), and the version stored ("take KEY: version V
// of its frames, F frames by TRACKER; in use now" or "…; the take still reads version R").
// The one text of `pairlab retrack` and the Takes page: neither words them again.
std::vector<std::string> retrack_report(const RetrackResult& result);

}  // namespace pairlab::capture
