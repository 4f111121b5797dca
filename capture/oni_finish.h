// Finishing a recording OpenNI2 never closed, so its player plays every frame it holds.
//
// A take killed mid-recording (a session, `pairlab record` or the studio stopped by a crash, a
// kill or a power cut) leaves its .oni with every frame the recorder wrote but without what the
// recorder writes on close: the stream's frame count, last time stamp and seek table, and the
// end record. OpenNI2's player then gives the first frame and nothing more. Those frames are the
// user's depth: finishing writes the closing records a clean stop would have written, from the
// records that are complete, so `pairlab retrack` can track them again.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>

namespace pairlab::capture {

struct FinishedRecording {
  int frames = 0;             // the frames the finished file plays
  std::size_t cut_bytes = 0;  // what followed the last complete record: one the kill cut short
};

// Nothing when the recording was closed. Otherwise writes the finished file beside it
// ("<file>.finishing": the complete records as they are, the stream's frame count and last time
// stamp filled in, then the stream-removed, seek-table and end records the recorder writes on
// close), makes it durable, checks it (its records complete, each frame where it was in the
// original), and only then puts it in place of the
// original in one rename: until then the original is untouched, so a failure or a second kill
// leaves the file as it was. A record the kill cut short is no frame anyone can read, so it is
// left out. Throws RefusedInput naming the file when there is no complete frame, or the records
// are not as OpenNI2's recorder writes them, StudyError or EnvironmentFailed (Disk) when the
// disk fails; the original is kept in every case. Finishes of files in one folder take turns
// (a lock on the folder): of two at once, the second finds the file finished.
std::optional<FinishedRecording> finish_unclosed_recording(const std::filesystem::path& file);

}  // namespace pairlab::capture
