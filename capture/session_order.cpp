#include "capture/session_order.h"

#include <random>
#include <sstream>

#include "capture/session.h"
#include "dataset/number_text.h"

namespace pairlab::capture {

std::vector<Id> shuffled_cells(std::vector<Id> cells, unsigned seed) {
  std::mt19937 rng(seed);
  // Unbiased draw in [0, n) by rejection; std::uniform_int_distribution differs between
  // standard libraries, which would make a stored seed mean different orders.
  auto draw = [&](std::uint32_t n) {
    const std::uint32_t limit = std::mt19937::max() - (std::mt19937::max() % n);
    std::uint32_t value;
    do {
      value = static_cast<std::uint32_t>(rng());
    } while (value >= limit);
    return value % n;
  };
  for (std::size_t i = cells.size(); i > 1; --i) {
    const std::size_t j = draw(static_cast<std::uint32_t>(i));
    std::swap(cells[i - 1], cells[j]);
  }
  return cells;
}

std::set<Id> skipped_cells(const Study& study) {
  std::set<Id> skipped;
  for (const Pairing& pairing : study.pairings()) {
    const std::string key = session_setting_key(pairing.id, "skipped");
    const auto stored = study.setting(key);
    if (!stored) continue;
    try {
      for (Id cell : split_ids(*stored, key)) skipped.insert(cell);
    } catch (const SessionError&) {
      continue;
    }
  }
  return skipped;
}

std::string join_ids(const std::vector<Id>& ids) {
  std::string out;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (i > 0) out += ",";
    out += std::to_string(ids[i]);
  }
  return out;
}

std::vector<Id> split_ids(const std::string& text, const std::string& what) {
  std::vector<Id> ids;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    if (item.empty()) continue;
    const auto value = read_whole_number(item);
    if (!value || *value <= 0) {
      throw SessionError("study setting " + what + " holds '" + text +
                         "', not a list of ids (at '" + item + "')");
    }
    ids.push_back(*value);
  }
  return ids;
}

std::string session_setting_key(Id pairing_id, const std::string& name) {
  return "session/" + std::to_string(pairing_id) + "/" + name;
}

}  // namespace pairlab::capture
