// PairLab's one rule for a number written as text, wherever it comes from: a command-line
// flag, a CSV cell, an ELAN time, an NTU count, a virtual-Kinect option. Library readers
// (strtol, stoi, CLI11, istream) each have their own idea: octal for a leading zero, hex for
// 0x, "5abc" read as 5, NaN and infinity as numbers, "-1" as 2^64-1 in an unsigned. A number a
// person typed means what it looks like in decimal, or it is refused with the reason.
//
// The rule (docs/cli.md, "Numbers"):
//   whole number  [-]digits            no '+', no leading zero ("0" itself is fine), no spaces
//   real number   [-]digits[.digits][e[-|+]digits] or [-].digits...   the same, and finite
// Whatever the reader, the text must be entirely the number.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace pairlab {

// Why `text` is not a whole number under the rule, or "" when it is one (range aside).
std::string whole_number_problem(std::string_view text);
// Why `text` is not a real number under the rule (finite included), or "".
std::string real_number_problem(std::string_view text);

// The value, or nullopt with `problem` (when given) saying why: the rule above, or "is too
// large" / "is too small" when it does not fit the type.
std::optional<std::int64_t> read_whole_number(std::string_view text,
                                              std::string* problem = nullptr);
std::optional<std::uint64_t> read_unsigned_number(std::string_view text,
                                                  std::string* problem = nullptr);
std::optional<double> read_real_number(std::string_view text, std::string* problem = nullptr);

// `text` as a message shows it: quoted, control characters escaped, cut at 40 characters, so
// a refused value can never garble a terminal or hide in a blank.
std::string shown_number_text(std::string_view text);

}  // namespace pairlab
