// The command line's parse: arbitrary argument vectors through the real command tree (every
// command's options as the program builds them), parse only: the commands' work is taken out.
// Whatever CLI11 accepts for a numeric option must be a number by PairLab's rule and must be
// the number the rule reads (no octal, no hex, no wrapped negative, no NaN).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "app/cli/command_tree.h"
#include "dataset/number_text.h"
#include "fuzz/targets.h"

namespace pairlab::fuzz {
namespace {

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "cli-flags: %s\n", what.c_str());
  std::abort();
}

// Thrown once the whole command line is parsed, validated and checked for requirements, before
// any command's callback: parse only. (Clearing the callbacks would free the variables the
// options write into: each command's callback owns them.)
struct Parsed {};

struct ParseOnlyTree {
  CLI::App root;
  std::vector<cli::CommandOption> options;
  ParseOnlyTree() {
    root.require_subcommand(1);
    cli::setup_commands(root);
    options = cli::all_options(root);
    root.parse_complete_callback([] { throw Parsed{}; });
  }
};

// `text`, accepted for option `o`, checked against the rule and against what CLI11 stored.
void check_accepted(const cli::CommandOption& o, const std::string& text) {
  const std::string name = cli::option_word(*o.option) + " " + shown_number_text(text);
  CLI::Validator* rule = cli::number_rule(*o.option);
  if (rule == nullptr) finding(name + ": a numeric option without the number rule");
  const bool whole = rule->get_name() == cli::kWholeNumberRule;
  std::string why;
  if (whole) {
    const bool negative = !text.empty() && text[0] == '-';
    if (negative ? !read_whole_number(text, &why) : !read_unsigned_number(text, &why)) {
      finding(name + " accepted though it " + why);
    }
  } else if (!read_real_number(text, &why)) {
    finding(name + " accepted though it " + why);
  }
}

void check_read_as_written(const cli::CommandOption& o, const std::string& text) {
  const std::string name = cli::option_word(*o.option) + " " + shown_number_text(text);
  if (cli::number_rule(*o.option)->get_name() == cli::kWholeNumberRule) {
    if (!text.empty() && text[0] == '-') {
      if (o.option->as<long long>() != *read_whole_number(text)) finding(name + " read otherwise");
    } else if (o.option->as<unsigned long long>() != *read_unsigned_number(text)) {
      finding(name + " read otherwise");
    }
    return;
  }
  const double cli = o.option->as<double>();
  const double rule = *read_real_number(text);
  // CLI11 reads through long double; the two may differ in the last place, never more.
  if (!std::isfinite(cli) || std::abs(cli - rule) > 1e-12 * std::max(1.0, std::abs(rule))) {
    finding(name + " read otherwise");
  }
}

}  // namespace

void cli_flags(const std::uint8_t* data, std::size_t size) {
  static ParseOnlyTree tree;
  // The bytes as arguments, one per NUL-separated piece.
  std::vector<std::string> args{"pairlab"};
  std::string piece;
  for (std::size_t i = 0; i < size && args.size() < 64; ++i) {
    if (data[i] == 0) {
      args.push_back(piece);
      piece.clear();
    } else {
      piece += static_cast<char>(data[i]);
    }
  }
  if (!piece.empty()) args.push_back(piece);
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  tree.root.clear();
  try {
    tree.root.parse(static_cast<int>(argv.size()), argv.data());
    finding("a command line ran past the parse");
  } catch (const Parsed&) {
  } catch (const CLI::Error&) {
    return;  // refused (or help asked for): nothing was accepted
  }
  for (const auto& o : tree.options) {
    if (!cli::takes_a_number(*o.option) || o.option->count() == 0) continue;
    for (const std::string& text : o.option->results()) {
      if (text.empty() && o.option->get_expected_min() == 0) continue;
      check_accepted(o, text);
      check_read_as_written(o, text);
    }
  }
}

}  // namespace pairlab::fuzz
