// C3D export: one file per take with both persons' joints as labelled points (A_HandRight,
// ...), millimetres, Intel float format. Mapping and what is lossy: docs/formats.md, "C3D".
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "dataset/progress.h"
#include "dataset/study.h"

namespace pairlab::formats {

struct C3dExportReport {
  int takes = 0;
  int frames = 0;
};

// Takes longer than 65535 frames are refused before anything is written (the header counts
// frames in 16 bits).
C3dExportReport export_c3d(const Study& study, const std::filesystem::path& folder,
                           const std::optional<std::vector<Id>>& takes = std::nullopt,
                           const Progress& progress = {});

}  // namespace pairlab::formats
