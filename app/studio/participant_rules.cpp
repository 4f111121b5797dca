#include "app/studio/participant_rules.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>

namespace pairlab::studio {
namespace {
std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}
}  // namespace

bool is_iso_date(const std::string& text) {
  if (text.size() != 10 || text[4] != '-' || text[7] != '-') return false;
  for (std::size_t i : {0u, 1u, 2u, 3u, 5u, 6u, 8u, 9u}) {
    if (!std::isdigit(static_cast<unsigned char>(text[i]))) return false;
  }
  const int y = std::stoi(text.substr(0, 4));
  const unsigned m = static_cast<unsigned>(std::stoi(text.substr(5, 2)));
  const unsigned d = static_cast<unsigned>(std::stoi(text.substr(8, 2)));
  return std::chrono::year_month_day(std::chrono::year(y), std::chrono::month(m),
                                     std::chrono::day(d))
      .ok();
}

std::vector<std::string> participant_problems(const Participant& candidate,
                                              const std::vector<Participant>& existing) {
  std::vector<std::string> problems;
  const std::string& code = candidate.code;
  if (code.empty()) {
    problems.push_back("The code is empty; give a pseudonymous code such as P07.");
  } else if (std::any_of(code.begin(), code.end(),
                         [](unsigned char c) { return std::isspace(c) || std::iscntrl(c); })) {
    problems.push_back("The code '" + code + "' contains spaces; use letters and digits.");
  } else {
    for (const Participant& other : existing) {
      if (candidate.id != 0 && other.id == candidate.id) continue;
      if (lower(other.code) == lower(code)) {
        problems.push_back("The code '" + code + "' is already used by participant " + other.code +
                           ".");
        break;
      }
    }
  }
  if (!(candidate.height_m >= kMinHeightM && candidate.height_m <= kMaxHeightM)) {
    char text[160];
    std::snprintf(text, sizeof text, "The height %.2f m is outside %.1f-%.1f m.",
                  candidate.height_m, kMinHeightM, kMaxHeightM);
    problems.push_back(text);
  }
  if (!candidate.consent_date.empty() && !is_iso_date(candidate.consent_date)) {
    problems.push_back("The consent date '" + candidate.consent_date +
                       "' is not a date written yyyy-mm-dd.");
  }
  return problems;
}

}  // namespace pairlab::studio
