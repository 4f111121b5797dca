// One door to every format (interchange.h).
#include "formats/interchange.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "dataset/csv.h"
#include "formats/bvh.h"
#include "formats/c3d.h"
#include "formats/eaf.h"
#include "formats/export_takes.h"
#include "formats/hdf5.h"
#include "formats/ntu.h"

namespace pairlab::formats {
namespace {

void require(const std::vector<std::string>& known, const std::string& format, const char* what) {
  if (std::find(known.begin(), known.end(), format) == known.end()) {
    throw std::invalid_argument("no " + std::string(what) + " format '" + format + "'");
  }
}

std::string ntu_details(const NtuImportReport& r) {
  std::ostringstream out;
  if (r.files_filtered) out << "; " << r.files_filtered << " files of other actions left out";
  if (r.files_without_bodies)
    out << "; " << r.files_without_bodies << " files without skeletons skipped";
  if (r.files_damaged) out << "; " << r.files_damaged << " damaged files skipped";
  if (r.frames_without_bodies)
    out << "; " << r.frames_without_bodies << " frames without bodies kept empty";
  if (r.frames_with_extra_bodies) {
    out << "; a third body dropped in " << r.frames_with_extra_bodies << " frames of "
        << r.takes_with_extra_bodies << " takes";
  }
  return out.str();
}

}  // namespace

const std::vector<std::string>& import_formats() {
  static const std::vector<std::string> formats{"csv", "ntu", "eaf"};
  return formats;
}

const std::vector<std::string>& export_formats() {
  static const std::vector<std::string> formats{"csv", "ntu", "bvh", "c3d", "hdf5", "eaf"};
  return formats;
}

InterchangeResult import_into(Study& study, const ImportRequest& request) {
  require(import_formats(), request.format, "import");
  InterchangeResult result;
  std::ostringstream out;
  std::ostringstream more;
  if (request.format == "csv") {
    const CsvImportReport r = import_csv(study, request.path, request.progress);
    out << "imported " << r.takes << " takes, " << r.frames << " frames, " << r.annotations
        << " annotations (" << r.participants_created << " participants created)";
    result.take_ids = r.take_ids;
  } else if (request.format == "eaf") {
    const EafImportReport r = import_eaf(study, request.path, request.progress);
    out << "imported " << r.annotations << " annotations from " << r.files << " ELAN files";
    if (r.tiers_ignored) more << "; " << r.tiers_ignored << " other tiers left out";
    if (r.ground_truth_left_out) {
      more << "; " << r.ground_truth_left_out << " simulator ground truths left out";
    }
  } else {
    NtuImportOptions options;
    options.actions = request.ntu_actions;
    options.skip_damaged = request.skip_damaged;
    options.progress = request.progress;
    const NtuImportReport r = import_ntu(study, request.path, options);
    out << "imported " << r.takes << " takes, " << r.frames << " frames from " << r.files
        << " NTU files (" << r.participants_created << " participants created)";
    more << ntu_details(r);
    result.skipped = r.damaged;
    result.take_ids = r.take_ids;
    if (const std::string warning = ntu_assumed_warning(r); !warning.empty()) {
      result.warnings.push_back(warning);
    }
  }
  result.summary = out.str();
  result.details = more.str();
  return result;
}

InterchangeResult export_from(const Study& study, const ExportRequest& request) {
  require(export_formats(), request.format, "export");
  const auto& folder = request.folder;
  const ExportChoice choice =
      choose_export_takes(study, request.takes, request.include_interrupted);
  const auto& ids = choice.takes;
  const auto& progress = request.progress;
  std::ostringstream out;
  std::ostringstream more;
  if (request.format == "csv") {
    CsvExportOptions options;
    options.takes = ids;
    options.annotations = request.csv_annotations;
    options.notes = request.notes;
    options.progress = progress;
    const CsvExportReport r = export_csv(study, folder, options);
    out << "exported " << r.takes << " takes, " << r.frames << " frames, " << r.annotations
        << " annotations, " << r.participants << " participants"
        << (request.notes ? " with notes" : "");
  } else if (request.format == "eaf") {
    const auto r = export_eaf(study, folder, ids, progress,
                              request.notes ? EafNotes::Carried : EafNotes::LeftOut);
    out << "exported " << r.annotations << " annotations of " << r.takes << " takes as ELAN files"
        << (request.notes ? " with notes" : "");
  } else if (request.format == "c3d") {
    const auto r = export_c3d(study, folder, ids, progress);
    out << "exported " << r.takes << " takes, " << r.frames << " frames as C3D files";
  } else if (request.format == "bvh") {
    const auto r = export_bvh(study, folder, ids, progress);
    out << "exported " << r.files << " BVH files of " << r.takes << " takes";
    if (r.persons_absent) more << " (" << r.persons_absent << " persons never tracked: no file)";
  } else if (request.format == "hdf5") {
    const auto r = export_hdf5(study, folder, ids, progress);
    out << "exported " << r.takes << " takes, " << r.frames << " frames (" << r.annotated
        << " with an adjudicated annotation, " << r.splits << " splits) as HDF5 (" << kHdf5File
        << ")";
  } else {
    const auto r = export_ntu(study, folder, ids, progress);
    out << "exported " << r.takes << " takes, " << r.frames << " frames as NTU RGB+D files";
  }
  out << " to " << folder.string();
  more << left_out_text(choice);
  InterchangeResult result;
  result.summary = out.str();
  result.details = more.str();
  result.interrupted_left_out = choice.interrupted_left_out;
  return result;
}

}  // namespace pairlab::formats
