#include "app/cli/command.h"

#include <vector>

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
