// pairlab: the command line. Every error is one line on stderr, `pairlab: <what, where>`, and
// an exit code that says whose failure it was (failure_report.h, docs/cli.md): 1 refused input,
// 2 usage, 3 disk, 4 server, 5 device, 70 a bug in PairLab; 0 otherwise.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "app/cli/command.h"
#include "app/cli/failure_report.h"
#include "schema/version.h"

namespace pairlab::cli {
namespace {

constexpr int kUsage = kExitUsage;

// A message as one line: a newline or control character a user typed (a name, a file name)
// cannot split the error or hide its end.
std::string one_line(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if (c == '\n' || c == '\r') {
      if (!out.empty() && out.back() != ' ') out += ' ';
    } else if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// The sub-commands that parsed, deepest last ("participants add").
std::vector<CLI::App*> parsed_chain(CLI::App& root) {
  std::vector<CLI::App*> chain{&root};
  for (;;) {
    const auto subs = chain.back()->get_subcommands();
    if (subs.empty()) break;
    chain.push_back(subs.front());
  }
  return chain;
}

std::string command_names(const CLI::App& app) {
  std::string names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name().empty()) continue;
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  return names;
}

std::string where_of(const std::vector<CLI::App*>& chain) {
  std::string where;
  for (std::size_t k = 1; k < chain.size(); ++k) where += (k > 1 ? " " : "") + chain[k]->get_name();
  return where;
}

std::string help_of(const std::string& where) {
  return "pairlab" + (where.empty() ? "" : " " + where) + " --help";
}

// The word given where a command was expected that is not one, as the error line; "" when the
// command line named one (or named none).
std::string unknown_command(CLI::App& root) {
  const auto chain = parsed_chain(root);
  CLI::App& deepest = *chain.back();
  if (deepest.get_require_subcommand_min() == 0 || !deepest.get_subcommands().empty()) return "";
  const auto left = deepest.remaining();
  if (left.empty()) return "";
  const std::string where = where_of(chain);
  const std::string in = where.empty() ? "" : " of '" + where + "'";
  return "unknown command '" + left.front() + "'" + in + " (commands: " + command_names(deepest) +
         "; see " + help_of(where) + ")";
}

std::string usage_message(CLI::App& root, const CLI::ParseError& e) {
  const auto chain = parsed_chain(root);
  const std::string where = where_of(chain);
  CLI::App& deepest = *chain.back();
  const std::string help = help_of(where);
  // CLI11 says "A subcommand is required" both when none was given and when the word given is
  // not one: name the word and the commands there are.
  if (dynamic_cast<const CLI::RequiredError*>(&e) && deepest.get_require_subcommand_min() > 0 &&
      deepest.get_subcommands().empty()) {
    if (std::string unknown = unknown_command(root); !unknown.empty()) return unknown;
    const std::string in = where.empty() ? "" : " of '" + where + "'";
    return "a command" + in + " is needed (commands: " + command_names(deepest) + "; see " + help +
           ")";
  }
  return (where.empty() ? "" : where + ": ") + e.what() + " (see " + help + ")";
}

// `pairlab NOSUCH --help` is an unknown command, not a request for the root's help: a script
// that asks whether a command exists must not be told it does.
int help_or_unknown_command(CLI::App& root, const CLI::Error& e) {
  if (std::string unknown = unknown_command(root); !unknown.empty()) {
    std::cerr << "pairlab: " << one_line(unknown) << std::endl;
    return kUsage;
  }
  return root.exit(e);
}

}  // namespace

}  // namespace pairlab::cli

int main(int argc, char** argv) {
  using namespace pairlab::cli;
  CLI::App app{"PairLab: record, annotate and learn two-person cooperative motion"};
  app.require_subcommand(1);
  app.set_version_flag("--version", pairlab::code_version());
  report_crashes();
  app.footer(
      "Errors are one line on stderr, 'pairlab: <what, where>'. Exit code 0: done; 1: the input "
      "was refused and nothing was changed; 2: the command line is wrong (unknown command or "
      "flag, a value out of its range); 3: the disk failed (full, failing, read-only); 4: the "
      "server failed; 5: the device failed; 70: a bug in PairLab (please report it).");
  setup_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return help_or_unknown_command(app, e);
  } catch (const CLI::CallForAllHelp& e) {
    return help_or_unknown_command(app, e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "pairlab: " << one_line(usage_message(app, e)) << std::endl;
    return kUsage;
  } catch (...) {
    const Failure failure = failure_of(std::current_exception());
    std::cerr << "pairlab: " << one_line(failure.message) << std::endl;
    return failure.exit_code;
  }
  return 0;
}
