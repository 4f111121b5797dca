// The plan as a matrix: one row per pairing ("P01–P02"), one column per condition in grid order
// (RR-high RR-middle RR-low RL-high ... BB-low), each cell the repetitions of that pairing and
// condition with their statuses and recorded takes; plus totals per hand combination and per
// height; and the coverage (complete takes against planned cells per hand combination x height)
// that `pairlab info` prints and the Grid page's totals show: one rule for both.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dataset/types.h"

namespace pairlab {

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
  // The colour of the cell: the most urgent work among its repetitions, in the order
  // rejected (needs a retake) > recorded (needs review) > pending (needs recording) >
  // accepted (done), so a cell is green only when every repetition is accepted.
  CellStatus shown_status() const;
};

struct GridRow {
  Id pairing_id = 0;
  std::string label;  // "P01–P02"
};

struct GridTotal {
  std::string label;  // "RR", "high", "all"
  StatusCounts counts;
  // Complete takes (recorded or imported, with or without a plan cell) of this hand
  // combination / height: what coverage counts against counts.cells().
  int complete_takes = 0;
};

// Complete takes against planned cells for one hand combination x height.
struct Coverage {
  int complete_takes = 0;
  int planned_cells = 0;
};

struct GridSummary {
  std::vector<Condition> columns;
  std::vector<GridRow> rows;
  std::vector<std::vector<GridCell>> cells;  // [row][column]
  std::vector<GridTotal> by_hands;           // RR RL LR LL BB
  std::vector<GridTotal> by_height;          // high middle low
  GridTotal total;
  std::array<std::array<Coverage, 3>, 5> coverage{};  // [RR RL LR LL BB][high middle low]
};

// Conditions sorted into grid order (hands RR RL LR LL BB, then heights high middle low).
std::vector<Condition> grid_order(std::vector<Condition> conditions);

// The study's tables in one summary (reads participants, pairings, conditions, cells, takes).
class Study;
GridSummary summarize_grid(const Study& study);

// Generated takes are not counted (they belong to models, not to the plan). Plan cells or takes
// pointing at unknown pairings or conditions are left out of the matrix but kept in the totals.
GridSummary summarize_grid(const std::vector<Participant>& participants,
                           const std::vector<Pairing>& pairings,
                           const std::vector<Condition>& conditions,
                           const std::vector<PlanCell>& cells, const std::vector<Take>& takes);

}  // namespace pairlab
