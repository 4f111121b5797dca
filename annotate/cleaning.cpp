#include "annotate/cleaning.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

#include "annotate/signal.h"

namespace pairlab::annotate {
namespace {

using nlohmann::json;

json parse_parameters(const CleaningStep& step) {
  try {
    json j = step.parameters.empty() ? json::object() : json::parse(step.parameters);
    if (!j.is_object()) throw CleaningError("");
    return j;
  } catch (const std::exception&) {
    throw CleaningError("cleaning step " + step.operation +
                        ": parameters are not a JSON object: " + step.parameters);
  }
}

template <typename T>
T field(const json& j, const std::string& op, const char* name) {
  if (!j.contains(name)) throw CleaningError(op + ": parameter '" + name + "' is missing");
  try {
    return j.at(name).get<T>();
  } catch (const std::exception&) {
    throw CleaningError(op + ": parameter '" + name + "' has the wrong type: " + j.at(name).dump());
  }
}

template <typename T>
T field_or(const json& j, const std::string& op, const char* name, T fallback) {
  return j.contains(name) ? field<T>(j, op, name) : fallback;
}

Hand mirrored_hand(Hand hand) {
  if (hand == Hand::Left) return Hand::Right;
  if (hand == Hand::Right) return Hand::Left;
  return hand;
}

Pose& person_of(Frame& frame, int person) {
  return person == 0 ? frame.a : frame.b;
}
const Pose& person_of(const Frame& frame, int person) {
  return person == 0 ? frame.a : frame.b;
}

double joint_weight(JointState state) {
  if (state == JointState::Tracked) return 1.0;
  if (state == JointState::Inferred) return 0.5;
  return 0.0;
}

}  // namespace

std::vector<Frame> swap_persons(std::vector<Frame> frames) {
  bool a_seen = false;
  bool b_seen = false;
  for (const Frame& f : frames) {
    a_seen = a_seen || !f.a.absent();
    b_seen = b_seen || !f.b.absent();
  }
  if (!a_seen || !b_seen) {
    throw CleaningError(std::string("swap-persons: the take has only one person (person ") +
                        (a_seen ? "B" : "A") + " is never tracked); nothing to swap");
  }
  for (Frame& f : frames) std::swap(f.a, f.b);
  return frames;
}

std::vector<Frame> trim(std::vector<Frame> frames, int start, int end) {
  if (frames.empty()) throw CleaningError("trim: the take has no frames");
  const int first = frames.front().index;
  const int last = frames.back().index;
  if (end < start) {
    throw CleaningError("trim: end frame " + std::to_string(end) + " is before start frame " +
                        std::to_string(start));
  }
  if (start < first || end > last) {
    throw CleaningError("trim: " + std::to_string(start) + ":" + std::to_string(end) +
                        " reaches outside the take's frames " + std::to_string(first) + ":" +
                        std::to_string(last));
  }
  std::erase_if(frames, [&](const Frame& f) { return f.index < start || f.index > end; });
  return frames;
}

std::vector<Frame> fill_gaps(const Layout& layout, std::vector<Frame> frames, int max_gap) {
  if (max_gap < 1) throw CleaningError("fill-gaps: max_gap must be at least 1 frame");
  const int n = static_cast<int>(frames.size());
  for (int person = 0; person < 2; ++person) {
    for (int j = 0; j < layout.joint_count(); ++j) {
      int k = 0;
      while (k < n) {
        if (person_of(frames[k], person).known(j)) {
          ++k;
          continue;
        }
        int end = k;
        while (end + 1 < n && !person_of(frames[end + 1], person).known(j)) ++end;
        const int before = k - 1;
        const int after = end + 1;
        if (before >= 0 && after < n && end - k + 1 <= max_gap) {
          const Pose& p0 = person_of(frames[before], person);
          const Pose& p1 = person_of(frames[after], person);
          const double t0 = frames[before].time_s;
          const double t1 = frames[after].time_s;
          for (int g = k; g <= end; ++g) {
            // Time when the clock is sane, frame position otherwise.
            const double s = t1 > t0 ? (frames[g].time_s - t0) / (t1 - t0)
                                     : static_cast<double>(g - before) / (after - before);
            Pose& p = person_of(frames[g], person);
            if (p.joint_count() != layout.joint_count()) p = Pose(layout.joint_count());
            p.position.col(j) = p0.position.col(j) +
                                static_cast<float>(s) * (p1.position.col(j) - p0.position.col(j));
            p.state[j] = JointState::Inferred;
          }
        }
        k = end + 1;
      }
    }
  }
  return frames;
}

std::string SmoothingParameters::to_json() const {
  json j;
  j["filter"] = filter;
  if (filter == "one-euro") {
    j["min_cutoff"] = min_cutoff_hz;
    j["beta"] = beta;
    j["d_cutoff"] = d_cutoff_hz;
  } else {
    j["window"] = window;
    j["order"] = order;
  }
  return j.dump();
}

SmoothingParameters SmoothingParameters::from_json(const std::string& text) {
  CleaningStep step;
  step.operation = kSmooth;
  step.parameters = text;
  const json j = parse_parameters(step);
  SmoothingParameters p;
  p.filter = field<std::string>(j, kSmooth, "filter");
  if (p.filter == "savitzky-golay") {
    p.window = field_or<int>(j, kSmooth, "window", p.window);
    p.order = field_or<int>(j, kSmooth, "order", p.order);
    if (p.window < 3 || p.window % 2 == 0) {
      throw CleaningError("smooth: window must be an odd number of frames >= 3, not " +
                          std::to_string(p.window));
    }
    if (p.order < 0 || p.order >= p.window) {
      throw CleaningError("smooth: order must be between 0 and window-1, not " +
                          std::to_string(p.order));
    }
  } else if (p.filter == "one-euro") {
    p.min_cutoff_hz = field_or<double>(j, kSmooth, "min_cutoff", p.min_cutoff_hz);
    p.beta = field_or<double>(j, kSmooth, "beta", p.beta);
    p.d_cutoff_hz = field_or<double>(j, kSmooth, "d_cutoff", p.d_cutoff_hz);
    if (!(p.min_cutoff_hz > 0.0) || !(p.d_cutoff_hz > 0.0) || !(p.beta >= 0.0)) {
      throw CleaningError("smooth: one-euro needs min_cutoff > 0, d_cutoff > 0 and beta >= 0");
    }
  } else {
    throw CleaningError("smooth: unknown filter '" + p.filter +
                        "' (use savitzky-golay or one-euro)");
  }
  return p;
}

std::vector<Frame> smooth(const Layout& layout, std::vector<Frame> frames,
                          const SmoothingParameters& parameters) {
  const SmoothingParameters p = SmoothingParameters::from_json(parameters.to_json());
  const int n = static_cast<int>(frames.size());
  const std::vector<Frame> original = frames;
  std::vector<double> values(n);
  std::vector<double> weights(n);
  for (int person = 0; person < 2; ++person) {
    for (int j = 0; j < layout.joint_count(); ++j) {
      for (int axis = 0; axis < 3; ++axis) {
        for (int k = 0; k < n; ++k) {
          const Pose& pose = person_of(original[k], person);
          const bool has = j < pose.joint_count() && pose.known(j);
          values[k] = has ? pose.position(axis, j) : 0.0;
          weights[k] = has ? joint_weight(pose.state[j]) : 0.0;
        }
        if (p.filter == "one-euro") {
          OneEuroFilter filter(p.min_cutoff_hz, p.beta, p.d_cutoff_hz);
          for (int k = 0; k < n; ++k) {
            if (weights[k] <= 0.0) {
              filter.reset();
              continue;
            }
            const double dt = k > 0 ? frames[k].time_s - frames[k - 1].time_s : 0.0;
            person_of(frames[k], person).position(axis, j) =
                static_cast<float>(filter(values[k], dt));
          }
        } else {
          const auto out = local_polynomial(values, weights, p.window / 2, p.order);
          for (int k = 0; k < n; ++k) {
            if (weights[k] > 0.0 && std::isfinite(out[k])) {
              person_of(frames[k], person).position(axis, j) = static_cast<float>(out[k]);
            }
          }
        }
      }
    }
  }
  return frames;
}

std::vector<Frame> mirror(const Layout& layout, std::vector<Frame> frames, float plane_x) {
  for (Frame& f : frames) {
    if (f.a.joint_count() == layout.joint_count()) f.a = mirrored(layout, f.a, plane_x);
    if (f.b.joint_count() == layout.joint_count()) f.b = mirrored(layout, f.b, plane_x);
  }
  return frames;
}

std::vector<Frame> apply_step(const Layout& layout, std::vector<Frame> frames,
                              const CleaningStep& step) {
  const json j = parse_parameters(step);
  const std::string& op = step.operation;
  if (op == kSwapPersons) return swap_persons(std::move(frames));
  if (op == kTrim) {
    return trim(std::move(frames), field<int>(j, op, "start"), field<int>(j, op, "end"));
  }
  if (op == kFillGaps) return fill_gaps(layout, std::move(frames), field<int>(j, op, "max_gap"));
  if (op == kSmooth) {
    return smooth(layout, std::move(frames), SmoothingParameters::from_json(step.parameters));
  }
  if (op == kMirror) {
    return mirror(layout, std::move(frames), field_or<float>(j, op, "plane_x", 0.0f));
  }
  throw CleaningError("unknown cleaning operation '" + op +
                      "' (use swap-persons, trim, fill-gaps, smooth or mirror)");
}

std::vector<Frame> replay(const Layout& layout, std::vector<Frame> frames,
                          const std::vector<CleaningStep>& steps) {
  for (const CleaningStep& step : steps) {
    if (step.active) frames = apply_step(layout, std::move(frames), step);
  }
  return frames;
}

Annotation cleaned_view(Annotation annotation, const std::vector<CleaningStep>& steps) {
  for (const CleaningStep& step : steps) {
    if (!step.active) continue;
    if (step.operation == kSwapPersons) {
      std::swap(annotation.hand_a, annotation.hand_b);
    } else if (step.operation == kMirror) {
      if (annotation.hand_a) annotation.hand_a = mirrored_hand(*annotation.hand_a);
      if (annotation.hand_b) annotation.hand_b = mirrored_hand(*annotation.hand_b);
    }
  }
  return annotation;
}

bool swaps_persons(const std::vector<CleaningStep>& steps) {
  bool swapped = false;
  for (const CleaningStep& step : steps) {
    if (step.active && step.operation == kSwapPersons) swapped = !swapped;
  }
  return swapped;
}

CleaningStep swap_persons_step() {
  CleaningStep s;
  s.operation = kSwapPersons;
  s.parameters = "{}";
  return s;
}

CleaningStep trim_step(int start, int end) {
  CleaningStep s;
  s.operation = kTrim;
  s.parameters = json{{"start", start}, {"end", end}}.dump();
  return s;
}

CleaningStep fill_gaps_step(int max_gap) {
  CleaningStep s;
  s.operation = kFillGaps;
  s.parameters = json{{"max_gap", max_gap}}.dump();
  return s;
}

CleaningStep smooth_step(const SmoothingParameters& parameters) {
  CleaningStep s;
  s.operation = kSmooth;
  s.parameters = SmoothingParameters::from_json(parameters.to_json()).to_json();
  return s;
}

CleaningStep mirror_step(float plane_x) {
  CleaningStep s;
  s.operation = kMirror;
  s.parameters = json{{"plane_x", plane_x}}.dump();
  return s;
}

}  // namespace pairlab::annotate
