#include "dataset/grid_summary.h"

#include <algorithm>
#include <map>

#include "dataset/study.h"

namespace pairlab {
namespace {

int handsRank(const HandCombination& hands) {
  const auto all = HandCombination::all();
  return static_cast<int>(std::find(all.begin(), all.end(), hands) - all.begin());
}

std::string code_of(const std::vector<Participant>& participants, Id id) {
  for (const Participant& p : participants) {
    if (p.id == id) return p.code;
  }
  return "?" + std::to_string(id);
}

}  // namespace

int StatusCounts::cells() const {
  int n = 0;
  for (int c : plan_cells) n += c;
  return n;
}

void StatusCounts::add(const StatusCounts& other) {
  for (std::size_t i = 0; i < plan_cells.size(); ++i) plan_cells[i] += other.plan_cells[i];
  takes += other.takes;
}

CellStatus GridCell::shown_status() const {
  for (CellStatus s : {CellStatus::Rejected, CellStatus::Recorded, CellStatus::Pending}) {
    if (counts.of(s) > 0) return s;
  }
  return counts.of(CellStatus::Accepted) > 0 ? CellStatus::Accepted : CellStatus::Pending;
}

std::vector<Condition> grid_order(std::vector<Condition> conditions) {
  std::stable_sort(conditions.begin(), conditions.end(),
                   [](const Condition& x, const Condition& y) {
                     const int hx = handsRank(x.hands), hy = handsRank(y.hands);
                     if (hx != hy) return hx < hy;
                     return static_cast<int>(x.height) < static_cast<int>(y.height);
                   });
  return conditions;
}

GridSummary summarize_grid(const std::vector<Participant>& participants,
                           const std::vector<Pairing>& pairings,
                           const std::vector<Condition>& conditions,
                           const std::vector<PlanCell>& cells, const std::vector<Take>& takes) {
  GridSummary g;
  g.columns = grid_order(conditions);
  std::map<Id, int> column_of;
  for (std::size_t c = 0; c < g.columns.size(); ++c)
    column_of[g.columns[c].id] = static_cast<int>(c);
  std::map<Id, int> row_of;
  for (const Pairing& p : pairings) {
    row_of[p.id] = static_cast<int>(g.rows.size());
    g.rows.push_back({p.id, code_of(participants, p.participant_a) + "\u2013" +
                                code_of(participants, p.participant_b)});
  }
  g.cells.assign(g.rows.size(), std::vector<GridCell>(g.columns.size()));

  std::map<Id, int> takes_of_cell;
  for (const Take& t : takes) {
    if (t.source == TakeSource::Generated || !t.plan_cell_id) continue;
    ++takes_of_cell[*t.plan_cell_id];
  }

  for (const auto& hands : HandCombination::all()) g.by_hands.push_back({hands.code(), {}});
  for (Height h : {Height::High, Height::Middle, Height::Low})
    g.by_height.push_back({height_code(h), {}});
  g.total.label = "all";

  std::map<Id, const Condition*> condition_by_id;
  for (const Condition& c : conditions) condition_by_id[c.id] = &c;

  std::vector<PlanCell> ordered = cells;
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const PlanCell& x, const PlanCell& y) { return x.position < y.position; });
  for (const PlanCell& cell : ordered) {
    StatusCounts one;
    one.plan_cells[static_cast<int>(cell.status)] = 1;
    if (auto it = takes_of_cell.find(cell.id); it != takes_of_cell.end()) one.takes = it->second;
    g.total.counts.add(one);
    if (auto c = condition_by_id.find(cell.condition_id); c != condition_by_id.end()) {
      g.by_hands[handsRank(c->second->hands)].counts.add(one);
      g.by_height[static_cast<int>(c->second->height)].counts.add(one);
    }
    auto r = row_of.find(cell.pairing_id);
    auto col = column_of.find(cell.condition_id);
    if (r == row_of.end() || col == column_of.end()) continue;
    GridCell& target = g.cells[r->second][col->second];
    target.counts.add(one);
    target.plan_cell_ids.push_back(cell.id);
  }
  for (const PlanCell& cell : cells) {
    auto c = condition_by_id.find(cell.condition_id);
    if (c == condition_by_id.end()) continue;
    ++g.coverage[handsRank(c->second->hands)][static_cast<int>(c->second->height)].planned_cells;
  }
  for (const Take& t : takes) {
    if (t.source == TakeSource::Generated || t.status != TakeStatus::Complete || !t.hands ||
        !t.height)
      continue;
    const int h = handsRank(*t.hands), v = static_cast<int>(*t.height);
    ++g.coverage[h][v].complete_takes;
    ++g.by_hands[h].complete_takes;
    ++g.by_height[v].complete_takes;
    ++g.total.complete_takes;
  }
  return g;
}

GridSummary summarize_grid(const Study& study) {
  return summarize_grid(study.participants(), study.pairings(), study.conditions(),
                        study.plan_cells(), study.takes());
}

}  // namespace pairlab
