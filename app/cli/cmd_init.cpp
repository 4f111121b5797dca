// pairlab init STUDY: a new, empty study file.
#include <iostream>
#include <memory>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "dataset/study.h"

namespace pairlab::cli {
namespace {

void register_init(CLI::App& root) {
  auto* cmd = root.add_subcommand("init", "Create a new, empty study file");
  auto path = std::make_shared<std::string>();
  auto info = std::make_shared<StudyInfo>();
  cmd->add_option("study", *path, "Study file to create (refuses an existing file)")->required();
  cmd->add_option("--name", info->name, "Study name")->capture_default_str();
  number_option(cmd, "--sensor-height", info->sensor_height_m, "Sensor height above the floor [m]",
                0.1, 3.0)
      ->capture_default_str();
  number_option(cmd, "--sensor-distance", info->sensor_distance_m,
                "Distance from the sensor to the performers [m]", 0.5, 4.5)
      ->capture_default_str();
  cmd->callback([path, info] {
    Study::create(*path, *info);
    std::cout << "created " << *path << " (schema version " << Study::schema_version() << ")\n";
  });
}

}  // namespace
PAIRLAB_COMMAND(register_init);
}  // namespace pairlab::cli
