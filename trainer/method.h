// The methods of table 1 and the hyper-parameters every training run stores.
#pragma once

#include <compare>
#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "trainer/loss.h"

namespace pairlab::trainer {

class MethodType;

// A method: a handle on its type in the method table (trainer/method_type.h), which answers
// everything a caller asks of it. No code outside a method's own file names one: a method is
// found by the code a user typed (method_from_code) or listed (all_methods()). Methods order
// as the table does; a default-made one is the method whose type says it is the proposed one.
class Method {
 public:
  Method();
  explicit Method(const MethodType& type);
  const MethodType& type() const;
  friend bool operator==(const Method&, const Method&) = default;
  friend auto operator<=>(const Method&, const Method&) = default;

 private:
  std::size_t at_;  // the position in method_table()
};

std::string method_code(Method method);            // "proposed", "vogt", ...
Method method_from_code(const std::string& code);  // throws RefusedInput listing codes
std::vector<Method> all_methods();                 // the method table's order
// The methods a comparison trains when none are named (crossval, the Train page's boxes).
std::vector<Method> methods_compared_by_default();
// "proposed | lstm-abs | ... | vogt" for a command's help: the proposed method first, then the
// table's order; with a representation, only the methods generating it.
std::string method_codes_text(std::optional<Representation> only = std::nullopt,
                              const std::string& separator = " | ");
std::string method_title(Method method);  // the row label of table 1

// How ŷ_0 is chosen when a sequence starts.
enum class StartPose {
  TrueFirstFrame,  // the target's recorded first frame (docs/method.md's default)
  MeanPose,        // the training mean pose placed at the target's first root position
};
std::string start_pose_code(StartPose start);  // "y0=true" "y0=mean"

struct HyperParameters {
  int hidden = 64;
  int layers = 1;
  float learning_rate = 3e-3f;
  int epochs = 60;
  int batch = 8;
  double w_rel = 1.0;      // the representation's own term (relative, or absolute for lstm-abs)
  double w_abs = 1.0;      // the absolute term of the proposed loss
  double w_bone = 0.0;     // the bone-length term (relative representations; loss.h)
  double w_contact = 0.0;  // the contact-timing term (relative representations;
  double w_contact_near = 0.0;  // contact_loss.h) and the near-contact distance term
  // The timing term's temperature τ (metres): its soft-argmin weighs a frame by exp(-d/τ), so a
  // small τ looks at the lowest centimetre of the hands' distance, where the true argmin is.
  double contact_temperature_m = 0.02;
  // Every generated frame keeps the start pose's bone lengths (relative LSTMs; kept_bones.h).
  bool keep_bones = false;
  // With kept bones, a left or right bone takes the mean of its and its mirror's length.
  bool symmetric_bones = false;
  int patience = 10;  // epochs without a better validation loss before stopping
  unsigned seed = 1;
  int threads = 2;
  double validation_fraction = 0.15;
  float clip_norm = 1.0f;
  // Small-data training. A run or model stored before these existed reads them as here (off);
  // default_hyperparameters() holds the chosen values.
  bool augment = false;          // per-epoch augmentation (trainer/augment.h)
  double aug_mirror = 0.5;       // probability of the mirrored scene (RL <-> LR)
  double aug_rotate_deg = 20.0;  // largest rotation about the vertical through the pair
  double aug_time_warp = 0.15;   // largest relative change of speed
  double aug_bone_scale = 0.03;  // largest relative change of one person's bone lengths
  double aug_translate_m = 0.2;  // largest horizontal shift of the pair
  double input_dropout = 0.0;    // per epoch, per frame and joint of A: the joint is lost
  double weight_decay = 0.0;     // decoupled from Adam's step (AdamW): θ -= lr·wd·θ
  // Where B may use either hand (BB), the loss is the lower of B's and B mirrored (loss.h).
  bool multi_answer = false;
  // Early stopping on held-back participants (every clip of theirs) instead of random clips.
  bool validate_by_participant = false;
  // At least this many clips per epoch: a small study's clips repeated (0: one pass).
  int epoch_clips = 0;
  // Augmentation and the repetition of clips are for small studies: with this many training
  // takes or more they are switched off for the run (and stored off). 0: no such limit.
  // Measured: they help the proposed method at 9-48 takes and hurt it at 477
  // (docs/decisions/2026-12-20-small-data-defaults.md).
  int small_data_takes = 0;
  // The fields a user gave by name (a flag, the Train page's form): the study-size rule
  // (for_training_set) leaves them as given. Stored with the run ("given", when there are any),
  // so a queued run a worker trains later keeps them too.
  std::set<std::string> given;
  // Each method's own hyper-parameters (the schema's entries its type declares, with its code
  // as owner), by name; one not here has its schema default. Read them with hyper_value()
  // (trainer/method_schema.h).
  std::map<std::string, double> own;

  std::string to_json() const;
  // Unknown keys are refused so a typo does not silently train with a default.
  static HyperParameters from_json(const std::string& json);
};

// Throws RefusedInput naming the first hyper-parameter out of its range. Training and
// the model-file reader share it, so a model file cannot carry a size training would refuse;
// the upper bounds keep every product of sizes far from overflow.
void check_hyperparameters(const HyperParameters& h);

// The defaults for a method (the measured choices of
// docs/decisions/2026-12-13-trainer-defaults.md).
HyperParameters default_hyperparameters(Method method);
// A command's `--hyper JSON`: the method's defaults with the object's keys replaced, and those
// keys given (hyper.given), as a flag is, so the study-size rule leaves them as typed. Throws
// RefusedInput naming --hyper when the text is not a JSON object, as from_json for a bad key.
HyperParameters hyperparameters_over_defaults(Method method, const std::string& json);

// The hyper-parameters a run of `method` on `training_takes` takes actually uses: from
// small_data_takes training takes on (a study that is not small), the fields a study's size
// decides (augmentation, clip repetition, the contact terms) take the method's large-study
// values, except those the user gave (hyper.given). default_hyperparameters() holds the
// small-study ones.
HyperParameters for_training_set(Method method, HyperParameters hyper, int training_takes);
// The same for a base model pretrained on `takes` simulated takes (`pairlab pretrain`, the
// default base): the size decides as for a study, but a base gets no contact terms unless they
// are given, whatever its size, because a small study fine-tunes from it.
HyperParameters for_pretraining(Method method, HyperParameters hyper, int takes);
// The fields for_training_set decides by the study's size, by schema name.
const std::vector<std::string>& fields_decided_by_study_size();

}  // namespace pairlab::trainer
