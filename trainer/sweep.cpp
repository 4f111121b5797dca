#include "trainer/sweep.h"

#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "dataset/errors.h"
#include "dataset/number_text.h"
#include "trainer/method_schema.h"

namespace pairlab::trainer {
namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(' ') + 1 - first);
}

std::vector<std::string> items(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, separator);) {
    item = trimmed(item);
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// A value as JSON: a whole number stays whole (hidden=64 is an integer key).
std::string json_value(const std::string& key, const std::string& text) {
  if (text == "true" || text == "false") return text;
  if (read_whole_number(text)) return text;
  std::string problem;
  const auto real = read_real_number(text, &problem);
  if (!real) {
    throw UsageError("--grid " + key + ": " + shown_number_text(text) + " " + problem);
  }
  return nlohmann::json(*real).dump();
}

HyperParameters with_values(const HyperParameters& base,
                            const std::vector<std::pair<std::string, std::string>>& values) {
  auto json = nlohmann::json::parse(base.to_json());
  for (const auto& [key, value] : values) json[key] = nlohmann::json::parse(value);
  HyperParameters h = HyperParameters::from_json(json.dump());
  // A grid's values are asked for at any size of study (for_training_set).
  for (const auto& value : values) h.given.insert(value.first);
  return h;
}

}  // namespace

std::vector<GridAxis> parse_grid(const std::string& text) {
  std::vector<GridAxis> grid;
  std::set<std::string> seen;
  for (const std::string& axis : items(text, ';')) {
    const auto equals = axis.find('=');
    if (equals == std::string::npos) {
      throw UsageError("--grid: '" + axis + "' is not key=value,value");
    }
    GridAxis a;
    a.key = trimmed(axis.substr(0, equals));
    const HyperField* field = hyper_field_by_word(a.key);
    if (!field) {
      throw UsageError("--grid: '" + a.key + "' is not a hyper-parameter");
    }
    a.key = field->name;
    if (a.key == "seed" || a.key == "threads") {
      throw UsageError("--grid: " + a.key + " is not swept (use --seed / --threads)");
    }
    if (!seen.insert(a.key).second) {
      throw UsageError("--grid: " + a.key + " is given twice");
    }
    for (const std::string& value : items(axis.substr(equals + 1), ','))
      a.values.push_back(json_value(a.key, value));
    if (a.values.empty()) throw UsageError("--grid: " + a.key + " has no values");
    // Each value must be one the key takes, said before anything is queued.
    for (const std::string& value : a.values) {
      try {
        (void)with_values(HyperParameters{}, {{a.key, value}});
      } catch (const std::exception& e) {
        throw UsageError("--grid " + a.key + "=" + value + ": " + e.what());
      }
    }
    grid.push_back(std::move(a));
  }
  if (grid.empty()) throw UsageError("--grid: no hyper-parameters given");
  return grid;
}

std::vector<SweepPoint> sweep_points(const RunRequest& base, const std::vector<GridAxis>& grid) {
  std::vector<SweepPoint> points{SweepPoint{{}, base}};
  for (const GridAxis& axis : grid) {
    std::vector<SweepPoint> next;
    for (const SweepPoint& point : points) {
      for (const std::string& value : axis.values) {
        SweepPoint p = point;
        p.values.emplace_back(axis.key, value);
        next.push_back(std::move(p));
      }
    }
    points = std::move(next);
  }
  for (SweepPoint& p : points) {
    p.request.hyper = with_values(base.hyper, p.values);
    check_hyperparameters(p.request.hyper);
  }
  return points;
}

}  // namespace pairlab::trainer
