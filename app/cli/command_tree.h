// The command tree as data: every option of every command, and whether CLI11 turns its text into
// a number. The tests that hold every numeric flag to the number rule and the CLI fuzzer walk
// the very tree the program parses with, so a flag added tomorrow is held to the rule without
// anyone listing it.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace pairlab::cli {

struct CommandOption {
  std::vector<std::string> command;  // e.g. {"clean", "fill-gaps"}
  CLI::App* app = nullptr;
  CLI::Option* option = nullptr;
};

// Every option (flags, named options and positionals) of every command under `root`, the root's
// own included, in the order the commands were added.
std::vector<CommandOption> all_options(CLI::App& root);

// Whether CLI11 reads the option's text as a number (its type is INT, UINT, FLOAT, NUMBER...).
bool takes_a_number(const CLI::Option& option);

// The number rule's validator on the option (number_option attaches it), or nullptr.
CLI::Validator* number_rule(CLI::Option& option);

// How the option is named on the command line: "--seed", or "position" for a positional.
std::string option_word(const CLI::Option& option);

}  // namespace pairlab::cli
