// Small helpers the sub-commands share: opening the study named on the command line, and
// printing aligned text tables.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "dataset/study.h"

namespace pairlab::cli {

// Opens an existing study; the error names the file. Commands that only read pass ReadOnly:
// they then work on read-only media and never wait for, or get in the way of, a writer.
Study open_study(const std::string& path, StudyAccess access = StudyAccess::ReadWrite);

// Numeric flag checks. CLI11 alone reads "-1" into an unsigned as 2^64-1, clamps
// 18446744073709551616, reads "010" as octal and lets NaN through every range; these read the
// text as a decimal number, refuse what is out of [lo, hi] naming the bounds, and hand CLI11 the
// number in its plain decimal spelling.
CLI::Validator whole_number(std::int64_t lo,
                            std::uint64_t hi = std::numeric_limits<std::int64_t>::max());
// A seed: any whole number an unsigned of `bits` holds.
CLI::Validator seed_number(int bits = 32);
// Finite, and lo <= x <= hi (lo < x when `above_lo`).
CLI::Validator real_number(double lo, double hi, bool above_lo = false);

// A plain text table: the first row is the header; columns are padded to their widest cell.
class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header);
  void add(std::vector<std::string> row);
  void print(std::ostream& out) const;

 private:
  std::vector<std::vector<std::string>> rows_;
};

std::string format_fixed(double value, int decimals);

}  // namespace pairlab::cli
