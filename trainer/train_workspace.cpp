#include "trainer/train_workspace.h"

#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "dataset/errors.h"
#include "trainer/method_type.h"

namespace pairlab::trainer {
namespace {

const HyperField& field_named(const std::string& name) {
  const HyperField* field = hyper_field(name);
  if (!field) throw RefusedInput("no hyper-parameter named '" + name + "'");
  return *field;
}

std::string number_text(double v) {
  std::ostringstream out;
  out << std::setprecision(10) << v;
  return out.str();
}

}  // namespace

TrainWorkspace::TrainWorkspace() {
  choose_method(method_code(Method()));  // the method table's default, as every command's
}

void TrainWorkspace::choose_method(const std::string& code) {
  hyper_ = default_hyperparameters(method_from_code(code));
  method_ = code;
}

void TrainWorkspace::reset() {
  choose_method(method_);
}

bool TrainWorkspace::uses(const HyperField& field) const {
  // The method's type says which entries it reads (Vogt has no LSTM, the absolute methods keep
  // no bones): the rule by which the CLI refuses a flag (app/cli/hyper_flags.h).
  return method_from_code(method_).type().reads(field);
}

std::vector<const HyperField*> TrainWorkspace::fields() const {
  std::vector<const HyperField*> out;
  for (const HyperField& field : hyper_schema())
    if (uses(field)) out.push_back(&field);
  return out;
}

double TrainWorkspace::value(const std::string& name) const {
  return field_named(name).value(hyper_);
}

std::string TrainWorkspace::set(const std::string& name, double value) {
  const HyperField& field = field_named(name);
  const std::string what = field.label + " (" + field.name + ")";
  if (!uses(field)) return what + " is " + field.owner + "'s own, not used by " + method_;
  if (field.kind == FieldKind::Flag) {
    field.set(hyper_, value != 0.0 ? 1.0 : 0.0);
    hyper_.given.insert(field.name);  // meant at any size of study (for_training_set)
    return {};
  }
  // The range check training makes (check_hyperparameters), so the form cannot hold what
  // `pairlab train` refuses.
  if (!field.in_range(value))
    return what + " must be " + field.range_text() + " (is " + number_text(value) + ")";
  if (field.kind != FieldKind::Real && value != static_cast<double>(static_cast<long long>(value)))
    return what + " must be a whole number (is " + number_text(value) + ")";
  field.set(hyper_, value);
  hyper_.given.insert(field.name);
  return {};
}

std::string TrainWorkspace::problem() const {
  try {
    check_hyperparameters(hyper_);
  } catch (const std::exception& e) {  // the range check's refusal, whatever its kind
    return e.what();
  }
  return {};
}

HyperParameters TrainWorkspace::crossval_hyper(const std::string& code) const {
  if (code == method_) return hyper_;
  HyperParameters h = default_hyperparameters(method_from_code(code));
  h.epochs = hyper_.epochs;
  h.patience = hyper_.patience;
  h.seed = hyper_.seed;
  return h;
}

CrossvalRequest TrainWorkspace::crossval_request(const CrossvalChoice& choice,
                                                 const annotate::LabelPolicy& labels) const {
  CrossvalRequest request;
  try {
    request.train_sizes = parse_train_sizes(choice.sizes);
  } catch (const std::exception& e) {
    throw RefusedInput(std::string("Sizes: ") + e.what());
  }
  if (choice.methods.empty()) throw RefusedInput("Choose at least one method.");
  if (choice.augment == "both")
    request.augment = {false, true};
  else if (choice.augment == "on" || choice.augment == "off")
    request.augment = {choice.augment == "on"};
  else
    throw RefusedInput("Augment must be both, on or off (is '" + choice.augment + "')");
  request.folds = choice.folds;
  request.labels = labels;
  request.seed = hyper_.seed;
  std::map<Method, HyperParameters> hyper;
  for (const std::string& code : choice.methods) {
    const Method method = method_from_code(code);
    request.methods.push_back(method);
    hyper[method] = crossval_hyper(code);
    try {
      check_hyperparameters(hyper[method]);
    } catch (const std::exception& e) {  // the range check's refusal, whatever its kind
      throw RefusedInput(code + ": " + e.what());
    }
  }
  request.hyper = [hyper](Method m) { return hyper.at(m); };
  return request;
}

std::optional<Id> TrainWorkspace::newest_run_of_row(std::size_t row) const {
  if (row >= results_.size() || results_[row].run_ids.empty()) return std::nullopt;
  return results_[row].run_ids.back();
}

void TrainWorkspace::select_run(std::optional<Id> run) {
  if (run != selected_run_) curve_.clear();
  selected_run_ = run;
}

}  // namespace pairlab::trainer
