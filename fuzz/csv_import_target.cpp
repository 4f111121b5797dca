#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "dataset/csv.h"
#include "dataset/plausibility.h"
#include "fuzz/scratch_study.h"
#include "fuzz/targets.h"

namespace pairlab::fuzz {

void csv_import(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path scratch = scratch_folder("csv") / "input";
  const std::filesystem::path folder = scratch / "csv";
  std::filesystem::remove_all(scratch);
  std::filesystem::create_directories(folder);
  // Only the format's file names: a section cannot write elsewhere.
  std::size_t at = text.rfind("### ", 0) == 0 ? 0 : text.find("\n### ");
  while (at != std::string::npos) {
    const std::size_t name_start = at + (text[at] == '\n' ? 5 : 4);
    const std::size_t name_end = text.find('\n', name_start);
    const std::string name = text.substr(name_start, name_end - name_start);
    const std::size_t body = name_end == std::string::npos ? text.size() : name_end + 1;
    const std::size_t next = text.find("\n### ", body);
    if (name == "takes.csv" || name == "frames.csv" || name == "annotations.csv" ||
        name == "participants.csv") {
      std::ofstream(folder / name, std::ios::binary)
          << text.substr(body, (next == std::string::npos ? text.size() : next + 1) - body);
    }
    at = next;
  }
  Study study = Study::create(scratch / "s.pairlab", StudyInfo{});
  try {
    (void)import_csv(study, folder);
  } catch (const StudyError&) {  // CsvError is one
    return;
  }
  // Accepted: then nothing it stored may be a value no sensor gives (dataset/plausibility.h).
  for (const Take& take : study.takes()) {
    if (!frame_rate_problem(take.fps).empty()) std::abort();
    const Layout& layout = layout_by_name(take.layout);
    std::optional<double> previous;
    for (const Frame& f : study.frames(take.id)) {
      if (!frame_problem(f.time_s, previous, f.a, f.b, layout).empty()) std::abort();
      previous = f.time_s;
    }
  }
}

}  // namespace pairlab::fuzz
