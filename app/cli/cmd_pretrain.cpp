// pairlab pretrain OUT.plm --like STUDY: a base model trained on simulated performers matched to
// a study, for `pairlab train --init-from` (trainer/pretrain.h, docs/trainer.md).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "app/cli/hyper_flags.h"
#include "trainer/base_cache.h"
#include "trainer/model_file.h"
#include "trainer/pretrain.h"
#include "trainer/train.h"

namespace pairlab::cli {
namespace {

void print_epoch(const trainer::EpochReport& e, bool terminal) {
  std::fprintf(stderr, "%sepoch %d/%d  train %.4f  val %.4f  best %.4f (epoch %d)%s",
               terminal ? "\r" : "", e.epoch, e.epochs, e.train_loss, e.validation_loss,
               e.best_validation_loss, e.best_epoch, terminal ? "\x1b[K" : "\n");
}

// The base `pairlab train` would build on first use (trainer/base_cache.h), built now.
void build_default_base(trainer::Method method, const trainer::HyperParameters& hyper) {
  // The simulator makes kinect_v2 skeletons only (pretrain.h).
  const auto recipe = trainer::default_recipe(method, "kinect_v2", hyper);
  const bool terminal = isatty(STDERR_FILENO);
  const auto obtained = trainer::obtain_base(
      recipe, [](const std::string& what) { std::cerr << what << "\n"; },
      [&](const trainer::EpochReport& e) { print_epoch(e, terminal); });
  if (obtained.built && terminal) std::cerr << "\n";
  std::printf("%s: %s\n", (trainer::base_cache_dir() / recipe.file_name()).c_str(),
              trainer::obtained_base_text(obtained).c_str());
}

void register_pretrain(CLI::App& root) {
  auto* cmd = root.add_subcommand(
      "pretrain", "Train a base model on simulated performers like a study's (for --init-from)");
  struct Args {
    std::string out, like, method = trainer::method_code(trainer::Method());
    // As measured (docs/decisions/2026-12-24-pilot-studies.md): 160 takes, 30 epochs (--epochs
    // overrides).
    int takes = 160, epochs = 30;
    unsigned seed = 1;
    bool replace = false, cache = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("out", args->out, "model file to write (.plm)");
  cmd->add_option("--like", args->like, "study whose layout, heights and hands to match");
  cmd->add_flag("--cache", args->cache,
                "build the default base model of --method that `pairlab train` starts a small "
                "study from into the base-model cache, ahead of time (no OUT, no --like)");
  cmd->add_option("--method", args->method, trainer::method_codes_text());
  number_option(cmd, "--takes", args->takes, "simulated takes to train on (default 160)", 1,
                100000);
  number_option(cmd, "--seed", args->seed, "seed of the simulated population and the training");
  // Every hyper-parameter but --seed, which also draws the population (above).
  const auto hyper_flags = std::make_shared<HyperFlags>(cmd, std::set<std::string>{"seed"});
  cmd->add_flag("--replace", args->replace, "overwrite OUT if it exists");
  cmd->callback([=] {
    const trainer::Method method = method_of_flag(args->method);
    if (args->cache) {
      if (!args->out.empty() || !args->like.empty())
        throw UsageError("--cache builds the default base model: give no OUT and no --like");
      hyper_flags->refuse_unused({args->method});
      auto h = trainer::default_hyperparameters(method);
      hyper_flags->apply(h, args->method);
      build_default_base(method, h);
      return;
    }
    if (args->out.empty() || args->like.empty())
      throw UsageError("pretrain needs OUT and --like STUDY (or --cache)");
    if (!args->replace && std::filesystem::exists(args->out))
      throw UsageError(args->out + " exists (use --replace to overwrite it)");
    trainer::PretrainPopulation population;
    {
      const Study study = open_study(args->like, StudyAccess::ReadOnly);
      population = trainer::population_like(study);
    }
    auto h = trainer::default_hyperparameters(method);
    h.epochs = args->epochs;
    hyper_flags->refuse_unused({args->method});
    hyper_flags->apply(h, args->method);
    h.seed = args->seed;
    h = trainer::for_pretraining(method, h, args->takes);
    trainer::check_hyperparameters(h);
    std::cerr << "simulating " << args->takes << " takes like " << args->like << " ("
              << population.heights_m.size() << " participants' heights, "
              << (population.hands.empty() ? 15 : population.hands.size())
              << " hand combinations, seed " << args->seed << ")\n";
    const auto clips = trainer::pretraining_clips(population, args->takes, args->seed);
    const bool terminal = isatty(STDERR_FILENO);
    const auto result =
        trainer::train_model(method, population.layout, clips, h,
                             [&](const trainer::EpochReport& e) { print_epoch(e, terminal); });
    if (terminal) std::cerr << "\n";
    trainer::save_model_file(result.model, args->out);
    std::printf("%s: %s base model of layout %s, %zu epochs (best %d) on %zu simulated takes\n",
                args->out.c_str(), args->method.c_str(), population.layout.c_str(),
                result.history.size(), result.best_epoch, clips.size());
  });
}

}  // namespace

PAIRLAB_COMMAND(register_pretrain);

}  // namespace pairlab::cli
