// pairlab info STUDY: what is in a study, with the grid coverage as hands x heights.
#include <iostream>
#include <map>
#include <memory>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"

namespace pairlab::cli {
namespace {

void print_info(const Study& study, std::ostream& out) {
  const StudyInfo info = study.info();
  out << "study " << info.name << " (" << study.path().string() << ", schema "
      << info.schema_version << ")\n"
      << "sensor " << format_fixed(info.sensor_height_m, 2) << " m high, "
      << format_fixed(info.sensor_distance_m, 2) << " m from the performers\n";

  const auto participants = study.participants();
  const auto pairings = study.pairings();
  const auto cells = study.plan_cells();
  const auto takes = study.takes();
  out << participants.size() << " participants, " << pairings.size() << " pairings, "
      << cells.size() << " plan cells, " << takes.size() << " takes\n\n";

  // Coverage: complete takes against planned cells, per hand combination and height.
  std::map<Id, Condition> conditions;
  for (const auto& c : study.conditions()) conditions[c.id] = c;
  std::map<std::pair<std::string, std::string>, int> planned, recorded;
  for (const auto& cell : cells) {
    const Condition& c = conditions.at(cell.condition_id);
    ++planned[{c.hands.code(), height_code(c.height)}];
  }
  for (const auto& t : takes) {
    if (t.status != TakeStatus::Complete || !t.hands || !t.height) continue;
    ++recorded[{t.hands->code(), height_code(*t.height)}];
  }
  out << "grid coverage (complete takes / planned cells)\n";
  const std::vector<Height> heights = {Height::High, Height::Middle, Height::Low};
  TextTable grid({"hands", "high", "middle", "low", "total"});
  int all_recorded = 0, all_planned = 0;
  for (const auto& hands : HandCombination::all()) {
    std::vector<std::string> row = {hands.code()};
    int row_recorded = 0, row_planned = 0;
    for (Height h : heights) {
      const std::pair<std::string, std::string> key{hands.code(), height_code(h)};
      const int r = recorded[key], p = planned[key];
      row.push_back(std::to_string(r) + "/" + std::to_string(p));
      row_recorded += r;
      row_planned += p;
    }
    row.push_back(std::to_string(row_recorded) + "/" + std::to_string(row_planned));
    all_recorded += row_recorded;
    all_planned += row_planned;
    grid.add(std::move(row));
  }
  std::vector<std::string> total = {"total"};
  for (Height h : heights) {
    int r = 0, p = 0;
    for (const auto& hands : HandCombination::all()) {
      r += recorded[{hands.code(), height_code(h)}];
      p += planned[{hands.code(), height_code(h)}];
    }
    total.push_back(std::to_string(r) + "/" + std::to_string(p));
  }
  total.push_back(std::to_string(all_recorded) + "/" + std::to_string(all_planned));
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
  for (const auto& a : annotators) out << " " << a;
  out << "\n";
  const auto splits = study.splits();
  out << "splits:          " << (splits.empty() ? "none" : "");
  for (const auto& s : splits) {
    out << " " << s.name << " (" << s.train.size() << "/" << s.test.size() << ")";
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
