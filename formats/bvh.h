// BVH (Biovision hierarchy) export: one file per person per take. Mapping and what is lossy:
// docs/formats.md, "BVH".
//
// The hierarchy is the take's layout (every joint a BVH JOINT, the root carrying position);
// offsets are the take's median bone lengths along the bone directions of the first frame in
// which the person is fully tracked (the rest pose). Each frame's rotations are solved from
// the positions: a joint's rotation best maps its children's rest offsets onto the measured
// bones (Kabsch), with one child known the previous rotation is swung onto it, and with none
// known it is kept. Units are centimetres, camera axes (y up); frame time is 1 / fps.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "dataset/progress.h"
#include "dataset/study.h"

namespace pairlab::formats {

struct BvhExportReport {
  int takes = 0;
  int files = 0;
  int persons_absent = 0;  // a person never tracked in a take: no file
};

BvhExportReport export_bvh(const Study& study, const std::filesystem::path& folder,
                           const std::optional<std::vector<Id>>& takes = std::nullopt,
                           const Progress& progress = {});

// The text of one person's BVH for the frames given (exposed for tests). Empty when the
// person is never tracked.
std::string bvh_text(const Layout& layout, const std::vector<Frame>& frames, bool person_a,
                     double fps);

}  // namespace pairlab::formats
