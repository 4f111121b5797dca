#include "capture/take_depth.h"

#include "capture/body_tracker.h"
#include "capture/sensor.h"
#include "dataset/errors.h"
#include "dataset/study_location.h"

namespace pairlab::capture {

DepthFile new_depth_file(const std::string& study, const std::string& take_key,
                         const std::filesystem::path& chosen) {
  DepthFile out;
  if (!chosen.empty()) {
    out.file = chosen;
    out.stored = std::filesystem::absolute(chosen).string();
  } else {
    const std::filesystem::path folder = depth_folder(study);
    if (folder.empty()) return {};
    out.file = folder / (take_key + ".oni");
    out.stored = folder.filename().string() + "/" + take_key + ".oni";
  }
  std::error_code ec;
  if (std::filesystem::exists(out.file, ec)) {
    throw RefusedInput((chosen.empty() ? "" : "--oni: ") + out.file.string() + " already exists" +
                       (chosen.empty() ? " (the depth of another take?)" : "") +
                       "; nothing recorded");
  }
  return out;
}

std::filesystem::path depth_folder(const std::string& study) {
  if (StudyLocation::parse(study).is_server()) return {};
  const std::filesystem::path path(study);
  return path.parent_path() / (path.stem().string() + "-depth");
}

bool make_depth_folder(const std::filesystem::path& file) {
  if (!file.has_parent_path()) return false;
  std::error_code ec;
  const bool made = std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) {
    throw TrackerError("depth " + file.string() + ": cannot make its folder " +
                       file.parent_path().string() + ": " + ec.message());
  }
  return made;
}

void refuse_existing_depth(const std::filesystem::path& file, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::exists(file, ec))
    throw TrackerError(what + ": " + file.string() + " already exists; nothing is written over it");
}

bool begin_depth_recording(Sensor& sensor, const std::filesystem::path& file,
                           const std::string& what) {
  refuse_existing_depth(file, what);
  const bool made = make_depth_folder(file);
  try {
    sensor.start_recording(file.string());
  } catch (const SensorError& e) {
    remove_unkept_depth(file, made);
    throw TrackerError(what + ": " + e.what());
  }
  return made;
}

void remove_unkept_depth(const std::filesystem::path& file, bool folder_too) noexcept {
  if (file.empty()) return;
  std::error_code ignored;
  std::filesystem::remove(file, ignored);
  // remove() takes a folder only when it is empty: another take's depth keeps it.
  if (folder_too && file.has_parent_path()) std::filesystem::remove(file.parent_path(), ignored);
}

}  // namespace pairlab::capture
