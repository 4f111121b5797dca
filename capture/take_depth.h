// Where a take's depth (.oni) is kept: the one rule of `pairlab record`, `pairlab session` and
// the studio's Session page. capture/retrack.h (take_depth_file) reads the stored path back.
#pragma once

#include <filesystem>
#include <string>

namespace pairlab::capture {

class Sensor;

struct DepthFile {
  std::filesystem::path file;  // where the depth is written; empty: none is kept
  std::string stored;          // what the take keeps (Take::oni_path)
};

// `chosen` (record's --oni) when given, stored absolute. Else beside a study file:
// "<study>-depth/<take key>.oni", stored relative to the study's folder so the folder can move;
// a study on a server has no folder beside it, so none. Refused (RefusedInput naming the file)
// when the file exists: it may be another take's depth, and nothing is ever written over it.
// Creates nothing: whoever writes the file makes its folder (DepthStream, DepthKeeper).
DepthFile new_depth_file(const std::string& study, const std::string& take_key,
                         const std::filesystem::path& chosen = {});

// The folder beside a study file that keeps its takes' depth ("<study>-depth"); empty for a
// study on a server.
std::filesystem::path depth_folder(const std::string& study);

// Makes the folder `file` is written into; true when it was not there. Throws TrackerError
// naming it when that fails.
bool make_depth_folder(const std::filesystem::path& file);
// Refused (TrackerError "<what>: <file> already exists; nothing is written over it") when the
// file is there: the last guard before OpenNI2's recorder truncates one, never another take's.
void refuse_existing_depth(const std::filesystem::path& file, const std::string& what);
// Begins recording `sensor` (open, not streaming) into `file`, so the file's first frame is
// the stream's first: a retrack pairs the take's frames with the file's by their order and
// device times. Never over an existing file; makes its folder. Throws TrackerError naming
// `what` when it cannot, with nothing left behind. Returns whether it made the folder.
bool begin_depth_recording(Sensor& sensor, const std::filesystem::path& file,
                           const std::string& what);
// Deletes a depth file no take kept (a recording that failed to start, a take that never
// began) and, with `folder_too`, its folder when that is left empty: only what PairLab made.
// Never throws.
void remove_unkept_depth(const std::filesystem::path& file, bool folder_too) noexcept;

}  // namespace pairlab::capture
