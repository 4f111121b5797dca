#include "app/cli/cli_util.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/cli/command.h"
#include "dataset/number_text.h"
#include "dataset/study_file.h"
#include "dataset/study_location.h"

namespace pairlab::cli {

Study open_study(const std::string& path, StudyAccess access) {
  // A location with a password is refused before anything repeats it; a server study
  // (postgresql://...) is checked by the server itself.
  if (!StudyLocation::parse(path).is_server() && !std::filesystem::exists(path)) {
    const std::string shown = printable_location(path);
    if (const std::string link = study_file::dangling_link_problem(path); !link.empty()) {
      throw UsageError(link);
    }
    throw UsageError("no study file at '" + shown + "' (create one with: pairlab init " + shown +
                     ")");
  }
  return Study::open(path, access);
}

namespace {

// The rule's reason, when it says more than "not a number" (a leading zero, hex, a '+').
std::string reason(const std::string& why) {
  if (why == "is not a number" || why == "is not a whole number") return "";
  return " (it " + why + ")";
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
        const std::string refused = shown_number_text(text) + " is not a whole number in " + bounds;
        std::string why;
        if (!text.empty() && text[0] == '-') {
          const auto v = read_whole_number(text, &why);
          if (!v) return refused + reason(why);
          if (*v < lo) return refused;
        } else {
          const auto v = read_unsigned_number(text, &why);
          if (!v) return refused + reason(why);
          if (*v > hi || (lo > 0 && *v < static_cast<std::uint64_t>(lo))) return refused;
        }
        return {};
      },
      "INT in " + bounds, kWholeNumberRule);
}

CLI::Validator real_number(double lo, double hi, bool above_lo) {
  const std::string bounds =
      (above_lo ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + "]";
  return CLI::Validator(
      [lo, hi, above_lo, bounds](std::string& text) -> std::string {
        std::string why;
        const auto v = read_real_number(text, &why);
        if (!v) return shown_number_text(text) + " is not a finite number" + reason(why);
        if (*v < lo || *v > hi || (above_lo && *v == lo)) {
          return shown_number_text(text) + " is not in " + bounds;
        }
        return {};
      },
      "NUMBER in " + bounds, kRealNumberRule);
}

std::string terminal_safe(const std::string& text) {
  std::string out;
  auto escape = [&out](unsigned char c) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "\\x%02x", c);
    out += hex;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const auto next = i + 1 < text.size() ? static_cast<unsigned char>(text[i + 1]) : 0;
    if (c < 0x20 || c == 0x7f) {
      escape(c);
    } else if (c == 0xc2 && next >= 0x80 && next <= 0x9f) {
      // A C1 control in UTF-8 (U+0080..U+009F: 0x9b is a one-byte ESC [ to many terminals).
      escape(c);
      escape(next);
      ++i;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

TextTable::TextTable(std::vector<std::string> header) {
  rows_.push_back(std::move(header));
}

void TextTable::add(std::vector<std::string> row) {
  // Cells hold what people stored (notes, names, keys): shown as the terminal cannot misread.
  for (auto& cell : row) cell = terminal_safe(cell);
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
