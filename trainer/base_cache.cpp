#include "trainer/base_cache.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "dataset/errors.h"
#include "trainer/method_type.h"
#include "trainer/model_file.h"
#include "trainer/pretrain.h"

namespace pairlab::trainer {

namespace {

// Raised when the recipe's simulated population or training changes in a way its numbers do
// not show (pretrain.cpp's randomisation, say): the old cached bases then stop matching.
constexpr const char* kRecipeRevision = "default base recipe 1";

std::string text(const std::string& s) {
  return std::string("\"") + s + "\"";
}

}  // namespace

std::string BaseRecipe::key() const {
  std::ostringstream all;
  all << kRecipeRevision << "\nmethod " << text(method_code(method)) << "\nlayout " << text(layout)
      << "\npairlab " << pairlab_version << "\ntakes " << takes << "\nepochs " << epochs
      << "\nseed " << seed << "\nhyper " << hyper.to_json() << "\n";
  const std::string bytes = all.str();
  return model_content_hash(std::vector<unsigned char>(bytes.begin(), bytes.end()));
}

std::string BaseRecipe::file_name() const {
  const std::string hash = key();
  return method_code(method) + "-" + layout + "-" + hash.substr(hash.find(':') + 1, 16) + ".plm";
}

std::filesystem::path base_cache_dir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  // The XDG rule: a relative value is ignored.
  if (xdg && *xdg && std::filesystem::path(xdg).is_absolute())
    return std::filesystem::path(xdg) / "pairlab" / "base-models";
  const char* home = std::getenv("HOME");
  if (!home || !*home)
    throw RefusedInput(
        "no folder for the base-model cache: set XDG_CACHE_HOME or HOME (or PAIRLAB_PRETRAIN=off)");
  return std::filesystem::path(home) / ".cache" / "pairlab" / "base-models";
}

PretrainSetting pretrain_setting_from_environment() {
  PretrainSetting setting;
  const char* value = std::getenv("PAIRLAB_PRETRAIN");
  if (!value || !*value) return setting;
  const std::string all = value;
  if (all == "off") {
    setting.off = true;
    return setting;
  }
  const auto refuse = [&](const std::string& part) {
    return RefusedInput("PAIRLAB_PRETRAIN=" + all + ": cannot read '" + part +
                        "' (expected off, or takes=N,epochs=N,seed=N)");
  };
  std::stringstream parts(all);
  for (std::string part; std::getline(parts, part, ',');) {
    const auto eq = part.find('=');
    if (eq == std::string::npos) throw refuse(part);
    const std::string name = part.substr(0, eq), number = part.substr(eq + 1);
    if (number.empty() || number.size() > 9 ||
        number.find_first_not_of("0123456789") != std::string::npos)
      throw refuse(part);
    const int n = std::stoi(number);
    if (name == "takes" && n >= 1) {
      setting.takes = n;
    } else if (name == "epochs" && n >= 1) {
      setting.epochs = n;
    } else if (name == "seed") {
      setting.seed = static_cast<unsigned>(n);
    } else {
      throw refuse(part);
    }
  }
  return setting;
}

bool pretrains_by_default(Method method, int training_takes) {
  // Measured for the proposed method only (docs/decisions/2026-12-24-pilot-studies.md).
  return method.type().proposed() && training_takes <= kPretrainByDefaultTakes;
}

BaseRecipe default_recipe(Method method, const std::string& layout,
                          const HyperParameters& run_hyper) {
  const PretrainSetting setting = pretrain_setting_from_environment();
  BaseRecipe recipe;
  recipe.method = method;
  recipe.layout = layout;
  if (setting.takes) recipe.takes = *setting.takes;
  if (setting.epochs) recipe.epochs = *setting.epochs;
  if (setting.seed) recipe.seed = *setting.seed;
  HyperParameters h = default_hyperparameters(recipe.method);
  h.hidden = run_hyper.hidden;
  h.layers = run_hyper.layers;
  h.own = run_hyper.own;  // the method's own entries shape its model, as the run's
  h.keep_bones = run_hyper.keep_bones;
  h.symmetric_bones = run_hyper.symmetric_bones;
  h.epochs = recipe.epochs;
  h.seed = recipe.seed;
  recipe.hyper = for_pretraining(method, h, recipe.takes);
  check_hyperparameters(recipe.hyper);
  return recipe;
}

DefaultBase default_base_for(const Study& study, const Split& split, Method method,
                             const HyperParameters& hyper) {
  const PretrainSetting setting = pretrain_setting_from_environment();
  if (setting.off) return {std::nullopt, "PAIRLAB_PRETRAIN=off"};
  if (split.train.empty()) return {std::nullopt, "no training takes"};
  const int takes = static_cast<int>(split.train.size());
  if (!method.type().proposed())
    return {std::nullopt, method_code(method) + " is not pretrained by default"};
  if (!pretrains_by_default(method, takes))
    return {std::nullopt, std::to_string(takes) + " training takes (pretrained by default up to " +
                              std::to_string(kPretrainByDefaultTakes) + ")"};
  const std::string layout = study.take(split.train.front()).layout;
  if (!can_simulate_layout(layout))
    return {std::nullopt, "layout " + layout + " cannot be simulated"};
  return {default_recipe(method, layout, hyper), {}};
}

std::optional<BaseModel> find_cached_base(const BaseRecipe& recipe, std::string* problem) {
  const auto path = base_cache_dir() / recipe.file_name();
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return std::nullopt;
  try {
    BaseModel base = load_base_model(path);
    const HyperParameters& h = base.model.hyper;
    if (base.model.method != recipe.method || base.model.layout != recipe.layout ||
        h.hidden != recipe.hyper.hidden || h.layers != recipe.hyper.layers ||
        h.keep_bones != recipe.hyper.keep_bones ||
        h.symmetric_bones != recipe.hyper.symmetric_bones || h.seed != recipe.seed) {
      if (problem) *problem = path.string() + ": not the base its name says";
      return std::nullopt;
    }
    return base;
  } catch (const ModelFileError& e) {
    if (problem) *problem = e.what();
    return std::nullopt;
  }
}

BuiltBase build_cached_base(const BaseRecipe& recipe, const ProgressCallback& progress,
                            const std::atomic<bool>* cancel) {
  const auto started = std::chrono::steady_clock::now();
  BuiltBase built;
  built.path = base_cache_dir() / recipe.file_name();
  PretrainPopulation population;  // every hand combination, the reference heights
  population.layout = recipe.layout;
  const auto clips = pretraining_clips(population, recipe.takes, recipe.seed);
  const TrainResult result =
      train_model(recipe.method, recipe.layout, clips, recipe.hyper, progress, cancel);
  if (result.cancelled) return built;
  std::filesystem::create_directories(built.path.parent_path());
  save_model_file(result.model, built.path);
  built.base = load_base_model(built.path);
  built.epochs = static_cast<int>(result.history.size());
  built.best_epoch = result.best_epoch;
  built.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return built;
}

ObtainedBase obtain_base(const BaseRecipe& recipe,
                         const std::function<void(const std::string& what)>& building,
                         const ProgressCallback& progress, const std::atomic<bool>* cancel) {
  ObtainedBase obtained;
  std::string problem;
  obtained.base = find_cached_base(recipe, &problem);
  if (obtained.base) return obtained;
  const auto path = base_cache_dir() / recipe.file_name();
  if (building) {
    building((problem.empty() ? "building the base model " + path.string()
                              : problem + ": building the base model again") +
             " (once per method, layout and PairLab version: " + std::to_string(recipe.takes) +
             " simulated takes, " + std::to_string(recipe.epochs) + " epochs, seed " +
             std::to_string(recipe.seed) + ")");
  }
  obtained.build = build_cached_base(recipe, progress, cancel);
  obtained.base = obtained.build.base;
  obtained.built = obtained.base.has_value();
  return obtained;
}

std::string obtained_base_text(const ObtainedBase& obtained) {
  if (!obtained.base) return "none";
  RunConfiguration shown;
  shown.base = obtained.base->provenance;
  std::string out = "default " + base_model_text(shown);
  if (!obtained.built) return out + ", cached";
  const int s = static_cast<int>(obtained.build.seconds + 0.5);
  char clock[32];
  std::snprintf(clock, sizeof clock, "%d:%02d", s / 60, s % 60);
  return out + ", built now in " + clock + " (" + std::to_string(obtained.build.epochs) +
         " epochs, best " + std::to_string(obtained.build.best_epoch) + ")";
}

}  // namespace pairlab::trainer
