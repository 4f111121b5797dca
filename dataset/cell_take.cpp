#include "dataset/cell_take.h"

namespace pairlab {

CellPeople cell_people(const Study& study, Id cell_id) {
  CellPeople c;
  c.cell = study.plan_cell(cell_id);
  const Pairing pairing = study.pairing(c.cell.pairing_id);
  c.a = study.participant(pairing.participant_a);
  c.b = study.participant(pairing.participant_b);
  c.condition = study.condition(c.cell.condition_id);
  return c;
}

std::string cell_take_key(const CellPeople& c, int attempt) {
  return c.a.code + "-" + c.b.code + "-" + c.condition.code() + "-r" +
         std::to_string(c.cell.repetition) + "-t" + std::to_string(attempt);
}

int next_attempt(const Study& study, Id cell_id) {
  return static_cast<int>(study.takes_of_cell(cell_id).size()) + 1;
}

std::string free_take_key(const Study& study, const std::string& base) {
  std::string key = base;
  for (int n = 2; study.find_take(key); ++n) key = base + "-" + std::to_string(n);
  return key;
}

namespace {

Take of_people(const CellPeople& c) {
  Take take;
  take.participant_a = c.a.id;
  take.participant_b = c.b.id;
  take.hands = c.condition.hands;
  take.height = c.condition.height;
  return take;
}

}  // namespace

Take cell_take(const Study& study, const CellPeople& c) {
  Take take = of_people(c);
  take.plan_cell_id = c.cell.id;
  take.key = free_take_key(study, cell_take_key(c, next_attempt(study, c.cell.id)));
  return take;
}

Take live_partner_take(const CellPeople& c, Id model_id) {
  Take take = of_people(c);
  take.key = cell_take_key(c, 1) + "-live-m" + std::to_string(model_id);
  return take;
}

std::optional<std::string> cell_status_change_problem(CellStatus from, CellStatus to) {
  if (from == to) return std::nullopt;
  const std::string move = cell_status_code(from) + " to " + cell_status_code(to);
  const bool verdict = to == CellStatus::Accepted || to == CellStatus::Rejected;
  switch (from) {
    case CellStatus::Pending:
      return std::nullopt;  // recorded, or a verdict on an interrupted take
    case CellStatus::Recorded:
      if (verdict) return std::nullopt;
      return "a recorded cell stays recorded (" + move + "): its take is kept";
    case CellStatus::Accepted:
    case CellStatus::Rejected:
      if (!verdict) return std::nullopt;  // the verdict undone
      return "a reviewed cell's verdict is undone before it is given again (" + move + ")";
  }
  return std::nullopt;
}

}  // namespace pairlab
