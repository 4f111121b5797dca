// ELAN annotation documents (.eaf, EAF 3.0) for a take's annotations. Mapping and what is
// lossy: docs/formats.md, "ELAN".
//
// Export writes one document per take, linked to media named after the take, with tiers
// contact, hands, flags, trim, review and note per annotator (tier "contact@anna", ANNOTATOR
// "anna") holding that annotator's current version; times are milliseconds from the frames'
// timestamps. A take without annotations gets the tiers empty, as a template to annotate in ELAN.
//
// Import reads a document or a folder of them, matches each to its take (the pairlab:take
// property, else the media name), and stores per annotator named in the file a new annotation
// version. A document it cannot match, or a value it cannot read, is refused naming the file
// and line; everything is written in one transaction.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "dataset/progress.h"
#include "dataset/study.h"

namespace pairlab::formats {

// Free-text notes are written by people about people: like CSV, ELAN export leaves the note
// tiers empty unless asked to carry them (`pairlab export --format eaf --with-notes`).
enum class EafNotes { LeftOut, Carried };

struct EafExportReport {
  int takes = 0;
  int annotations = 0;
};

EafExportReport export_eaf(const Study& study, const std::filesystem::path& folder,
                           const std::optional<std::vector<Id>>& takes = std::nullopt,
                           const Progress& progress = {}, EafNotes notes = EafNotes::LeftOut);

struct EafImportReport {
  int files = 0;
  int annotations = 0;            // new versions stored
  int tiers_ignored = 0;          // tiers PairLab does not know (kept in ELAN only)
  int ground_truth_left_out = 0;  // the simulator's reserved annotations
  std::vector<Id> annotation_ids;
};

// `progress` is called after each document; false cancels (Cancelled, nothing written).
EafImportReport import_eaf(Study& study, const std::filesystem::path& path,
                           const Progress& progress = {});

}  // namespace pairlab::formats
