// Changing a plan that exists: extending it for participants who joined after it was made, and
// re-planning the repetitions of its cells. Nothing recorded moves: a cell that is kept keeps
// its id, position and status (its takes keep their cell), new cells are appended after the
// last position, and only cells no take refers to are ever removed. See
// docs/decisions/2026-12-22-changing-a-plan.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dataset/plan.h"
#include "dataset/study.h"

namespace pairlab {

enum class PlanChangeKind {
  // Pairings for the participants not in the plan yet, by the plan's pairing rule, with the
  // 15 conditions x repetitions each, appended. The cells there are stay as they are.
  Extend,
  // The plan's pairings again with another number of repetitions (or total): cells the new
  // plan has and the old lacks are appended, cells without takes it lacks are removed; refused
  // when a cell it lacks has takes.
  Replan,
};

struct PlanUpdate {
  PlanChangeKind kind = PlanChangeKind::Extend;
  // Extend: the rule for the new pairings; empty: the plan's own (plan_pairing_rule).
  std::optional<PairingRule> pairing;
  // Extend: the new pairings' repetitions; Replan: every pairing's. Empty: the plan's most.
  std::optional<int> repetitions;
  // Replan: cells in the new plan (as `pairlab plan --total`); empty: the paper's 636 for the
  // paper's ring of 22 at 2 repetitions, else every pairing x condition x repetition.
  std::optional<int> total;
};

// What a plan change is computed from: a study's tables, or the studio's snapshot of them.
struct PlanState {
  std::vector<Participant> participants;  // by code
  std::vector<Pairing> pairings;
  std::vector<PlanCell> cells;
  std::vector<Take> takes;  // the takes with a plan cell are the ones that count
};
// Every take, generated ones included.
PlanState plan_state(const Study& study);

// The participants in the plan's pairings (those with cells), by code, and the others.
std::vector<Participant> planned_participants(const PlanState& state);
std::vector<Participant> participants_outside_plan(const PlanState& state);
// The rule the plan's pairings follow: all-pairs when each pair of its participants is paired
// once, the earlier code as A; else ring (what `pairlab plan` writes by default).
PairingRule plan_pairing_rule(const PlanState& state);
// The most repetitions of any cell; 0 without a plan.
int plan_repetitions(const PlanState& state);

struct PlanAddition {
  Id pairing_id = 0;     // an existing pairing, or 0 for
  int new_pairing = -1;  // an index into PlanChange::new_pairings
  Id condition_id = 0;
  int repetition = 1;
  int position = 0;
};

struct PlanChange {
  PlanChangeKind kind = PlanChangeKind::Extend;
  PairingRule pairing = PairingRule::Ring;  // Extend: the rule of the new pairings
  int repetitions = 0;
  std::vector<std::string> joining;             // Extend: codes of those who join
  std::vector<std::pair<Id, Id>> new_pairings;  // participant ids (A, B)
  std::vector<PlanAddition> added;              // in position order, after every kept cell
  std::vector<Id> removed;                      // cells without takes
  int kept = 0;                                 // cells left exactly as they were
  // One line: "extended the plan: P23 joins with 2 new pairings (ring), 60 cells appended at
  // positions 636-695 (up to 2 repetitions); the 636 cells before are unchanged".
  std::string summary() const;
};

// What `update` would do to the plan in `state`. StudyError (one line) when it cannot: no plan
// yet, nobody to extend by, an impossible rule, nothing would change, or cells that would go
// have takes (named, with their takes).
PlanChange plan_change(const PlanState& state, const PlanUpdate& update);

// plan_change on the study as it is, written in one transaction: all of it or nothing.
PlanChange update_plan(Study& study, const PlanUpdate& update);

}  // namespace pairlab
