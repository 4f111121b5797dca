#include "trainer/method.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace pairlab::trainer {

std::string method_code(Method method) {
  switch (method) {
    case Method::Proposed:
      return "proposed";
    case Method::LstmAbsolute:
      return "lstm-abs";
    case Method::LstmRelative:
      return "lstm-rel";
    case Method::NoResidual:
      return "no-residual";
    case Method::Vogt:
      return "vogt";
  }
  return "?";
}

std::vector<Method> all_methods() {
  return {Method::Vogt, Method::LstmAbsolute, Method::LstmRelative, Method::Proposed,
          Method::NoResidual};
}

Method method_from_code(const std::string& code) {
  for (Method m : all_methods()) {
    if (method_code(m) == code) return m;
  }
  throw std::invalid_argument("unknown method '" + code +
                              "' (use proposed, lstm-abs, lstm-rel, no-residual or vogt)");
}

std::string method_title(Method method) {
  switch (method) {
    case Method::Proposed:
      return "proposed (residual LSTM + both losses)";
    case Method::LstmAbsolute:
      return "LSTM + absolute representation";
    case Method::LstmRelative:
      return "LSTM + relative representation";
    case Method::NoResidual:
      return "proposed loss, no residual path";
    case Method::Vogt:
      return "conventional (Vogt et al.)";
  }
  return "?";
}

std::string start_pose_code(StartPose start) {
  return start == StartPose::TrueFirstFrame ? "y0=true" : "y0=mean";
}

std::string HyperParameters::to_json() const {
  nlohmann::json j{{"hidden", hidden},
                   {"layers", layers},
                   {"learning_rate", learning_rate},
                   {"epochs", epochs},
                   {"batch", batch},
                   {"w_rel", w_rel},
                   {"w_abs", w_abs},
                   {"patience", patience},
                   {"seed", seed},
                   {"threads", threads},
                   {"validation_fraction", validation_fraction},
                   {"clip_norm", clip_norm},
                   {"vogt_window", vogt_window},
                   {"vogt_pca_input", vogt_pca_input},
                   {"vogt_pca_output", vogt_pca_output},
                   {"vogt_hidden", vogt_hidden}};
  return j.dump();
}

HyperParameters HyperParameters::from_json(const std::string& text) {
  HyperParameters h;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("hyper-parameters are not JSON: ") + e.what());
  }
  if (!j.is_object()) throw std::invalid_argument("hyper-parameters must be a JSON object");
  for (const auto& [key, value] : j.items()) {
    try {
      if (key == "hidden")
        h.hidden = value.get<int>();
      else if (key == "layers")
        h.layers = value.get<int>();
      else if (key == "learning_rate")
        h.learning_rate = value.get<float>();
      else if (key == "epochs")
        h.epochs = value.get<int>();
      else if (key == "batch")
        h.batch = value.get<int>();
      else if (key == "w_rel")
        h.w_rel = value.get<double>();
      else if (key == "w_abs")
        h.w_abs = value.get<double>();
      else if (key == "patience")
        h.patience = value.get<int>();
      else if (key == "seed")
        h.seed = value.get<unsigned>();
      else if (key == "threads")
        h.threads = value.get<int>();
      else if (key == "validation_fraction")
        h.validation_fraction = value.get<double>();
      else if (key == "clip_norm")
        h.clip_norm = value.get<float>();
      else if (key == "vogt_window")
        h.vogt_window = value.get<int>();
      else if (key == "vogt_pca_input")
        h.vogt_pca_input = value.get<int>();
      else if (key == "vogt_pca_output")
        h.vogt_pca_output = value.get<int>();
      else if (key == "vogt_hidden")
        h.vogt_hidden = value.get<int>();
      else
        throw std::invalid_argument("unknown hyper-parameter '" + key + "'");
    } catch (const nlohmann::json::exception&) {
      throw std::invalid_argument("hyper-parameter '" + key + "' has the wrong type");
    }
  }
  return h;
}

HyperParameters default_hyperparameters(Method method) {
  (void)method;  // one set for all five: measured in docs/decisions/2026-12-13-trainer-defaults.md
  return HyperParameters{};
}

}  // namespace pairlab::trainer
