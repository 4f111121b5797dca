// HDF5 export for Python and other array tools: one file, pairlab.h5, with a group per take
// holding A's and B's joints as [frames x joints x 3] float32 in metres (NaN where a joint is
// not tracked), their tracking states, the frame times, the take's metadata and its adjudicated
// annotation as attributes, and the study's splits as lists of the exported takes. Layout and a
// Python (h5py) snippet: docs/formats.md, "HDF5". Participants appear by code only.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "dataset/progress.h"
#include "dataset/study.h"

namespace pairlab::formats {

inline constexpr const char* kHdf5File = "pairlab.h5";
inline constexpr int kHdf5LayoutVersion = 1;

struct Hdf5ExportReport {
  int takes = 0;
  int frames = 0;
  int annotated = 0;  // takes with an adjudicated annotation
  int splits = 0;
};

// Complete, non-generated takes (or the ones given) into the new folder `folder`
// (dataset/export_folder.h). `progress` is called after each take.
Hdf5ExportReport export_hdf5(const Study& study, const std::filesystem::path& folder,
                             const std::optional<std::vector<Id>>& takes = std::nullopt,
                             const Progress& progress = {});

}  // namespace pairlab::formats
