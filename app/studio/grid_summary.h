// The plan as a matrix: one row per pairing ("P01–P02"), one column per condition in grid order
// (RR-high RR-middle RR-low RL-high ... BB-low), each cell the repetitions of that pairing and
// condition with their statuses and recorded takes; plus totals per hand combination and per
// height. Pure C++ over the library's types, so the counts are tested without widgets.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dataset/types.h"

namespace pairlab::studio {

struct StatusCounts {
  std::array<int, 4> plan_cells{};  // indexed by CellStatus
  int takes = 0;                    // recorded or imported takes of those cells (retakes count)
  int of(CellStatus status) const { return plan_cells[static_cast<int>(status)]; }
  int cells() const;
  void add(const StatusCounts& other);
};

struct GridCell {
  StatusCounts counts;
  std::vector<Id> plan_cell_ids;  // repetitions, in plan order
  bool planned() const { return !plan_cell_ids.empty(); }
  // The colour of the cell: its least finished repetition, in the order
  // rejected (needs a retake) > pending > recorded (needs review) > accepted.
  CellStatus shown_status() const;
};

struct GridRow {
  Id pairing_id = 0;
  std::string label;  // "P01–P02"
};

struct GridTotal {
  std::string label;  // "RR", "high", "all"
  StatusCounts counts;
};

struct GridSummary {
  std::vector<Condition> columns;
  std::vector<GridRow> rows;
  std::vector<std::vector<GridCell>> cells;  // [row][column]
  std::vector<GridTotal> by_hands;           // RR RL LR LL BB
  std::vector<GridTotal> by_height;          // high middle low
  GridTotal total;
};

// Conditions sorted into grid order (hands RR RL LR LL BB, then heights high middle low).
std::vector<Condition> grid_order(std::vector<Condition> conditions);

// Generated takes are not counted (they belong to models, not to the plan). Plan cells or takes
// pointing at unknown pairings or conditions are left out of the matrix but kept in the totals.
GridSummary summarize_grid(const std::vector<Participant>& participants,
                           const std::vector<Pairing>& pairings,
                           const std::vector<Condition>& conditions,
                           const std::vector<PlanCell>& cells, const std::vector<Take>& takes);

}  // namespace pairlab::studio
