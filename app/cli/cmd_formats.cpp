// pairlab import --format ntu|eaf, export --format ntu|bvh|c3d|eaf: the interchange formats
// (formats/, docs/formats.md).
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "app/cli/formats_dispatch.h"
#include "formats/bvh.h"
#include "formats/c3d.h"
#include "formats/eaf.h"
#include "formats/ntu.h"

namespace pairlab::cli {
namespace {

namespace fs = std::filesystem;

// A one-line counter on a terminal; nothing when stderr is a file or pipe.
std::function<void(int, int)> progress_bar(const std::string& what) {
  if (!::isatty(2)) return {};
  return [what](int done, int total) {
    std::cerr << "\r" << what << " " << done << "/" << total << (done == total ? "\n" : "")
              << std::flush;
  };
}

std::optional<std::vector<Id>> take_ids(const Study& study, const std::string& path,
                                        const std::vector<std::string>& keys) {
  if (keys.empty()) return std::nullopt;
  std::vector<Id> ids;
  for (const auto& key : keys) {
    auto take = study.find_take(key);
    if (!take) throw UsageError("no take '" + key + "' in " + path);
    ids.push_back(take->id);
  }
  return ids;
}

std::string ntu_import_summary(const formats::NtuImportReport& r, const std::string& study) {
  std::ostringstream out;
  out << "imported " << r.takes << " takes, " << r.frames << " frames from " << r.files
      << " NTU files (" << r.participants_created << " participants created) into " << study;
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

void import_ntu_into(Study& study, const FormatChoice& choice, const std::string& study_path,
                     const std::string& path) {
  formats::NtuImportOptions options;
  for (const auto& text : choice.actions) {
    std::stringstream list(text);
    for (std::string item; std::getline(list, item, ',');) {
      const auto action = formats::parse_ntu_action(item);
      if (!action) throw UsageError("--action: '" + item + "' is not an NTU action (e.g. A058)");
      options.actions.push_back(*action);
    }
  }
  options.skip_damaged = choice.skip_damaged;
  options.progress = progress_bar("NTU files");
  const auto report = formats::import_ntu(study, path, options);
  for (const auto& message : report.damaged) std::cerr << "pairlab: skipped " << message << "\n";
  std::cout << ntu_import_summary(report, study_path) << "\n";
}

// A missing study is made whole or not at all (Study::build): a refused import leaves none behind.
template <typename F>
void with_study(const std::string& path, const std::string& name, F&& work) {
  if (fs::exists(path)) {
    Study study = open_study(path);
    work(study);
    return;
  }
  StudyInfo info;
  info.name = name;
  Study::build(path, info, [&](Study& study) { work(study); });
}

}  // namespace

std::shared_ptr<FormatChoice> add_import_format(CLI::App& import) {
  auto choice = std::make_shared<FormatChoice>();
  import
      .add_option("--format", choice->format,
                  "csv (a folder), ntu (.skeleton files or folders), eaf (ELAN annotations)")
      ->check(CLI::IsMember({"csv", "ntu", "eaf"}));
  import.add_option("--action", choice->actions, "NTU: only these actions, e.g. A058,A059")
      ->delimiter(',');
  import.add_flag("--skip-damaged", choice->skip_damaged,
                  "NTU: skip truncated or unreadable files (counted) instead of refusing");
  return choice;
}

std::shared_ptr<FormatChoice> add_export_format(CLI::App& exporter) {
  auto choice = std::make_shared<FormatChoice>();
  exporter
      .add_option("--format", choice->format,
                  "csv, ntu (.skeleton files), bvh (per person), c3d, eaf (ELAN)")
      ->check(CLI::IsMember({"csv", "ntu", "bvh", "c3d", "eaf"}));
  return choice;
}

bool import_other_format(const FormatChoice& choice, const std::string& study,
                         const std::string& path) {
  if (choice.format == "csv") {
    if (!fs::is_directory(path)) throw UsageError("a PairLab CSV import needs a folder: " + path);
    return false;
  }
  if (choice.format == "eaf") {
    Study s = open_study(study);
    const auto r = formats::import_eaf(s, path);
    std::cout << "imported " << r.annotations << " annotations from " << r.files
              << " ELAN files into " << study;
    if (r.tiers_ignored) std::cout << "; " << r.tiers_ignored << " other tiers left out";
    if (r.ground_truth_left_out) {
      std::cout << "; " << r.ground_truth_left_out << " simulator ground truths left out";
    }
    std::cout << "\n";
    return true;
  }
  const std::string name = fs::path(path).filename().string();
  with_study(study, name, [&](Study& s) { import_ntu_into(s, choice, study, path); });
  return true;
}

bool export_other_format(const FormatChoice& choice, const std::string& study_path,
                         const std::string& folder, const std::vector<std::string>& takes) {
  if (choice.format == "csv") return false;
  Study study = open_study(study_path);
  const auto ids = take_ids(study, study_path, takes);
  if (choice.format == "eaf") {
    const auto r = formats::export_eaf(study, folder, ids);
    std::cout << "exported " << r.annotations << " annotations of " << r.takes
              << " takes as ELAN files to " << folder << "\n";
  } else if (choice.format == "c3d") {
    const auto r = formats::export_c3d(study, folder, ids);
    std::cout << "exported " << r.takes << " takes, " << r.frames << " frames as C3D files to "
              << folder << "\n";
  } else if (choice.format == "bvh") {
    const auto r = formats::export_bvh(study, folder, ids);
    std::cout << "exported " << r.files << " BVH files of " << r.takes << " takes to " << folder;
    if (r.persons_absent)
      std::cout << " (" << r.persons_absent << " persons never tracked: no file)";
    std::cout << "\n";
  } else {
    const auto r = formats::export_ntu(study, folder, ids);
    std::cout << "exported " << r.takes << " takes, " << r.frames
              << " frames as NTU RGB+D files to " << folder << "\n";
  }
  return true;
}

}  // namespace pairlab::cli
