// A method as one object: everything that makes the methods of table 1 differ lives in one
// MethodType each, registered in one table (method_table(), trainer/method.cpp). The trainer,
// the generator, the model file, the report, the CLI and the studio ask the method's type
// instead of testing which method it is, so adding a method is one new type and one line in
// the table.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "trainer/features.h"
#include "trainer/loss.h"
#include "trainer/method.h"
#include "trainer/method_schema.h"
#include "trainer/threads.h"

namespace pairlab::trainer {

struct Model;
class Objective;

// The paper's table 1 numbers for a method (test split).
struct PaperRow {
  double rmse_cm, bone_std_cm, contact_frame_error, hand_error_cm;
};

// One generated frame at a time, for the live Generator: `held` is the encoded input pose,
// `prev` the generated features of the previous frame (ŷ_{f-1}, the start pose on the first
// call), overwritten with this frame's. Every buffer is allocated in the constructor.
class GeneratorStep {
 public:
  virtual ~GeneratorStep() = default;
  virtual void reset() = 0;
  virtual void step(const Eigen::VectorXf& held, Eigen::VectorXf& prev, bool first) = 0;
};

// What a method's model-file section holds, read from the file's description.
struct SectionSize {
  std::ptrdiff_t parameters = 0;  // the network's parameter count
  std::uint64_t numbers = 0;      // the section's numbers after the parameters
};

class MethodType {
 public:
  virtual ~MethodType() = default;
  virtual std::string code() const = 0;   // "proposed"
  virtual std::string title() const = 0;  // the row label of table 1
  virtual std::optional<PaperRow> paper_row() const = 0;
  virtual Representation representation() const = 0;
  // The paper's method: the default of every command and form, first in every list.
  virtual bool proposed() const { return false; }
  // Checked by default where the studio compares methods (its cross-validation tab).
  virtual bool compared_by_default() const { return proposed(); }
  // Whether the method reads this shared hyper-parameter (the form shows only those it reads);
  // its own ones (the schema's owner) are always its.
  virtual bool uses(const std::string& shared_field) const = 0;
  // Whether a run of this method reads `field` at all: a shared field when uses() says so, a
  // method's own field when it is this method's. The CLI refuses a flag or grid key the method
  // does not read (its value would change nothing), the form does not show it.
  bool reads(const HyperField& field) const {
    return field.shared() ? uses(field.name) : field.owner == code();
  }
  // The LSTM's residual path: ŷ_f = ŷ_{f-1} + change (false for methods without one).
  virtual bool residual_path() const = 0;
  // The loss terms the objective minimises.
  virtual LossSpec loss(const HyperParameters& hyper) const = 0;
  // Everything fitted to the training clips before the parameters exist (Vogt's PCA).
  virtual void prepare(Model& model, const std::vector<EncodedClip>& train) const = 0;
  // Sizes and draws model.parameters.
  virtual void initialise(Model& model, std::mt19937& rng) const = 0;
  // The objective on `clips` (which must outlive it).
  virtual std::unique_ptr<Objective> objective(const Model& model,
                                               const std::vector<EncodedClip>& clips,
                                               ThreadPool& pool) const = 0;
  virtual std::unique_ptr<GeneratorStep> generator_step(const Model& model) const = 0;
  // Its own hyper-parameters (schema entries; the owner is its code), stored as
  // HyperParameters::own.
  virtual std::vector<HyperField> own_hyperparameters() const { return {}; }
  // Its section of the model file (trainer/model_file.h): entries of the description and
  // numbers after the parameters, kept in Model::section. model_section_size reads the entries
  // of a file's description, at most `most` numbers each, refusing (RefusedInput naming the
  // entry) what does not match model.hyper; read_model_section then takes the numbers, which
  // are all finite.
  virtual void write_model_section(const Model&, nlohmann::json& /*description*/,
                                   std::vector<float>& /*numbers*/) const {}
  virtual SectionSize model_section_size(const Model& model, const nlohmann::json& description,
                                         std::uint64_t most) const = 0;
  virtual void read_model_section(Model&, const nlohmann::json& /*description*/,
                                  const float* /*numbers*/) const {}
  // Where this method's measured defaults differ from the shared ones (default_hyperparameters).
  virtual void adjust_defaults(HyperParameters&) const {}
  // The report's words for the network's size ("hidden 64 · 1 layer") and, after the shared
  // training settings, for the loss weights this method uses (" · weights 1/2", or "").
  virtual std::string size_text(const HyperParameters& hyper) const = 0;
  virtual std::string loss_weights_text(const HyperParameters& hyper) const = 0;
};

// The shared fields only a method generating relative positions reads: the bone-length and
// contact terms, which act on the relative outputs, and kept bones.
bool relative_only(const std::string& shared_field);

// A method without an LSTM that generates absolute positions with one loss term (the
// conventional method, the mean-pose floor): it reads none of the LSTM's size, none of the
// relative methods' fields and no loss weight, since its one term's weight only scales the loss,
// which Adam's step does not see.
class AbsoluteBaseline : public MethodType {
 public:
  Representation representation() const final { return Representation::Absolute; }
  bool residual_path() const final { return false; }
  bool uses(const std::string& shared_field) const final;
  LossSpec loss(const HyperParameters& hyper) const final;
  // One term of fixed weight: the weights do not describe the run.
  std::string loss_weights_text(const HyperParameters&) const final { return ""; }
};

// Every method, in table 1's order (conventional first).
const std::vector<const MethodType*>& method_table();
const MethodType& method_type(Method method);  // method.type()

}  // namespace pairlab::trainer
