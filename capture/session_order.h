// The order in which a session walks a pairing's plan cells, and the session progress kept in
// the study's settings (keys session/<pairing>/...). Shuffling is our own Fisher-Yates over
// std::mt19937 so the same seed gives the same order with any standard library.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dataset/study.h"
#include "dataset/types.h"

namespace pairlab::capture {

std::vector<Id> shuffled_cells(std::vector<Id> cells, unsigned seed);

std::string join_ids(const std::vector<Id>& ids);
// Throws SessionError naming `what` when the text is not a comma-separated list of ids.
std::vector<Id> split_ids(const std::string& text, const std::string& what);

std::string session_setting_key(Id pairing_id, const std::string& name);

// The plan cells sessions skipped (and did not undo), over every pairing of the study
// (session/<pairing>/skipped): such a cell stays pending in the plan, but to the people reading
// the plan it is skipped, not waiting. A malformed stored list counts as none.
std::set<Id> skipped_cells(const Study& study);

}  // namespace pairlab::capture
