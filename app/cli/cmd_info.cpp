// pairlab info STUDY: what is in a study, with the grid coverage as hands x heights.
#include <array>
#include <iostream>
#include <map>
#include <memory>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "dataset/grid_summary.h"
#include "dataset/study_location.h"

namespace pairlab::cli {
namespace {

void print_info(const Study& study, std::ostream& out) {
  StudyInfo info = study.info();
  info.name = terminal_safe(info.name);  // stored text, shown as a terminal cannot misread it
  out << "study " << info.name << " (" << printable_location(study.path().string()) << ", schema "
      << info.schema_version << ")\n"
      << "sensor " << format_fixed(info.sensor_height_m, 2) << " m high, "
      << format_fixed(info.sensor_distance_m, 2) << " m from the performers\n";

  const auto participants = study.participants();
  const auto pairings = study.pairings();
  const auto cells = study.plan_cells();
  const auto takes = study.takes();
  out << participants.size() << " participants, " << pairings.size() << " pairings, "
      << cells.size() << " plan cells, " << takes.size() << " takes\n\n";

  // Coverage: the same summary as the studio's Grid page (dataset/grid_summary.h).
  const GridSummary summary =
      summarize_grid(participants, pairings, study.conditions(), cells, takes);
  out << "grid coverage (complete takes / planned cells)\n";
  auto ratio = [](int r, int p) { return std::to_string(r) + "/" + std::to_string(p); };
  TextTable grid({"hands", "high", "middle", "low", "total"});
  std::array<Coverage, 3> by_height{};
  Coverage all;
  const auto hands = HandCombination::all();
  for (std::size_t h = 0; h < hands.size(); ++h) {
    std::vector<std::string> row = {hands[h].code()};
    Coverage row_total;
    for (std::size_t v = 0; v < 3; ++v) {
      const Coverage& c = summary.coverage[h][v];
      row.push_back(ratio(c.complete_takes, c.planned_cells));
      for (Coverage* sum : {&row_total, &by_height[v], &all}) {
        sum->complete_takes += c.complete_takes;
        sum->planned_cells += c.planned_cells;
      }
    }
    row.push_back(ratio(row_total.complete_takes, row_total.planned_cells));
    grid.add(std::move(row));
  }
  std::vector<std::string> total = {"total"};
  for (const Coverage& c : by_height) total.push_back(ratio(c.complete_takes, c.planned_cells));
  total.push_back(ratio(all.complete_takes, all.planned_cells));
  grid.add(std::move(total));
  grid.print(out);

  std::map<std::string, int> by_status, by_source, cells_by_status;
  for (const auto& t : takes) {
    ++by_status[take_status_code(t.status)];
    ++by_source[take_source_code(t.source)];
  }
  for (const auto& cell : cells) ++cells_by_status[cell_status_code(cell.status)];
  auto print_counts = [&out](const char* title, const std::map<std::string, int>& counts) {
    out << title;
    if (counts.empty()) out << " none";
    for (const auto& [name, n] : counts) out << "  " << name << " " << n;
    out << "\n";
  };
  out << "\n";
  print_counts("takes by status:", by_status);
  print_counts("takes by source:", by_source);
  print_counts("plan cells:     ", cells_by_status);
  const auto annotators = study.annotators();
  out << "annotators:      " << (annotators.empty() ? "none" : "");
  for (const auto& a : annotators) out << " " << terminal_safe(a);
  out << "\n";
  const auto splits = study.splits();
  out << "splits:          " << (splits.empty() ? "none" : "");
  for (const auto& s : splits) {
    out << " " << terminal_safe(s.name) << " (" << s.train.size() << "/" << s.test.size() << ")";
  }
  out << "\n";
}

void register_info(CLI::App& root) {
  auto* cmd = root.add_subcommand("info", "Summarise a study: grid coverage, takes by status");
  auto path = std::make_shared<std::string>();
  cmd->add_option("study", *path, "Study file")->required();
  cmd->callback([path] { print_info(open_study(*path, StudyAccess::ReadOnly), std::cout); });
}

}  // namespace
PAIRLAB_COMMAND(register_info);
}  // namespace pairlab::cli
