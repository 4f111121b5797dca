// NTU RGB+D export (ntu.h).
#include <set>
#include <sstream>

#include "dataset/csv.h"
#include "dataset/export_folder.h"
#include "dataset/output_file.h"
#include "formats/export_takes.h"
#include "formats/ntu.h"
#include "formats/ntu_file.h"

namespace pairlab::formats {

NtuExportReport export_ntu(const Study& study, const std::filesystem::path& folder,
                           const std::optional<std::vector<Id>>& ids, const Progress& progress) {
  const std::vector<Take> takes = takes_to_export(study, ids);
  for (const Take& t : takes) {
    if (t.layout != "kinect_v2") {
      throw StudyError("take '" + t.key + "' uses the " + t.layout +
                       " layout; NTU RGB+D files hold kinect_v2 skeletons only");
    }
  }
  const auto codes = participant_codes(study);
  NtuExportReport report;
  write_export_folder(folder, {}, [&](const std::filesystem::path& out_folder) {
    CsvWriter manifest(out_folder / kNtuManifest);
    for (const char* column :
         {"file", "take", "participant_a", "participant_b", "fps", "hands", "height", "source"}) {
      manifest.field(std::string_view(column));
    }
    manifest.end_row();
    std::set<std::string> names;
    for (const Take& t : takes) {
      std::string stem = file_stem(t);
      if (!names.insert(stem).second) {
        stem += "-" + std::to_string(t.id);
        names.insert(stem);
      }
      const std::string name = stem + ".skeleton";
      OutputFile out(out_folder / name);
      const std::vector<Frame> frames = study.frames(t.id);
      std::ostringstream text;
      text << frames.size() << '\n';
      for (const Frame& f : frames) {
        NtuFrame frame;
        if (!f.a.absent()) frame.bodies.push_back({kNtuBodyA, f.a});
        if (!f.b.absent()) frame.bodies.push_back({kNtuBodyB, f.b});
        write_ntu_frame(text, frame);
        if (text.tellp() > (1 << 20)) {  // the file in pieces: a long take is not held twice
          out.write(text.str());
          text.str({});
        }
      }
      out.write(text.str());
      out.close();
      manifest.field(std::string_view(name));
      manifest.field(std::string_view(t.key));
      manifest.field(std::string_view(codes.at(t.participant_a)));
      manifest.field(std::string_view(codes.at(t.participant_b)));
      manifest.field(t.fps);
      t.hands ? manifest.field(std::string_view(t.hands->code())) : manifest.empty();
      t.height ? manifest.field(std::string_view(height_code(*t.height))) : manifest.empty();
      manifest.field(std::string_view(csv_source_text(t)));
      manifest.end_row();
      ++report.takes;
      report.frames += static_cast<int>(frames.size());
      report_progress(progress, report.takes, static_cast<int>(takes.size()));
    }
    manifest.close();
  });
  return report;
}

}  // namespace pairlab::formats
