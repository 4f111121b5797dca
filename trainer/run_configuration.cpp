#include "trainer/run_configuration.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace pairlab::trainer {
namespace {

constexpr const char* kLabels = "labels";
constexpr const char* kBothDirections = "both_directions";

}  // namespace

std::string RunConfiguration::to_json() const {
  nlohmann::json j = nlohmann::json::parse(hyper.to_json());
  if (labels) j[kLabels] = labels->code();
  j[kBothDirections] = clips.both_directions;
  return j.dump();
}

RunConfiguration RunConfiguration::from_json(const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("run configuration is not JSON: ") + e.what());
  }
  if (!j.is_object()) throw std::invalid_argument("run configuration must be a JSON object");
  RunConfiguration c;
  if (j.contains(kLabels)) {
    if (!j[kLabels].is_string())
      throw std::invalid_argument("run configuration: 'labels' must be a string");
    c.labels = annotate::LabelPolicy::from_code(j[kLabels].get<std::string>());
    j.erase(kLabels);
  }
  if (j.contains(kBothDirections)) {
    if (!j[kBothDirections].is_boolean())
      throw std::invalid_argument("run configuration: 'both_directions' must be true or false");
    c.clips.both_directions = j[kBothDirections].get<bool>();
    j.erase(kBothDirections);
  }
  c.hyper = HyperParameters::from_json(j.dump());
  return c;
}

std::string labels_text(const RunConfiguration& configuration) {
  return configuration.labels ? configuration.labels->code() : "not recorded";
}

}  // namespace pairlab::trainer
