#include "app/cli/cli_util.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/cli/command.h"
#include "dataset/study_location.h"

namespace pairlab::cli {

Study open_study(const std::string& path, StudyAccess access) {
  // A location with a password is refused before anything repeats it; a server study
  // (postgresql://...) is checked by the server itself.
  if (!StudyLocation::parse(path).is_server() && !std::filesystem::exists(path)) {
    const std::string shown = printable_location(path);
    throw UsageError("no study file at '" + shown + "' (create one with: pairlab init " + shown +
                     ")");
  }
  return Study::open(path, access);
}

namespace {

std::string shown_value(const std::string& text) {
  // Bounded so a pasted paragraph does not become the error message.
  return "'" + (text.size() > 40 ? text.substr(0, 40) + "..." : text) + "'";
}

std::string number_text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

}  // namespace

CLI::Validator whole_number(std::int64_t lo, std::uint64_t hi) {
  const std::string bounds = std::to_string(lo) + ".." + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, bounds](std::string& text) -> std::string {
        const char* first = text.data();
        const char* last = text.data() + text.size();
        const std::string refused = shown_value(text) + " is not a whole number in " + bounds;
        if (text.empty()) return refused;
        if (text[0] == '-') {
          std::int64_t v = 0;
          const auto [end, error] = std::from_chars(first, last, v);
          if (error != std::errc{} || end != last || v < lo) return refused;
          text = std::to_string(v);
        } else {
          std::uint64_t v = 0;
          const auto [end, error] = std::from_chars(first, last, v);
          if (error != std::errc{} || end != last || v > hi) return refused;
          if (lo > 0 && v < static_cast<std::uint64_t>(lo)) return refused;
          text = std::to_string(v);
        }
        return {};
      },
      "INT in " + bounds, "whole_number");
}

CLI::Validator seed_number(int bits) {
  return whole_number(
      0, bits >= 64 ? std::numeric_limits<std::uint64_t>::max() : (std::uint64_t{1} << bits) - 1);
}

CLI::Validator real_number(double lo, double hi, bool above_lo) {
  const std::string bounds =
      (above_lo ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + "]";
  return CLI::Validator(
      [lo, hi, above_lo, bounds](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = text.empty() ? NAN : std::strtod(text.c_str(), &end);
        const bool read = !text.empty() && end == text.c_str() + text.size();
        if (!read || !std::isfinite(v)) return shown_value(text) + " is not a finite number";
        if (v < lo || v > hi || (above_lo && v == lo)) {
          return shown_value(text) + " is not in " + bounds;
        }
        return {};
      },
      "NUMBER in " + bounds, "real_number");
}

TextTable::TextTable(std::vector<std::string> header) {
  rows_.push_back(std::move(header));
}

void TextTable::add(std::vector<std::string> row) {
  rows_.push_back(std::move(row));
}

void TextTable::print(std::ostream& out) const {
  std::vector<std::size_t> width;
  for (const auto& row : rows_) {
    width.resize(std::max(width.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const auto& row = rows_[r];
    for (std::size_t c = 0; c < row.size(); ++c) {
      out << row[c];
      if (c + 1 < row.size()) out << std::string(width[c] - row[c].size() + 2, ' ');
    }
    out << "\n";
    if (r == 0) {
      std::size_t total = 0;
      for (std::size_t c = 0; c < width.size(); ++c)
        total += width[c] + (c + 1 < width.size() ? 2 : 0);
      out << std::string(total, '-') << "\n";
    }
  }
}

std::string format_fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace pairlab::cli
