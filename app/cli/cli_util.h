// Small helpers the sub-commands share: opening the study named on the command line, and
// printing aligned text tables.
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "dataset/study.h"

namespace pairlab::cli {

// Opens an existing study; the error names the file. Commands that only read pass ReadOnly:
// they then work on read-only media and never wait for, or get in the way of, a writer.
Study open_study(const std::string& path, StudyAccess access = StudyAccess::ReadWrite);

template <typename T>
struct detail_number_type {
  using type = T;
};
template <typename T>
struct detail_number_type<std::optional<T>> {
  using type = T;
};

// Every numeric option of every command is added with number_option: its text is read by
// PairLab's one number rule (dataset/number_text.h: decimal, no leading zero, no hex, no '+',
// finite, entirely the number) and refused outside [lo, hi], the message naming the value and the
// bounds. CLI11 alone reads "010" as octal, "0x10" as hex, "-1" into an unsigned as 2^64-1 and
// lets NaN through every range; what the rule accepts CLI11 then reads as it looks. A test walks
// the command tree and fails for any numeric option added another way (NumericFlagsTest).

// The validators number_option attaches, by these names, for the tests that walk the tree.
inline constexpr const char* kWholeNumberRule = "whole_number";
inline constexpr const char* kRealNumberRule = "real_number";
CLI::Validator whole_number(std::int64_t lo, std::uint64_t hi);
CLI::Validator real_number(double lo, double hi, bool above_lo = false);

// Whole numbers: T is an integer type (or std::optional of one); the bounds are clamped to T's.
template <typename T>
requires std::is_integral_v<typename detail_number_type<T>::type> CLI::Option* number_option(
    CLI::App* cmd, const std::string& name, T& value, const std::string& description,
    std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
    std::uint64_t hi = std::numeric_limits<std::uint64_t>::max()) {
  using N = typename detail_number_type<T>::type;
  static_assert(!std::is_same_v<N, bool>, "number_option: a flag is not a number");
  // Never wider than the variable holds: CLI11 would refuse or wrap what the rule let through.
  const auto type_lo = static_cast<std::int64_t>(std::numeric_limits<N>::min());
  const auto type_hi = static_cast<std::uint64_t>(std::numeric_limits<N>::max());
  return cmd->add_option(name, value, description)
      ->check(whole_number(std::max(lo, type_lo), std::min(hi, type_hi)), kWholeNumberRule);
}

// Real numbers: T is float or double (or std::optional of one); finite, lo <= x <= hi (lo < x
// when `above_lo`).
template <typename T>
requires std::is_floating_point_v<typename detail_number_type<T>::type> CLI::Option* number_option(
    CLI::App* cmd, const std::string& name, T& value, const std::string& description, double lo,
    double hi, bool above_lo = false) {
  return cmd->add_option(name, value, description)
      ->check(real_number(lo, hi, above_lo), kRealNumberRule);
}

// A stored name or free text (a study, split or condition name, a participant's note) as a
// terminal shows it: control characters and ESC sequences escaped as \xNN, so text someone
// stored cannot move the cursor, recolour the screen or fake another line of output.
std::string terminal_safe(const std::string& text);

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
