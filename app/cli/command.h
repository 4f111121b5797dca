// Sub-commands register themselves: each cmd_<name>.cpp defines `void register_x(CLI::App&)`
// and writes PAIRLAB_COMMAND(register_x) once. main() builds the CLI11 tree from the registry,
// so adding a command touches no shared file.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>

namespace pairlab::cli {

using CommandSetup = std::function<void(CLI::App& root)>;

// Returns a dummy value so it can initialise a namespace-scope constant.
int register_command(CommandSetup setup);
void setup_commands(CLI::App& root);

// An error whose message is already what the user should read.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pairlab::cli

#define PAIRLAB_COMMAND_CONCAT2(a, b) a##b
#define PAIRLAB_COMMAND_CONCAT(a, b) PAIRLAB_COMMAND_CONCAT2(a, b)
#define PAIRLAB_COMMAND(fn)                                                   \
  [[maybe_unused]] static const int PAIRLAB_COMMAND_CONCAT(registered_, fn) = \
      ::pairlab::cli::register_command(fn)
