// The takes' depth (.oni) that a copy of a study file brings along. A take keeps its depth
// beside its study, under a path relative to the study's folder ("<study>-depth/K.oni",
// take_depth.h), so a backup into another folder that left it behind could never retrack a take.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dataset/study.h"

namespace pairlab::capture {

struct DepthCopyPlan {
  struct File {
    std::filesystem::path from;
    std::filesystem::path to;
  };
  std::vector<File> to_copy;
  int takes_with_depth = 0;       // beside the study, at the source
  int already_there = 0;          // the same bytes are at the destination already: kept
  std::vector<std::string> gone;  // takes whose depth was not at the source (moved, deleted)
  bool shared = false;            // the copy is in the study's own folder: both read one file
  std::filesystem::path folder;   // the copy's folder of depth (its own folder when several)
};

// What copying the depth of `takes` (the copy's) from beside `source` to beside `copy` takes.
// A take with no depth, or with depth at an absolute path (record's --oni), needs nothing.
// Refused (RefusedInput naming both files) when a file is at the destination that is not the
// source's: it may be the depth of another copy's take, and nothing is ever written over it.
// Reads only, so a refusal comes before anything is written.
DepthCopyPlan plan_depth_copy(const std::filesystem::path& source,
                              const std::filesystem::path& copy, const std::vector<Take>& takes);

// Copies what the plan says, each file whole and durable under a name of its own before it is
// given its name (never over a file that appeared since), then the folder synced. Returns the
// bytes copied. Throws Error (kind Disk for a full or failing disk) naming the file; what was
// copied before stays, and running the backup's copy again keeps it.
std::uintmax_t copy_depth(const DepthCopyPlan& plan);

}  // namespace pairlab::capture
