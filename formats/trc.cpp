// OpenSim's TRC marker format (.trc), what biomechanics labs load into OpenSim for scaling and
// inverse kinematics: one tab-separated text file per person per take, every joint a marker
// named as in the take's layout, positions in the camera's axes in millimetres or metres (the
// option "units"). Mapping and what is lossy: docs/formats.md, "OpenSim TRC". The whole format
// is this file and its line in format_table.cpp.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

#include "dataset/export_folder.h"
#include "dataset/layout.h"
#include "dataset/output_file.h"
#include "dataset/plausibility.h"
#include "formats/export_takes.h"
#include "formats/format_table.h"

namespace pairlab::formats {
namespace {

// Fixed-point with `decimals`; a value that is not finite is refused, never written.
void put_number(std::ostream& out, double v, int decimals) {
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0;  // no "-0.000"
  char buffer[64];
  const auto [end, ec] =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, decimals);
  if (ec != std::errc{} || !std::isfinite(v)) {
    throw StudyError("the value " + number_shown(v) +
                     " cannot be written as a TRC number (`pairlab check` finds stored values "
                     "no sensor gives)");
  }
  out.write(buffer, end - buffer);
}

// The file's text for person A (or B), or empty when that person is absent in every frame.
std::string trc_text(const Take& take, const Layout& layout, const std::vector<Frame>& frames,
                     bool person_a, const std::string& file_name, bool metres) {
  const auto pose_of = [person_a](const Frame& f) -> const Pose& { return person_a ? f.a : f.b; };
  if (std::all_of(frames.begin(), frames.end(),
                  [&](const Frame& f) { return pose_of(f).absent(); }))
    return {};
  const int markers = layout.joint_count();
  std::ostringstream out;
  out << "PathFileType\t4\t(X/Y/Z)\t" << file_name << "\n";
  out << "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame"
         "\tOrigNumFrames\n";
  std::ostringstream rate;
  put_number(rate, take.fps, 2);
  out << rate.str() << "\t" << rate.str() << "\t" << frames.size() << "\t" << markers << "\t"
      << (metres ? "m" : "mm") << "\t" << rate.str() << "\t1\t" << frames.size() << "\n";
  out << "Frame#\tTime";
  for (const std::string& joint : layout.joints) out << "\t" << joint << "\t\t";
  out << "\n\t";
  for (int m = 1; m <= markers; ++m) out << "\tX" << m << "\tY" << m << "\tZ" << m;
  out << "\n\n";
  const double scale = metres ? 1.0 : 1000.0;
  const int decimals = metres ? 6 : 3;
  int number = 0;
  for (const Frame& f : frames) {
    out << ++number << "\t";
    put_number(out, f.time_s, 6);
    const Pose& pose = pose_of(f);
    for (int j = 0; j < markers; ++j) {
      // A joint not tracked is a gap: empty fields, which OpenSim reads as a missing marker.
      const bool known = j < pose.joint_count() && pose.known(j);
      for (int c = 0; c < 3; ++c) {
        out << "\t";
        if (known) put_number(out, pose.position(c, j) * scale, decimals);
      }
    }
    out << "\n";
  }
  return out.str();
}

struct TrcReport {
  int takes = 0;
  int files = 0;
  int frames = 0;
  int persons_absent = 0;
};

TrcReport export_trc(const Study& study, const ExportRequest& request,
                     const std::optional<std::vector<Id>>& ids) {
  const bool metres = request.options.at("units") == "m";
  const std::vector<Take> takes = takes_to_export(study, ids);
  TrcReport report;
  write_export_folder(request.folder, {}, [&](const std::filesystem::path& folder) {
    std::set<std::string> stems;
    for (const Take& take : takes) {
      const Layout& layout = layout_by_name(take.layout);
      const std::vector<Frame> frames = study.frames(take.id);
      std::string stem = file_stem(take);
      if (!stems.insert(stem).second) stem += "-" + std::to_string(take.id);
      for (bool a : {true, false}) {
        const std::string name = stem + (a ? "_A.trc" : "_B.trc");
        std::string text;
        try {
          text = trc_text(take, layout, frames, a, name, metres);
        } catch (const StudyError& e) {
          throw StudyError("take '" + take.key + "', person " + (a ? "A" : "B") + ": " + e.what());
        }
        if (text.empty()) {
          ++report.persons_absent;
          continue;
        }
        OutputFile out(folder / name);
        out.write(text);
        out.close();
        ++report.files;
      }
      ++report.takes;
      report.frames += static_cast<int>(frames.size());
      report_progress(request.progress, report.takes, static_cast<int>(takes.size()));
    }
  });
  return report;
}

}  // namespace

Format trc_format() {
  Format f{"trc", "OpenSim TRC markers, one .trc per person per take", ".trc", "", {}, {}, {}};
  f.exporter = [](const Study& study, const ExportRequest& request,
                  const std::optional<std::vector<Id>>& takes) {
    const TrcReport r = export_trc(study, request, takes);
    std::ostringstream out;
    out << "exported " << r.files << " TRC files (" << request.options.at("units") << ") of "
        << r.takes << " takes, " << r.frames << " frames";
    std::ostringstream more;
    if (r.persons_absent) more << " (" << r.persons_absent << " persons never tracked: no file)";
    return ExportSummary{out.str(), more.str()};
  };
  f.export_options.push_back(
      {"units", "TRC: marker coordinates in millimetres (mm) or metres (m)", {"mm", "m"}});
  return f;
}

}  // namespace pairlab::formats
