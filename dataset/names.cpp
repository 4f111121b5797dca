#include "dataset/names.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>

namespace pairlab {
namespace {

bool safe_char(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.';
}

// The text as it can be shown on one line: what is not printable ASCII becomes \xNN.
std::string shown(const std::string& text) {
  std::string out;
  for (std::size_t k = 0; k < text.size() && k < 40; ++k) {
    const auto c = static_cast<unsigned char>(text[k]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return text.size() > 40 ? out + "..." : out;
}

}  // namespace

std::optional<std::string> name_problem(const std::string& text, const std::string& what,
                                        std::size_t max_length) {
  if (text.empty()) return what + " is empty";
  if (text.size() > max_length) {
    return what + " '" + shown(text) + "' is longer than " + std::to_string(max_length) +
           " characters";
  }
  for (unsigned char c : text) {
    if (!safe_char(c)) {
      return what + " '" + shown(text) + "' may only use letters, digits, '_', '-' and '.' (not '" +
             shown(std::string(1, static_cast<char>(c))) + "')";
    }
  }
  if (text[0] == '.' || text[0] == '-') {
    return what + " '" + shown(text) + "' must not start with '" + text[0] + "'";
  }
  return std::nullopt;
}

std::optional<std::string> take_key_problem(const std::string& key) {
  if (key.empty()) return "a take needs a key";
  if (key.size() > kMaxTakeKeyLength) {
    return "take key '" + shown(key) + "' is longer than " + std::to_string(kMaxTakeKeyLength) +
           " characters";
  }
  for (unsigned char c : key) {
    if (c < 0x20 || c == 0x7f) {
      return "take key '" + shown(key) + "' holds a control character (" +
             shown(std::string(1, static_cast<char>(c))) + ")";
    }
  }
  if (key.front() == ' ' || key.back() == ' ') {
    return "take key '" + shown(key) + "' starts or ends with a space";
  }
  return std::nullopt;
}

bool same_ignoring_case(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

bool is_reserved_annotator(const std::string& name) {
  return same_ignoring_case(name, kSimulatorAnnotator) ||
         same_ignoring_case(name, kSuggestionAnnotator);
}

bool is_calendar_date(const std::string& text) {
  if (text.size() != 10 || text[4] != '-' || text[7] != '-') return false;
  for (std::size_t i : {0u, 1u, 2u, 3u, 5u, 6u, 8u, 9u}) {
    if (text[i] < '0' || text[i] > '9') return false;
  }
  const int y = std::stoi(text.substr(0, 4));
  const auto m = static_cast<unsigned>(std::stoi(text.substr(5, 2)));
  const auto d = static_cast<unsigned>(std::stoi(text.substr(8, 2)));
  return std::chrono::year_month_day(std::chrono::year(y), std::chrono::month(m),
                                     std::chrono::day(d))
      .ok();
}

std::vector<std::string> participant_problems(const Participant& p) {
  std::vector<std::string> problems;
  if (auto problem = name_problem(p.code, "participant code", kMaxParticipantCodeLength)) {
    problems.push_back(*problem);
  }
  if (!(p.height_m >= kMinBodyHeightM && p.height_m <= kMaxBodyHeightM)) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "participant %s: height %g m is not a body height in metres (%.1f to %.1f)",
                  shown(p.code).c_str(), p.height_m, kMinBodyHeightM, kMaxBodyHeightM);
    problems.push_back(text);
  }
  if (!p.consent_date.empty() && !is_calendar_date(p.consent_date)) {
    problems.push_back("participant " + shown(p.code) + ": consent date '" + shown(p.consent_date) +
                       "' is not a calendar date yyyy-mm-dd");
  }
  return problems;
}

std::vector<std::string> participant_problems(const Participant& candidate,
                                              const std::vector<Participant>& existing) {
  std::vector<std::string> problems = participant_problems(candidate);
  if (name_problem(candidate.code, "participant code", kMaxParticipantCodeLength)) return problems;
  for (const Participant& other : existing) {
    if (candidate.id != 0 && other.id == candidate.id) continue;
    if (!same_ignoring_case(other.code, candidate.code)) continue;
    problems.push_back(other.code == candidate.code
                           ? "participant code '" + candidate.code + "' already exists"
                           : "participant code '" + candidate.code + "' is already used by " +
                                 other.code + " (codes ignore case)");
    break;
  }
  return problems;
}

}  // namespace pairlab
