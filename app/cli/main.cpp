// pairlab: the command line. Errors become one line on stderr and exit code 1.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/cli/command.h"

namespace pairlab::cli {
namespace {

std::vector<CommandSetup>& registry() {
  static std::vector<CommandSetup> commands;
  return commands;
}

}  // namespace

int register_command(CommandSetup setup) {
  registry().push_back(std::move(setup));
  return static_cast<int>(registry().size());
}

void setup_commands(CLI::App& root) {
  for (const auto& setup : registry()) setup(root);
}

}  // namespace pairlab::cli

int main(int argc, char** argv) {
  CLI::App app{"PairLab: record, annotate and learn two-person cooperative motion"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "pairlab 0.1.0");
  pairlab::cli::setup_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "pairlab: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
