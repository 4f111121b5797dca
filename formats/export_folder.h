// Exports are written into a new temporary folder beside the target and renamed into place
// only when every file is complete, so a failed or killed export leaves no half folder under
// the target's name. The target must not exist yet, or be an empty folder.
#pragma once

#include <filesystem>
#include <functional>

namespace pairlab::formats {

// Runs `write(temporary_folder)`, then renames the folder to `target`. On any exception the
// temporary folder is removed and the exception passes on; `target` is untouched.
void write_folder_atomically(const std::filesystem::path& target,
                             const std::function<void(const std::filesystem::path&)>& write);

}  // namespace pairlab::formats
