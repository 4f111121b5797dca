#include "app/studio/participant_rules.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "dataset/names.h"

namespace pairlab::studio {
namespace {
std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}
}  // namespace

std::vector<std::string> participant_problems(const Participant& candidate,
                                              const std::vector<Participant>& existing) {
  // The store's rule first: the dialog never offers what the store would refuse.
  std::vector<std::string> problems = pairlab::participant_problems(candidate);
  const std::string& code = candidate.code;
  if (!name_problem(code, "participant code", kMaxParticipantCodeLength)) {
    for (const Participant& other : existing) {
      if (candidate.id != 0 && other.id == candidate.id) continue;
      if (lower(other.code) == lower(code)) {
        problems.push_back("The code '" + code + "' is already used by participant " + other.code +
                           ".");
        break;
      }
    }
  }
  const bool storable =
      candidate.height_m > kMinBodyHeightM && candidate.height_m < kMaxBodyHeightM;
  if (storable && !(candidate.height_m >= kMinHeightM && candidate.height_m <= kMaxHeightM)) {
    char text[160];
    std::snprintf(text, sizeof text, "The height %.2f m is outside %.1f-%.1f m.",
                  candidate.height_m, kMinHeightM, kMaxHeightM);
    problems.push_back(text);
  }
  return problems;
}

}  // namespace pairlab::studio
