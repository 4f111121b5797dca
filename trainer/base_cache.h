// Pretraining by default: the base model a small study's run starts from when the user names
// none (`pairlab train` without --init-from, the Train page without "Start from model"), built
// on first use from a fixed recipe and kept in a cache folder the user can see and clear.
//
// The base is for a method and a layout, not for one study: simulated performers of every
// hand combination and the reference heights (pretrain.h with an empty population), so one
// base serves every study of that layout. Its file name holds a hash of everything that makes
// it (method, layout, PairLab's version, the model format, the recipe's takes, epochs, seed and
// hyper-parameters), so a base of another recipe or version is never reused: it is simply
// another file. Written aside and renamed (save_model_file), so two processes building the same
// base at once each leave a whole file, and a damaged file is built again, never used.
// Measured: docs/decisions/2026-12-24-pilot-studies.md ("Pretraining on by default").
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "dataset/study.h"
#include "schema/version.h"
#include "trainer/base_model.h"
#include "trainer/train.h"

namespace pairlab::trainer {

// At most this many training takes a study is small enough to be pretrained for by default.
inline constexpr int kPretrainByDefaultTakes = 240;

// What builds a default base. The sizes are the measured ones; PAIRLAB_PRETRAIN may change
// them (another recipe, so another cached file).
struct BaseRecipe {
  Method method;  // the proposed method
  std::string layout = "kinect_v2";
  int takes = 160;
  int epochs = 30;
  unsigned seed = 901;
  HyperParameters hyper;  // the run's network shape and kept bones; epochs and seed as above
  std::string pairlab_version = version();  // "0.1.0": a release changes every base

  // "sha256:..." of everything that makes the base.
  std::string key() const;
  // "proposed-kinect_v2-<first 16 hex digits of the key>.plm"
  std::string file_name() const;
};

// $XDG_CACHE_HOME/pairlab/base-models, else $HOME/.cache/pairlab/base-models.
std::filesystem::path base_cache_dir();

// PAIRLAB_PRETRAIN: unset or empty for the defaults, "off" for no default pretraining, or the
// recipe's sizes as "takes=N,epochs=N,seed=N" (each optional). Throws RefusedInput naming the
// variable and the part it cannot read.
struct PretrainSetting {
  bool off = false;
  std::optional<int> takes, epochs;
  std::optional<unsigned> seed;
};
PretrainSetting pretrain_setting_from_environment();

// Whether a run of `method` on `training_takes` starts from a default base: the methods for
// which pretraining was measured to help, on small studies.
bool pretrains_by_default(Method method, int training_takes);

// The default base's recipe for `method` and `layout`: the measured sizes (or PAIRLAB_PRETRAIN's)
// and the hyper-parameters its base is pretrained with, the method's defaults with the run's
// network shape and kept bones (a base has to be pretrained the way it is fine-tuned).
BaseRecipe default_recipe(Method method, const std::string& layout,
                          const HyperParameters& run_hyper);

// The default base's recipe for a run of `method` with `hyper` on the study's split, or the
// reason there is none ("off", a large study, a method not pretrained by default, a layout the
// simulator cannot make), as the run would tell the user.
struct DefaultBase {
  std::optional<BaseRecipe> recipe;
  std::string reason;  // with no recipe: why
};
DefaultBase default_base_for(const Study& study, const Split& split, Method method,
                             const HyperParameters& hyper);

// The cached base of `recipe` when its file is there and whole; nullopt when it is missing,
// and when it is damaged or not the recipe's (`problem` says which, naming the file) so the
// caller builds it again.
std::optional<BaseModel> find_cached_base(const BaseRecipe& recipe, std::string* problem = nullptr);

struct BuiltBase {
  std::optional<BaseModel> base;  // empty when cancelled: nothing was cached
  std::filesystem::path path;
  double seconds = 0.0;
  int epochs = 0, best_epoch = 0;
};
// Simulates the recipe's takes, trains the base and caches it. `progress` after every epoch,
// from the caller's thread.
BuiltBase build_cached_base(const BaseRecipe& recipe, const ProgressCallback& progress = {},
                            const std::atomic<bool>* cancel = nullptr);

// The one path of `pairlab train` and the Train page: the cached base, else built now.
// `building` is told, before the minutes of a build, what is built and why (a missing or a
// damaged file); `progress` then follows every epoch. Cancelled: no base, nothing cached.
struct ObtainedBase {
  std::optional<BaseModel> base;
  bool built = false;
  BuiltBase build;  // when built
};
ObtainedBase obtain_base(const BaseRecipe& recipe,
                         const std::function<void(const std::string& what)>& building,
                         const ProgressCallback& progress = {},
                         const std::atomic<bool>* cancel = nullptr);

// "base model: default proposed-kinect_v2-0123456789abcdef.plm (sha256:0123456789ab…), built
// now in 1:05 (30 epochs, best 25)" or "..., cached": what the run says it started from.
std::string obtained_base_text(const ObtainedBase& obtained);

}  // namespace pairlab::trainer
