#include "capture/take_depth.h"

#include "capture/body_tracker.h"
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
    if (StudyLocation::parse(study).is_server()) return {};
    const std::filesystem::path path(study);
    const std::string folder = path.stem().string() + "-depth";
    out.file = path.parent_path() / folder / (take_key + ".oni");
    out.stored = folder + "/" + take_key + ".oni";
  }
  std::error_code ec;
  if (std::filesystem::exists(out.file, ec)) {
    throw RefusedInput((chosen.empty() ? "" : "--oni: ") + out.file.string() + " already exists" +
                       (chosen.empty() ? " (the depth of another take?)" : "") +
                       "; nothing recorded");
  }
  return out;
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

void remove_unkept_depth(const std::filesystem::path& file, bool folder_too) noexcept {
  if (file.empty()) return;
  std::error_code ignored;
  std::filesystem::remove(file, ignored);
  // remove() takes a folder only when it is empty: another take's depth keeps it.
  if (folder_too && file.has_parent_path()) std::filesystem::remove(file.parent_path(), ignored);
}

}  // namespace pairlab::capture
