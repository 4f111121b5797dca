// The table entries (format_table.h) of the formats that came before the table: PairLab CSV
// (dataset/csv.h), NTU RGB+D, BVH, C3D, HDF5 and ELAN. Their readers and writers are in their
// own files; these say what each is called and how its summary reads.
#include <sstream>

#include "dataset/csv.h"
#include "formats/bvh.h"
#include "formats/c3d.h"
#include "formats/eaf.h"
#include "formats/format_table.h"
#include "formats/hdf5.h"
#include "formats/ntu.h"

namespace pairlab::formats {
namespace {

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

std::string with_notes(const ExportRequest& request) {
  return request.notes ? " with notes" : "";
}

}  // namespace

Format csv_format() {
  Format f{"csv", "PairLab CSV folder", "", "a PairLab CSV folder", {}, {}, {}};
  f.import = [](Study& study, const ImportRequest& request) {
    const CsvImportReport r = import_csv(study, request.path, request.progress);
    InterchangeResult result;
    std::ostringstream out;
    out << "imported " << r.takes << " takes, " << r.frames << " frames, " << r.annotations
        << " annotations (" << r.participants_created << " participants created)";
    result.summary = out.str();
    result.take_ids = r.take_ids;
    return result;
  };
  f.exporter = [](const Study& study, const ExportRequest& request,
                  const std::optional<std::vector<Id>>& takes) {
    CsvExportOptions options;
    options.takes = takes;
    options.annotations = request.csv_annotations;
    options.notes = request.notes;
    options.progress = request.progress;
    const CsvExportReport r = export_csv(study, request.folder, options);
    std::ostringstream out;
    out << "exported " << r.takes << " takes, " << r.frames << " frames, " << r.annotations
        << " annotations, " << r.participants << " participants" << with_notes(request);
    return ExportSummary{out.str(), ""};
  };
  return f;
}

Format ntu_format() {
  Format f{"ntu", "NTU RGB+D .skeleton files", ".skeleton", ".skeleton files or folders", {}, {},
           {}};
  f.import = [](Study& study, const ImportRequest& request) {
    NtuImportOptions options;
    options.actions = request.ntu_actions;
    options.skip_damaged = request.skip_damaged;
    options.progress = request.progress;
    const NtuImportReport r = import_ntu(study, request.path, options);
    InterchangeResult result;
    std::ostringstream out;
    out << "imported " << r.takes << " takes, " << r.frames << " frames from " << r.files
        << " NTU files (" << r.participants_created << " participants created)";
    result.summary = out.str();
    result.details = ntu_details(r);
    result.skipped = r.damaged;
    result.take_ids = r.take_ids;
    if (const std::string warning = ntu_assumed_warning(r); !warning.empty()) {
      result.warnings.push_back(warning);
    }
    return result;
  };
  f.exporter = [](const Study& study, const ExportRequest& request,
                  const std::optional<std::vector<Id>>& takes) {
    const auto r = export_ntu(study, request.folder, takes, request.progress);
    std::ostringstream out;
    out << "exported " << r.takes << " takes, " << r.frames << " frames as NTU RGB+D files";
    return ExportSummary{out.str(), ""};
  };
  return f;
}

Format bvh_format() {
  Format f{"bvh", "BVH, one per person per take", ".bvh", "", {}, {}, {}};
  f.exporter = [](const Study& study, const ExportRequest& request,
                  const std::optional<std::vector<Id>>& takes) {
    const auto r = export_bvh(study, request.folder, takes, request.progress);
    std::ostringstream out;
    out << "exported " << r.files << " BVH files of " << r.takes << " takes";
    std::ostringstream more;
    if (r.persons_absent) more << " (" << r.persons_absent << " persons never tracked: no file)";
    return ExportSummary{out.str(), more.str()};
  };
  return f;
}

Format c3d_format() {
  Format f{"c3d", "C3D, one per take", ".c3d", "", {}, {}, {}};
  f.exporter = [](const Study& study, const ExportRequest& request,
                  const std::optional<std::vector<Id>>& takes) {
    const auto r = export_c3d(study, request.folder, takes, request.progress);
    std::ostringstream out;
    out << "exported " << r.takes << " takes, " << r.frames << " frames as C3D files";
    return ExportSummary{out.str(), ""};
  };
  return f;
}

Format hdf5_format() {
  Format f{"hdf5", "HDF5, one pairlab.h5 (Python, h5py)", "", "", {}, {}, {}};
  f.exporter = [](const Study& study, const ExportRequest& request,
                  const std::optional<std::vector<Id>>& takes) {
    const auto r = export_hdf5(study, request.folder, takes, request.progress);
    std::ostringstream out;
    out << "exported " << r.takes << " takes, " << r.frames << " frames (" << r.annotated
        << " with an adjudicated annotation, " << r.splits << " splits) as HDF5 (" << kHdf5File
        << ")";
    return ExportSummary{out.str(), ""};
  };
  return f;
}

Format eaf_format() {
  Format f{"eaf", "ELAN annotations (.eaf)", ".eaf", "ELAN .eaf files or folders", {}, {}, {}};
  f.import = [](Study& study, const ImportRequest& request) {
    const EafImportReport r = import_eaf(study, request.path, request.progress);
    InterchangeResult result;
    std::ostringstream out;
    out << "imported " << r.annotations << " annotations from " << r.files << " ELAN files";
    std::ostringstream more;
    if (r.tiers_ignored) more << "; " << r.tiers_ignored << " other tiers left out";
    if (r.ground_truth_left_out) {
      more << "; " << r.ground_truth_left_out << " simulator ground truths left out";
    }
    result.summary = out.str();
    result.details = more.str();
    return result;
  };
  f.exporter = [](const Study& study, const ExportRequest& request,
                  const std::optional<std::vector<Id>>& takes) {
    const auto r = export_eaf(study, request.folder, takes, request.progress,
                              request.notes ? EafNotes::Carried : EafNotes::LeftOut);
    std::ostringstream out;
    out << "exported " << r.annotations << " annotations of " << r.takes << " takes as ELAN files"
        << with_notes(request);
    return ExportSummary{out.str(), ""};
  };
  return f;
}

}  // namespace pairlab::formats
