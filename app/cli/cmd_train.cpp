// pairlab train / eval: train one method on a split and record the run; re-evaluate a run.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "app/cli/hyper_flags.h"
#include "dataset/errors.h"
#include "trainer/base_cache.h"
#include "trainer/model_file.h"
#include "trainer/study_runs.h"

namespace pairlab::cli {
namespace {

std::atomic<bool> g_cancel{false};
extern "C" void on_interrupt(int) {
  g_cancel = true;
}

std::string clock_text(double s) {
  const int t = static_cast<int>(s + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%d:%02d", t / 60, t % 60);
  return buf;
}

// `what`: "" for the run, "base " while the default base model is built before it.
void print_progress(const trainer::EpochReport& e, bool terminal, const char* what = "") {
  const int width = 24;
  const int done = e.epochs ? width * e.epoch / e.epochs : width;
  std::string bar(done, '#');
  bar.resize(width, '.');
  char line[256];
  std::snprintf(
      line, sizeof line,
      "%s[%s] epoch %d/%d  train %.4f  val %.4f  best %.4f (epoch %d)  %s elapsed, ETA %s", what,
      bar.c_str(), e.epoch, e.epochs, e.train_loss, e.validation_loss, e.best_validation_loss,
      e.best_epoch, clock_text(e.elapsed_s).c_str(), clock_text(e.eta_s).c_str());
  if (terminal) {
    std::cerr << "\r" << line << "\x1b[K" << std::flush;
  } else {
    std::cerr << line << "\n";
  }
}

void print_evaluation(const trainer::Evaluation& e) {
  const auto& m = e.mean;
  std::printf(
      "%s: RMSE %.2f cm, bone-length std %.2f cm, contact-frame error %.2f, hand error %.1f cm, "
      "jerk %.3f cm\n",
      trainer::start_pose_code(e.start).c_str(), m.rmse_cm, m.bone_std_cm, m.contact_frame_error,
      m.hand_error_cm, m.jerk_cm);
}

void register_train(CLI::App& root) {
  auto* cmd = root.add_subcommand(
      "train", "Train a method on a split and store the run, model and test metrics");
  struct Args {
    std::string study, method = trainer::method_code(trainer::Method()), split = "default",
                       hyper_json, labels = "adjudicated-or-sole", augment, init_from;
    bool both_directions = false, no_pretrain = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("study", args->study, "study file")->required();
  cmd->add_option("--method", args->method, trainer::method_codes_text());
  cmd->add_option("--split", args->split, "split name");
  // Each flag given replaces its hyper-parameter; one not given keeps the default (or --hyper's).
  const auto hyper_flags = std::make_shared<HyperFlags>(cmd);
  cmd->add_option("--hyper", args->hyper_json,
                  "hyper-parameters as JSON over the method's defaults (flags override)");
  cmd->add_flag("--both-directions", args->both_directions, "also learn A from B");
  cmd->add_option("--init-from", args->init_from,
                  "start from this model file's weights (same method and layout; "
                  "pairlab pretrain makes one); none: from random weights (default: a small "
                  "study's proposed run starts from the cached default base model)");
  cmd->add_flag("--no-pretrain", args->no_pretrain,
                "start from random weights, not from the default base model (as --init-from none)");
  cmd->add_option("--labels", args->labels,
                  "where the labels come from: adjudicated-or-sole (default: the adjudicated "
                  "version, else the only annotator's accepted one) | adjudicated | "
                  "annotator:NAME | suggested | simulator");
  cmd->callback([=] {
    const trainer::Method method = method_of_flag(args->method);
    auto h = args->hyper_json.empty()
                 ? trainer::default_hyperparameters(method)
                 : trainer::hyperparameters_over_defaults(method, args->hyper_json);
    hyper_flags->refuse_unused({args->method});
    hyper_flags->apply(h, args->method);
    if (args->no_pretrain && !args->init_from.empty() && args->init_from != "none")
      throw UsageError("--no-pretrain and --init-from " + args->init_from +
                       ": give one (--init-from none is --no-pretrain)");
    const bool pretrain_default = args->init_from.empty() && !args->no_pretrain;
    std::optional<trainer::BaseModel> base;
    if (!args->init_from.empty() && args->init_from != "none") {
      try {
        base = trainer::load_base_model(args->init_from);
      } catch (const trainer::ModelFileError& e) {
        throw Error(kind_of(e), std::string("--init-from ") + e.what());  // its kind kept
      }
      h = trainer::with_base_shape(h, *base,
                                   hyper_flags->given("hidden") || hyper_flags->given("layers"));
    }
    // Before the study is opened: a refused combination (both weights 0) writes no run.
    trainer::check_hyperparameters(h);
    const auto labels = annotate::LabelPolicy::from_code(args->labels);
    Study study = open_study(args->study);
    // Before the labels line: a split that is not there is the one line of a refusal.
    const auto split = study.find_split(args->split);
    if (!split) {
      throw UsageError("no split named '" + args->split + "' in " + args->study);
    }
    if (base) trainer::check_base_for_split(study, *split, method, *base);
    const auto default_base = pretrain_default ? trainer::default_base_for(study, *split, method, h)
                                               : trainer::DefaultBase{};
    std::cerr << "labels: " << labels.code() << " (" << labels.description() << ")\n";
    if (base) {
      std::cerr << "base model: " << trainer::base_model_text({h, labels, {}, base->provenance})
                << "\n";
    }
    const bool terminal = isatty(STDERR_FILENO);
    g_cancel = false;
    auto previous = std::signal(SIGINT, on_interrupt);
    trainer::RunOutcome outcome;
    try {
      if (default_base.recipe) {
        const auto obtained = trainer::obtain_base(
            *default_base.recipe,
            [](const std::string& what) { std::cerr << "base model: " << what << "\n"; },
            [&](const trainer::EpochReport& e) { print_progress(e, terminal, "base "); },
            &g_cancel);
        if (obtained.built && terminal) std::cerr << "\n";
        if (!obtained.base) {
          std::signal(SIGINT, previous);
          std::printf("cancelled while building the base model: no run was stored\n");
          return;
        }
        base = obtained.base;
        h = trainer::with_base_shape(h, *base, false);
        std::cerr << "base model: " << trainer::obtained_base_text(obtained) << "\n";
      } else {
        std::cerr << "base model: none (random initialisation; "
                  << (pretrain_default
                          ? default_base.reason
                          : std::string(args->no_pretrain ? "--no-pretrain" : "--init-from none"))
                  << ")\n";
      }
      trainer::RunRequest request{args->split, method,         h, {args->both_directions},
                                  labels,      std::move(base)};
      outcome = trainer::train_run(
          study, request, [&](const trainer::EpochReport& e) { print_progress(e, terminal); },
          &g_cancel);
    } catch (...) {
      std::signal(SIGINT, previous);
      if (terminal) std::cerr << "\n";
      throw;
    }
    std::signal(SIGINT, previous);
    if (terminal) std::cerr << "\n";
    if (outcome.run_id == 0) {  // Ctrl-C while the takes were read: nothing was stored
      std::printf("cancelled before training: no run was stored\n");
      return;
    }
    for (const auto* left_out : {&outcome.train_left_out, &outcome.test_left_out}) {
      if (left_out->empty()) continue;
      std::cerr << left_out->size() << (left_out == &outcome.train_left_out ? " training" : " test")
                << " takes left out: " << annotate::left_out_summary(*left_out, labels) << "\n";
      for (const auto& s : *left_out)
        std::cerr << "  take " << s.take_key << ": " << s.reason << "\n";
    }
    std::printf("run %lld (%s, seed %u): %s after %zu epochs (best %d), %.1f s, model %lld\n",
                outcome.run_id, args->method.c_str(), h.seed,
                outcome.result.cancelled ? "cancelled, best model kept" : "complete",
                outcome.result.history.size(), outcome.result.best_epoch, outcome.result.seconds,
                outcome.model_id);
    for (const auto& e : outcome.evaluations) print_evaluation(e);
  });

  auto* eval = root.add_subcommand("eval", "Evaluate a run's model on its split's test takes");
  auto eargs = std::make_shared<std::pair<std::string, long long>>();
  eval->add_option("study", eargs->first, "study file")->required();
  number_option(eval, "--run", eargs->second, "run id", 1)->required();
  eval->callback([eargs] {
    Study study = open_study(eargs->first);
    const auto evaluations = trainer::evaluate_run(study, eargs->second);
    const auto run = study.run(eargs->second);
    const auto configuration = trainer::RunConfiguration::from_json(run.hyperparameters);
    std::printf("run %lld (%s, seed %u, labels %s, base model %s)\n", run.id, run.method.c_str(),
                run.seed, trainer::labels_text(configuration).c_str(),
                trainer::base_model_text(configuration).c_str());
    for (const auto& e : evaluations) print_evaluation(e);
  });
}

}  // namespace

PAIRLAB_COMMAND(register_train);

}  // namespace pairlab::cli
