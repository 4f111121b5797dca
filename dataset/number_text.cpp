#include "dataset/number_text.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace pairlab {
namespace {

bool digit(char c) {
  return c >= '0' && c <= '9';
}

// The digits of a whole number, after an optional '-': what is wrong with them, or "".
std::string digits_problem(std::string_view digits) {
  if (digits.empty()) return "is not a number";
  if (digits.size() > 1 && digits[0] == '0') {
    if (digits[1] == 'x' || digits[1] == 'X') return "is hexadecimal; write it in decimal";
    bool all_digits = true;
    for (char c : digits) all_digits = all_digits && digit(c);
    if (all_digits) return "has a leading zero (octal in some programs); write it without";
  }
  for (char c : digits) {
    if (!digit(c)) return "is not a whole number";
  }
  return {};
}

std::string sign_problem(std::string_view text) {
  if (text.empty()) return "is empty, not a number";
  if (text[0] == '+') return "has a '+'; write the number alone";
  if (std::isspace(static_cast<unsigned char>(text.front())) ||
      std::isspace(static_cast<unsigned char>(text.back()))) {
    return "has spaces around it";
  }
  return {};
}

std::string_view unsigned_part(std::string_view text) {
  return !text.empty() && text[0] == '-' ? text.substr(1) : text;
}

template <typename T>
std::optional<T> whole_value(std::string_view text, std::string* problem) {
  std::string why = whole_number_problem(text);
  if (why.empty()) {
    T value{};
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error == std::errc{} && end == text.data() + text.size()) return value;
    why = text[0] == '-' ? (std::is_signed_v<T> ? "is too small" : "is negative") : "is too large";
  }
  if (problem != nullptr) *problem = why;
  return std::nullopt;
}

}  // namespace

std::string whole_number_problem(std::string_view text) {
  if (std::string sign = sign_problem(text); !sign.empty()) return sign;
  return digits_problem(unsigned_part(text));
}

std::string real_number_problem(std::string_view text) {
  if (std::string sign = sign_problem(text); !sign.empty()) return sign;
  const std::string_view body = unsigned_part(text);
  if (body.empty()) return "is not a number";
  std::size_t i = 0;
  while (i < body.size() && digit(body[i])) ++i;
  const std::string_view whole = body.substr(0, i);
  if (whole.size() > 1 && whole[0] == '0') {
    return "has a leading zero (octal in some programs); write it without";
  }
  if (whole == "0" && i < body.size() && (body[i] == 'x' || body[i] == 'X')) {
    return "is hexadecimal; write it in decimal";
  }
  std::size_t fraction = 0;
  if (i < body.size() && body[i] == '.') {
    ++i;
    while (i < body.size() && digit(body[i])) ++i, ++fraction;
  }
  if (whole.empty() && fraction == 0) return "is not a number";
  if (i < body.size() && (body[i] == 'e' || body[i] == 'E')) {
    ++i;
    if (i < body.size() && (body[i] == '-' || body[i] == '+')) ++i;
    std::size_t exponent = 0;
    while (i < body.size() && digit(body[i])) ++i, ++exponent;
    if (exponent == 0) return "is not a number";
  }
  if (i != body.size()) return "is not a number";
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range) {
    // from_chars also says out of range for a value too close to zero; that one reads as 0 or
    // a subnormal, which no PairLab quantity needs to tell apart from 0, so refuse both alike.
    return "is too large or too small a number";
  }
  if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(value)) {
    return "is not a finite number";
  }
  return {};
}

std::optional<std::int64_t> read_whole_number(std::string_view text, std::string* problem) {
  return whole_value<std::int64_t>(text, problem);
}

std::optional<std::uint64_t> read_unsigned_number(std::string_view text, std::string* problem) {
  return whole_value<std::uint64_t>(text, problem);
}

std::optional<double> read_real_number(std::string_view text, std::string* problem) {
  std::string why = real_number_problem(text);
  if (why.empty()) {
    double value = 0;
    std::from_chars(text.data(), text.data() + text.size(), value);
    return value;
  }
  if (problem != nullptr) *problem = why;
  return std::nullopt;
}

std::string shown_number_text(std::string_view text) {
  constexpr std::size_t kShown = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      out += escaped;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (text.size() > kShown) out += "...";
  return out + "'";
}

}  // namespace pairlab
