#include "trainer/method.h"

#include <stdexcept>

#include "dataset/errors.h"
#include "trainer/method_schema.h"
#include "trainer/method_type.h"

namespace pairlab::trainer {

namespace {

std::size_t position_of(const MethodType& type) {
  const auto& table = method_table();
  for (std::size_t k = 0; k < table.size(); ++k) {
    if (table[k] == &type) return k;
  }
  throw std::logic_error(type.code() + " is not in the method table");
}

const MethodType& proposed_type() {
  for (const MethodType* type : method_table()) {
    if (type->proposed()) return *type;
  }
  throw std::logic_error("no method of the table is the proposed one");
}

}  // namespace

Method::Method() : Method(proposed_type()) {}
Method::Method(const MethodType& type) : at_(position_of(type)) {}
const MethodType& Method::type() const {
  return *method_table()[at_];
}

std::string method_code(Method method) {
  return method.type().code();
}

std::vector<Method> all_methods() {
  std::vector<Method> out;
  for (const MethodType* type : method_table()) out.emplace_back(*type);
  return out;
}

std::vector<Method> methods_compared_by_default() {
  std::vector<Method> out;
  for (const Method m : all_methods()) {
    if (m.type().compared_by_default()) out.push_back(m);
  }
  return out;
}

std::string method_codes_text(std::optional<Representation> only, const std::string& separator) {
  std::vector<const MethodType*> types{&proposed_type()};
  for (const MethodType* type : method_table()) {
    if (!type->proposed()) types.push_back(type);
  }
  std::string out;
  for (const MethodType* type : types) {
    if (only && type->representation() != *only) continue;
    out += (out.empty() ? "" : separator) + type->code();
  }
  return out;
}

Method method_from_code(const std::string& code) {
  std::string codes;
  const auto& table = method_table();
  for (std::size_t k = 0; k < table.size(); ++k) {
    if (table[k]->code() == code) return Method(*table[k]);
    codes += (k == 0 ? "" : k + 1 == table.size() ? " or " : ", ") + table[k]->code();
  }
  throw RefusedInput("unknown method '" + code + "' (use " + codes + ")");
}

std::string method_title(Method method) {
  return method_type(method).title();
}

// The registry of methods: one line per file of method types, in table 1's order (the
// conventional method first, the proposed one and its ablations after it). A line X(name) is
// the file's `std::vector<const MethodType*> name_method_types()` (trainer/method_vogt.cpp).
#define PAIRLAB_METHODS(X) \
  X(vogt)                  \
  X(lstm)                  \
  X(mean_pose)

#define PAIRLAB_DECLARE_METHODS(name) std::vector<const MethodType*> name##_method_types();
PAIRLAB_METHODS(PAIRLAB_DECLARE_METHODS)
#undef PAIRLAB_DECLARE_METHODS

const std::vector<const MethodType*>& method_table() {
  static const std::vector<const MethodType*> table = [] {
    std::vector<const MethodType*> t;
#define PAIRLAB_LIST_METHODS(name) \
  for (const MethodType* type : name##_method_types()) t.push_back(type);
    PAIRLAB_METHODS(PAIRLAB_LIST_METHODS)
#undef PAIRLAB_LIST_METHODS
    return t;
  }();
  return table;
}

const MethodType& method_type(Method method) {
  return method.type();
}

std::string start_pose_code(StartPose start) {
  return start == StartPose::TrueFirstFrame ? "y0=true" : "y0=mean";
}

namespace {

// The values of the fields a study's size decides, on a study that is not small: no
// augmentation and one pass over the clips (they cost the proposed method RMSE at the demo's 477
// training takes, docs/decisions/2026-12-20-small-data-defaults.md); the contact-timing term at
// 0.1 for the proposed method where B keeps symmetric bones (with them the demo's contact frame
// 5.75 against the conventional method's 5.86, RMSE and hand error still ahead; without kept
// bones the contact frame was not behind: docs/decisions/2026-12-24-pilot-studies.md, sixth
// session), no near-contact term. Not lstm-rel's or no-residual's with symmetric bones turned on:
// lstm-rel has no absolute term to hold B's hands where the timing term pushes them, and lost
// 6 cm RMSE with it (seventh session). The absolute methods never keep bones.
HyperParameters large_study_values(Method method, HyperParameters h) {
  h.augment = false;
  h.epoch_clips = 0;
  h.w_contact = method_type(method).proposed() && h.keep_bones && h.symmetric_bones ? 0.1 : 0.0;
  h.w_contact_near = 0.0;
  // The demo measured at 2 cm; at the small study's 5 mm its RMSE and hand error lost (seventh
  // session).
  h.contact_temperature_m = HyperParameters{}.contact_temperature_m;
  return h;
}

}  // namespace

HyperParameters default_hyperparameters(Method method) {
  // One set for all methods: docs/decisions/2026-12-13-trainer-defaults.md, and for small studies
  // docs/decisions/2026-12-20-small-data-defaults.md; a method's type changes what it measured
  // otherwise (MethodType::adjust_defaults).
  HyperParameters h;
  h.validate_by_participant = true;
  h.augment = true;
  h.epoch_clips = 96;
  h.small_data_takes = 120;
  h.multi_answer = true;
  // B keeps the start pose's bones (kept_bones.h): bone-length std 0 by construction, hand error
  // lower on pilots and the demo (docs/decisions/2026-12-24-pilot-studies.md, second section).
  h.keep_bones = method_type(method).representation() == Representation::Relative;
  // The proposed method's the mean of each left/right pair's (kept_bones.h): the start pose's
  // noise halved, the demo's contact frame reached with the timing term the size rule gives it
  // (pilot-studies.md, sixth session). Not lstm-rel's and no-residual's: with both on the demo
  // they lost RMSE and the contact frame, and neither was measured alone.
  h.symmetric_bones = h.keep_bones && method_type(method).proposed();
  // On a small study the proposed method times the contact with the timing term at 0.3, its
  // soft closest frame within 5 mm of the hands' closest distance: a held contact's distance
  // is a plateau of a centimetre or two, which at the 2 cm of large studies averages to its
  // middle. The pilots' contact frame 7.22 -> 4.95 (the conventional method's 6.05), RMSE level
  // (pilot-studies.md, seventh session).
  if (h.symmetric_bones) {
    h.w_contact = 0.3;
    h.contact_temperature_m = 0.005;
  }
  method_type(method).adjust_defaults(h);
  return h;
}

const std::vector<std::string>& fields_decided_by_study_size() {
  static const std::vector<std::string> names{"augment", "epoch_clips", "w_contact",
                                              "w_contact_near", "contact_temperature_m"};
  return names;
}

HyperParameters for_training_set(Method method, HyperParameters hyper, int training_takes) {
  if (hyper.small_data_takes <= 0 || training_takes < hyper.small_data_takes) return hyper;
  const HyperParameters large = large_study_values(method, hyper);
  for (const std::string& name : fields_decided_by_study_size()) {
    if (hyper.given.count(name)) continue;  // what a user asked for holds at any size
    const HyperField* field = hyper_field(name);
    field->set(hyper, field->value(large));
  }
  return hyper;
}

HyperParameters for_pretraining(Method method, HyperParameters hyper, int takes) {
  hyper = for_training_set(method, hyper, takes);
  // The pilots were measured fine-tuned from a base without them; one pretrained with them
  // (the matched base of the sixth session) was no better
  // (docs/decisions/2026-12-24-pilot-studies.md).
  const HyperParameters none;
  for (const char* name : {"w_contact", "w_contact_near", "contact_temperature_m"}) {
    const HyperField* field = hyper_field(name);
    if (!hyper.given.count(name)) field->set(hyper, field->value(none));
  }
  return hyper;
}

}  // namespace pairlab::trainer
