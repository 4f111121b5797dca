#include "formats/export_takes.h"

#include <cctype>

namespace pairlab::formats {

std::vector<Take> takes_to_export(const Study& study, const std::optional<std::vector<Id>>& ids) {
  if (ids) {
    std::vector<Take> takes;
    for (Id id : *ids) takes.push_back(study.take(id));
    return takes;
  }
  TakeFilter filter;
  filter.status = TakeStatus::Complete;
  return study.takes(filter);
}

std::map<Id, std::string> participant_codes(const Study& study) {
  std::map<Id, std::string> codes;
  for (const auto& p : study.participants()) codes[p.id] = p.code;
  return codes;
}

std::string file_stem(const Take& take) {
  return safe_name(take.key);
}

std::string safe_name(const std::string& name) {
  std::string stem = name;
  for (char& c : stem) {
    const auto u = static_cast<unsigned char>(c);
    if (!std::isalnum(u) && c != '-' && c != '_' && c != '.') c = '_';
  }
  if (stem.empty() || stem[0] == '.') stem = "take" + stem;  // never hidden, "." or ".."
  return stem;
}

}  // namespace pairlab::formats
