#include <cctype>
#include <cstdio>

#include "formats/ntu.h"

namespace pairlab::formats {

std::string NtuSampleName::text() const {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "S%03dC%03dP%03dR%03dA%03d", setup, camera, performer,
                replication, action);
  return buffer;
}

std::optional<NtuSampleName> parse_ntu_sample_name(const std::string& stem) {
  if (stem.size() != 20) return std::nullopt;
  const char letters[] = {'S', 'C', 'P', 'R', 'A'};
  int values[5] = {};
  for (int field = 0; field < 5; ++field) {
    const std::size_t at = static_cast<std::size_t>(field) * 4;
    if (stem[at] != letters[field]) return std::nullopt;
    for (std::size_t k = at + 1; k < at + 4; ++k) {
      if (!std::isdigit(static_cast<unsigned char>(stem[k]))) return std::nullopt;
      values[field] = values[field] * 10 + (stem[k] - '0');
    }
  }
  return NtuSampleName{values[0], values[1], values[2], values[3], values[4]};
}

std::optional<int> parse_ntu_action(const std::string& text) {
  std::size_t at = 0;
  if (!text.empty() && (text[0] == 'A' || text[0] == 'a')) at = 1;
  if (at >= text.size() || text.size() - at > 3) return std::nullopt;
  int value = 0;
  for (; at < text.size(); ++at) {
    if (!std::isdigit(static_cast<unsigned char>(text[at]))) return std::nullopt;
    value = value * 10 + (text[at] - '0');
  }
  if (value < 1) return std::nullopt;
  return value;
}

}  // namespace pairlab::formats
