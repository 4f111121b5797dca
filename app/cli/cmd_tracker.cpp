// pairlab tracker train | evaluate: PairLab's own depth tracker (docs/tracker.md). `train` renders
// labelled depth of simulated performers and writes a tracker file; `evaluate` tracks takes the
// tracker never saw and prints its accuracy against the simulator's truth in one line.
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "capture/pairlab_tracker.h"
#include "dataset/errors.h"
#include "dataset/layout.h"
#include "tracker/depth_tracker.h"
#include "tracker/evaluation.h"
#include "tracker/tracker_file.h"
#include "tracker/training.h"

namespace pairlab::cli {
namespace {

void train(const std::filesystem::path& out, const tracker::TrainingOptions& options) {
  std::error_code ec;
  if (std::filesystem::symlink_status(out, ec).type() != std::filesystem::file_type::not_found)
    throw RefusedInput(out.string() + " exists (remove it or choose another name)");
  const tracker::Forest forest = tracker::train_forest(options, [](const std::string& line) {
    std::cerr << line << "\n" << std::flush;
  });
  tracker::write_tracker_file(out, forest, options.note());
  std::cout << "wrote " << out.string() << ": " << forest.trees.size() << " trees ("
            << options.note() << ")\n";
}

void evaluate(const std::string& file, const tracker::EvaluationOptions& options, bool per_joint) {
  const std::filesystem::path path =
      file.empty() ? capture::default_tracker_file() : std::filesystem::path(file);
  tracker::DepthTracker depth_tracker = tracker::DepthTracker::load(path);
  const tracker::Evaluation result = tracker::evaluate(
      depth_tracker, options, [](const std::string& line) { std::cerr << line << "\n"; });
  std::cout << result.line() << "\n";
  if (!per_joint) return;
  TextTable table({"joint", "error cm", "depth bias cm", "tracked %"});
  const Layout& layout = kinect_v2_layout();
  for (std::size_t j = 0; j < result.joint_error_m.size(); ++j)
    table.add({layout.joints[j], format_fixed(result.joint_error_m[j] * 100, 1),
               format_fixed(result.joint_depth_bias_m[j] * 100, 1),
               format_fixed(result.joint_tracked[j] * 100, 0)});
  table.print(std::cout);
}

void register_tracker(CLI::App& root) {
  auto* cmd = root.add_subcommand("tracker",
                                  "PairLab's own two-person depth tracker: train it, evaluate it");
  cmd->require_subcommand(1);

  auto* train_cmd = cmd->add_subcommand(
      "train", "Render labelled depth of simulated performers and train a tracker file");
  auto out = std::make_shared<std::string>();
  auto options = std::make_shared<tracker::TrainingOptions>();
  train_cmd->add_option("out", *out, "The tracker file to write (must not exist)")->required();
  number_option(train_cmd, "--seed", options->seed, "Seed of the training scenes")
      ->capture_default_str();
  number_option(train_cmd, "--images", options->images, "Labelled depth images to render", 1,
                100000)
      ->capture_default_str();
  number_option(train_cmd, "--trees", options->trees, "Trees of the forest", 1, 16)
      ->capture_default_str();
  train_cmd->callback([out, options] { train(*out, *options); });

  auto* eval_cmd = cmd->add_subcommand(
      "evaluate",
      "Track simulated takes the tracker never saw and print its accuracy against the truth");
  auto file = std::make_shared<std::string>();
  auto eval = std::make_shared<tracker::EvaluationOptions>();
  eval_cmd->add_option("--tracker", *file,
                       "Tracker file (default: the built one, or $PAIRLAB_TRACKER_FILE)");
  eval_cmd->add_option("--body-model", eval->body_model, "Body model the takes are rendered with")
      ->check(CLI::IsMember(tracker::body_models()))
      ->capture_default_str();
  number_option(eval_cmd, "--takes", eval->takes, "Takes to track", 1, 1000)->capture_default_str();
  number_option(eval_cmd, "--seed", eval->seed, "Seed of the evaluated takes")
      ->capture_default_str();
  auto per_joint = std::make_shared<bool>(false);
  eval_cmd->add_flag("--per-joint", *per_joint,
                     "Also print each joint's error and how often it was reported Tracked");
  eval_cmd->callback([file, eval, per_joint] { evaluate(*file, *eval, *per_joint); });
}

}  // namespace

PAIRLAB_COMMAND(register_tracker);

}  // namespace pairlab::cli
