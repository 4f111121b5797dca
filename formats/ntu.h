// NTU RGB+D skeletons (.skeleton text files, Kinect v2, 25 joints in Kinect SDK order: the
// kinect_v2 layout). Mapping and what is lossy: docs/formats.md, "NTU RGB+D".
//
// Import reads files or folders of .skeleton files. Bodies become persons A and B by the rule
// of a live recording (dataset/pair_assignment.h: continuity, then A on the sensor's +x side),
// so who is A stays consistent over a take; bodies beyond two are dropped and counted. The
// sample name SsssCcccPpppRrrrAaaa gives the take key and its source detail; performer ppp
// becomes participant NTU-Pppp and the unnamed partner NTU-Pppp-partner. A participant the study
// has already (by code) is used as it is; one it lacks is created with the default height and
// handedness, which the format cannot carry, and the report names them (`assumed`). Everything
// is written in one transaction: a refused file leaves the study as it was.
//
// Export writes one .skeleton file per take (A then B per frame) and pairlab_takes.csv, a
// manifest NTU readers ignore, with what the format cannot carry (take key, participant codes,
// rate, hands, height). Importing that folder gives the same takes back.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dataset/progress.h"
#include "dataset/study.h"

namespace pairlab::formats {

// The fields of an NTU sample name, e.g. S001C002P003R002A058.
struct NtuSampleName {
  int setup = 0;
  int camera = 0;
  int performer = 0;
  int replication = 0;
  int action = 0;
  std::string text() const;  // "S001C002P003R002A058"
};
// Empty when `stem` is not a sample name.
std::optional<NtuSampleName> parse_ntu_sample_name(const std::string& stem);
// "A058", "a58" or "58" -> 58; empty when not an action code.
std::optional<int> parse_ntu_action(const std::string& text);

// The manifest export writes beside the .skeleton files.
inline constexpr const char* kNtuManifest = "pairlab_takes.csv";
// Body ids the export gives persons A and B; with a manifest, import maps them back directly.
inline constexpr std::uint64_t kNtuBodyA = 72057594037927937ull;
inline constexpr std::uint64_t kNtuBodyB = 72057594037927938ull;

struct NtuImportOptions {
  std::vector<int> actions;   // empty: every action
  bool skip_damaged = false;  // truncated or unreadable files: skip and count instead of refuse
  double fps = 30.0;          // NTU RGB+D is recorded at 30 frames per second
  // Called after each file with (files done, files in all); returning false cancels the
  // import (Cancelled; nothing written).
  Progress progress;
};

struct NtuImportReport {
  int files = 0;  // imported
  int takes = 0;
  int frames = 0;
  int participants_created = 0;
  int files_filtered = 0;            // not one of the actions asked for
  int files_without_bodies = 0;      // NTU's "missing skeletons": no body in any frame; skipped
  int files_damaged = 0;             // skipped with skip_damaged
  int frames_without_bodies = 0;     // kept, both persons absent
  int frames_with_extra_bodies = 0;  // a third body dropped
  int takes_with_extra_bodies = 0;
  std::vector<std::string> damaged;  // one located message per skipped damaged file
  std::vector<Id> take_ids;
  // Codes of the participants created with the default height and handedness (NTU RGB+D
  // carries neither); participants the study had keep theirs.
  std::vector<std::string> assumed;
};

// The warning an import that created participants gives, or empty: "NTU RGB+D files carry no
// body height or handedness: 2 participants created as 1.70 m, right-handed (NTU-P001, ...)".
std::string ntu_assumed_warning(const NtuImportReport& report);

// Throws FormatError naming file and line for a malformed file (unless skip_damaged), and
// StudyError for a conflict with the study (a take key it already has). Nothing is written then.
NtuImportReport import_ntu(Study& study, const std::filesystem::path& path,
                           const NtuImportOptions& options = {});

struct NtuExportReport {
  int takes = 0;
  int frames = 0;
};

// Complete, non-generated takes (or the ones given) into the new folder `folder`
// (dataset/export_folder.h). Only kinect_v2 takes can be written; others are refused.
NtuExportReport export_ntu(const Study& study, const std::filesystem::path& folder,
                           const std::optional<std::vector<Id>>& takes = std::nullopt,
                           const Progress& progress = {});

}  // namespace pairlab::formats
