// A study for the importer targets, made once per fuzzing process, and a way to run an import
// against it that is always rolled back, so every input meets the same study.
#pragma once

#include <filesystem>
#include <functional>

#include "dataset/study.h"

namespace pairlab::fuzz {

// A folder of this process's own under the temporary folder, emptied on first use.
const std::filesystem::path& scratch_folder(const char* target);

// A study with participants P01 and P02 and one complete take "T1" (kinect_v2, 30 fps,
// 60 frames), the take the ELAN seed corpus annotates.
Study& scratch_study(const char* target);

// Runs `import` inside a transaction that is then rolled back; refusals (StudyError, which
// FormatError and CsvError are) are expected and swallowed, anything else escapes.
void import_and_roll_back(Study& study, const std::function<void()>& import);

}  // namespace pairlab::fuzz
