#include "trainer/method_schema.h"

#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "dataset/errors.h"
#include "trainer/method_type.h"

namespace pairlab::trainer {
namespace {

using H = HyperParameters;

HyperField whole(std::string name, int HyperParameters::*member, double low, double high,
                 std::string label, std::string help, std::string owner = "") {
  HyperField f;
  f.name = std::move(name);
  f.kind = FieldKind::Whole;
  f.low = low;
  f.high = high;
  f.label = std::move(label);
  f.help = std::move(help);
  f.owner = std::move(owner);
  f.member = member;
  return f;
}

template <class R>
HyperField real(std::string name, R HyperParameters::*member, double low, double high,
                std::string label, std::string help) {
  HyperField f;
  f.name = std::move(name);
  f.kind = FieldKind::Real;
  f.low = low;
  f.high = high;
  f.label = std::move(label);
  f.help = std::move(help);
  f.member = member;
  return f;
}

HyperField flag(std::string name, bool HyperParameters::*member, std::string label,
                std::string help) {
  HyperField f;
  f.name = std::move(name);
  f.kind = FieldKind::Flag;
  f.high = 1.0;
  f.label = std::move(label);
  f.help = std::move(help);
  f.member = member;
  return f;
}

HyperField with_alias(HyperField f, std::string alias) {
  f.alias = std::move(alias);
  return f;
}
HyperField open_range(HyperField f, bool low_open, bool high_open) {
  f.low_open = low_open;
  f.high_open = high_open;
  return f;
}

std::vector<HyperField> make_schema() {
  HyperField seed;
  seed.name = "seed";
  seed.kind = FieldKind::Seed;
  seed.low = 0.0;
  seed.high = 4294967295.0;
  seed.label = "Seed";
  seed.help = "random seed of the initial weights, the clip order and the augmentation";
  seed.member = &H::seed;
  HyperField w_bone = real("w_bone", &H::w_bone, 0.0, 1e6, "Bone-length weight",
                           "weight of the bone-length term (relative methods; 0: off)");
  w_bone.stored_when_set = true;
  HyperField w_contact = real("w_contact", &H::w_contact, 0.0, 1e6, "Contact-timing weight",
                              "weight of the contact-timing term (relative methods; 0: off)");
  w_contact.stored_when_set = true;
  HyperField w_contact_near =
      real("w_contact_near", &H::w_contact_near, 0.0, 1e6, "Near-contact weight",
           "weight of the hands' distance near the true contact (relative methods; 0: off)");
  w_contact_near.stored_when_set = true;
  HyperField contact_temperature = open_range(
      real("contact_temperature_m", &H::contact_temperature_m, 0.0, 1.0,
           "Contact-timing temperature (m)",
           "how far above the hands' closest distance a frame still counts for the contact-timing "
           "term's soft closest frame, metres (relative methods)"),
      true, false);
  contact_temperature.stored_when_set = true;  // runs before it used 2 cm
  HyperField keep_bones =
      flag("keep_bones", &H::keep_bones, "Keep bone lengths",
           "every generated frame keeps B's bone lengths of the start pose (relative methods)");
  keep_bones.stored_when_set = true;
  HyperField symmetric_bones =
      flag("symmetric_bones", &H::symmetric_bones, "Symmetric bone lengths",
           "kept bones: a left or right bone takes the mean of its and its mirror's length in the "
           "start pose (relative methods)");
  symmetric_bones.stored_when_set = true;
  // Shared fields first, in the order the form shows them; then each method's own.
  return {
      whole("hidden", &H::hidden, 1, 4096, "Hidden units", "LSTM hidden size"),
      whole("layers", &H::layers, 1, 8, "Layers", "LSTM layers"),
      with_alias(open_range(real("learning_rate", &H::learning_rate, 0.0, 1.0, "Learning rate",
                                 "Adam learning rate"),
                            true, true),
                 "lr"),
      whole("epochs", &H::epochs, 1, 1000000, "Epochs (max)", "maximum epochs"),
      whole("batch", &H::batch, 1, 100000, "Batch (clips)", "clips per mini-batch"),
      real("w_rel", &H::w_rel, 0.0, 1e6, "Representation weight",
           "weight of the representation's own loss term"),
      real("w_abs", &H::w_abs, 0.0, 1e6, "Absolute weight",
           "weight of the absolute-position loss term"),
      w_bone,
      w_contact,
      w_contact_near,
      contact_temperature,
      keep_bones,
      symmetric_bones,
      whole("patience", &H::patience, 1, 1000000, "Patience (epochs)",
            "early-stopping patience in epochs"),
      seed,
      whole("threads", &H::threads, 1, 64, "Threads", "threads"),
      open_range(real("validation_fraction", &H::validation_fraction, 0.0, 1.0, "Validation share",
                      "share of the training takes held back for early stopping (0: none, train "
                      "the epochs given)"),
                 false, true),
      real("clip_norm", &H::clip_norm, 0.0, 1e6, "Gradient clip norm",
           "largest gradient norm of a step (0: no clipping)"),
      flag("augment", &H::augment, "Augmentation",
           "per-epoch augmentation of the training clips (docs/trainer.md)"),
      real("aug_mirror", &H::aug_mirror, 0.0, 1.0, "Mirror probability",
           "probability of the mirrored scene (RL <-> LR)"),
      real("aug_rotate_deg", &H::aug_rotate_deg, 0.0, 180.0, "Rotation (degrees)",
           "largest rotation about the vertical through the pair"),
      real("aug_time_warp", &H::aug_time_warp, 0.0, 0.5, "Time warp",
           "largest relative change of speed"),
      real("aug_bone_scale", &H::aug_bone_scale, 0.0, 0.3, "Bone scale",
           "largest relative change of one person's bone lengths"),
      real("aug_translate_m", &H::aug_translate_m, 0.0, 2.0, "Shift (m)",
           "largest horizontal shift of the pair"),
      open_range(real("input_dropout", &H::input_dropout, 0.0, 1.0, "Input dropout",
                      "per epoch, frame and joint of A: the chance the joint is lost"),
                 false, true),
      real("weight_decay", &H::weight_decay, 0.0, 1.0, "Weight decay",
           "decoupled weight decay (AdamW)"),
      flag("multi_answer", &H::multi_answer, "Either hand",
           "where B may use either hand, the loss is the lower of B's and B mirrored"),
      flag("validate_by_participant", &H::validate_by_participant, "Validate on participants",
           "early stopping on held-back participants instead of random clips"),
      whole("epoch_clips", &H::epoch_clips, 0, 1000000, "Clips per epoch",
            "at least this many clips per epoch, a small study's repeated (0: one pass)"),
      whole("small_data_takes", &H::small_data_takes, 0, 1000000, "Small study below (takes)",
            "augmentation and repetition are off from this many training takes (0: no limit)"),
  };
}

// The shared fields, then each method's own (its type's), owned by its code.
std::vector<HyperField> make_full_schema() {
  std::vector<HyperField> out = make_schema();
  const HyperParameters defaults;
  for (HyperField& f : out) f.default_value = f.value(defaults);
  for (const MethodType* type : method_table()) {
    for (HyperField f : type->own_hyperparameters()) {
      f.owner = type->code();
      f.member = std::monostate{};
      out.push_back(std::move(f));
    }
  }
  return out;
}

std::string number_text(double v) {
  std::ostringstream out;
  out << std::setprecision(10) << v;
  return out.str();
}

}  // namespace

const std::vector<HyperField>& hyper_schema() {
  static const std::vector<HyperField> schema = make_full_schema();
  return schema;
}

const HyperField* hyper_field(const std::string& name) {
  for (const HyperField& f : hyper_schema()) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

HyperField whole_field(std::string name, double low, double high, double default_value,
                       std::string label, std::string help) {
  HyperField f;
  f.name = std::move(name);
  f.kind = FieldKind::Whole;
  f.low = low;
  f.high = high;
  f.default_value = default_value;
  f.label = std::move(label);
  f.help = std::move(help);
  return f;
}

double hyper_value(const HyperParameters& h, const std::string& name) {
  const HyperField* f = hyper_field(name);
  if (!f) throw InternalError("'" + name + "' is not a hyper-parameter of the schema");
  return f->value(h);
}

const HyperField* hyper_field_by_word(const std::string& word) {
  for (const HyperField& f : hyper_schema()) {
    if (word == f.name || (!f.alias.empty() && (word == f.alias || word == "--" + f.alias)) ||
        word == f.flag() || "--" + word == f.flag()) {
      return &f;
    }
  }
  return nullptr;
}

std::string HyperField::flag() const {
  std::string out = "--" + name;
  for (char& c : out) {
    if (c == '_') c = '-';
  }
  return out;
}

std::string HyperField::range_text() const {
  if (kind == FieldKind::Flag) return "true or false";
  if (!low_open && !high_open) return number_text(low) + ".." + number_text(high);
  return std::string("in ") + (low_open ? "(" : "[") + number_text(low) + ", " + number_text(high) +
         (high_open ? ")" : "]");
}

double HyperField::value(const HyperParameters& h) const {
  return std::visit(
      [&](auto m) {
        if constexpr (std::is_same_v<decltype(m), std::monostate>) {
          const auto found = h.own.find(name);
          return found == h.own.end() ? default_value : found->second;
        } else {
          return static_cast<double>(h.*m);
        }
      },
      member);
}

void HyperField::set(HyperParameters& h, double v) const {
  std::visit(
      [&](auto m) {
        if constexpr (std::is_same_v<decltype(m), std::monostate>) {
          // Rounded as a member of its kind would be.
          switch (kind) {
            case FieldKind::Whole:
              h.own[name] = static_cast<int>(v);
              break;
            case FieldKind::Seed:
              h.own[name] = static_cast<unsigned>(v);
              break;
            case FieldKind::Flag:
              h.own[name] = v != 0.0 ? 1.0 : 0.0;
              break;
            case FieldKind::Real:
              h.own[name] = v;
              break;
          }
        } else {
          using T = std::remove_reference_t<decltype(h.*m)>;
          if constexpr (std::is_same_v<T, bool>) {
            h.*m = v != 0.0;
          } else {
            h.*m = static_cast<T>(v);
          }
        }
      },
      member);
}

bool HyperField::in_range(double v) const {
  // Written so that NaN fails every comparison and is refused.
  const bool above = low_open ? v > low : v >= low;
  const bool below = high_open ? v < high : v <= high;
  return above && below && std::isfinite(v);
}

std::string HyperParameters::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  const HyperParameters defaults;
  for (const HyperField& f : hyper_schema()) {
    if (f.stored_when_set && f.value(*this) == f.value(defaults)) continue;
    std::visit(
        [&](auto m) {
          if constexpr (std::is_same_v<decltype(m), std::monostate>) {
            // Written as a member of its kind would be ("vogt_window":10, as before it was
            // Vogt's own).
            const double v = f.value(*this);
            switch (f.kind) {
              case FieldKind::Whole:
                j[f.name] = static_cast<int>(v);
                break;
              case FieldKind::Seed:
                j[f.name] = static_cast<unsigned>(v);
                break;
              case FieldKind::Flag:
                j[f.name] = v != 0.0;
                break;
              case FieldKind::Real:
                j[f.name] = v;
                break;
            }
          } else {
            j[f.name] = this->*m;
          }
        },
        f.member);
  }
  if (!given.empty()) j["given"] = given;  // a sorted list of the fields' names
  return j.dump();
}

HyperParameters HyperParameters::from_json(const std::string& text) {
  HyperParameters h;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw RefusedInput(std::string("hyper-parameters are not JSON: ") + e.what());
  }
  if (!j.is_object()) throw RefusedInput("hyper-parameters must be a JSON object");
  for (const auto& item : j.items()) {
    const std::string key = item.key();
    const nlohmann::json& value = item.value();
    if (key == "given") {
      if (!value.is_array()) throw RefusedInput("hyper-parameter 'given' must be a list of names");
      for (const nlohmann::json& name : value) {
        if (!name.is_string() || !hyper_field(name.get<std::string>())) {
          throw RefusedInput("hyper-parameter 'given' names " + name.dump() +
                             ", not a hyper-parameter");
        }
        h.given.insert(name.get<std::string>());
      }
      continue;
    }
    const HyperField* f = hyper_field(key);
    // Unknown keys are refused so a typo does not silently train with a default.
    if (!f) throw RefusedInput("unknown hyper-parameter '" + key + "'");
    // Checked before reading: nlohmann's get<int>() of 1e10 or get<unsigned>() of -1 wraps.
    switch (f->kind) {
      case FieldKind::Whole:
        if (!value.is_number_integer() || value.get<std::int64_t>() < INT32_MIN ||
            value.get<std::int64_t>() > INT32_MAX) {
          throw RefusedInput("hyper-parameter '" + key + "' must be a whole number");
        }
        f->set(h, static_cast<double>(value.get<std::int64_t>()));
        break;
      case FieldKind::Seed:
        if (!value.is_number_unsigned() || value.get<std::uint64_t>() > UINT32_MAX) {
          throw RefusedInput("hyper-parameter '" + key + "' must be a whole number 0..4294967295");
        }
        f->set(h, static_cast<double>(value.get<std::uint64_t>()));
        break;
      case FieldKind::Real:
        if (!value.is_number()) {
          throw RefusedInput("hyper-parameter '" + key + "' must be a number");
        }
        // A float member reads the double and rounds it, as get<float>() did.
        f->set(h, value.get<double>());
        break;
      case FieldKind::Flag:
        if (!value.is_boolean()) {
          throw RefusedInput("hyper-parameter '" + key + "' must be true or false");
        }
        f->set(h, value.get<bool>() ? 1.0 : 0.0);
        break;
    }
  }
  return h;
}

HyperParameters hyperparameters_over_defaults(Method method, const std::string& json) {
  nlohmann::json merged = nlohmann::json::parse(default_hyperparameters(method).to_json());
  nlohmann::json keys;
  try {
    keys = nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception& e) {
    throw RefusedInput(std::string("--hyper is not JSON: ") + e.what());
  }
  if (!keys.is_object())
    throw RefusedInput("--hyper must be a JSON object, e.g. '{\"epochs\": 5}'");
  merged.update(keys);
  HyperParameters h = HyperParameters::from_json(merged.dump());
  for (const auto& item : keys.items()) {
    if (item.key() != "given") h.given.insert(item.key());
  }
  return h;
}

void check_hyperparameters(const HyperParameters& h) {
  for (const HyperField& f : hyper_schema()) {
    if (f.kind == FieldKind::Flag) continue;
    const double v = f.value(h);
    if (!f.in_range(v)) {
      throw RefusedInput("hyper-parameter out of range: " + f.name + " must be " + f.range_text() +
                         " (is " + number_text(v) + ")");
    }
  }
  // The one rule across fields: with both weights 0 there is no loss to train on.
  if (h.w_rel + h.w_abs <= 0.0) {
    throw RefusedInput(
        "hyper-parameter out of range: loss weights must be finite, non-negative and not both 0");
  }
}

}  // namespace pairlab::trainer
