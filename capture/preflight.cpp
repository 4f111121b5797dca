#include "capture/preflight.h"

#include <cmath>
#include <cstdio>

namespace pairlab::capture {
namespace {

std::string metres(double m) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f m", m);
  return buffer;
}

}  // namespace

bool PreflightReport::ok() const {
  for (const auto& check : checks) {
    if (!check.ok) return false;
  }
  return !checks.empty();
}

std::string PreflightReport::summary() const {
  for (const auto& check : checks) {
    if (!check.ok) return check.name + ": " + check.detail;
  }
  return "ready";
}

PreflightReport run_preflight(const PreflightInput& in, const PreflightOptions& options) {
  PreflightReport report;
  auto add = [&](std::string name, bool ok, std::string detail) {
    report.checks.push_back({std::move(name), ok, std::move(detail)});
  };
  add("sensor", in.sensor_open,
      in.sensor_open ? "open" : (in.sensor_error.empty() ? "no sensor open" : in.sensor_error));
  const bool streaming = in.sensor_open && in.since_last_frame_s <= options.max_frame_age_s;
  // since_last_frame_s stays at its "never" value (1e9 s) until the first frame arrives.
  const bool no_frame_yet = in.since_last_frame_s >= 1e8;
  add("streaming", streaming,
      streaming ? "frames arriving"
      : no_frame_yet
          ? "no frame yet"
          : "no frame for " + std::to_string(std::llround(in.since_last_frame_s * 1000)) + " ms");
  add("tracker", in.tracker_running, in.tracker_running ? "running" : "body tracker not running");

  const bool two = in.bodies_in_view == 2 && in.a && in.b;
  std::string bodies_detail = std::to_string(in.bodies_in_view) + " bodies in view";
  if (in.bodies_in_view == 2 && !two) bodies_detail = "two bodies but A or B not found";
  if (in.bodies_in_view > 2) bodies_detail += "; ask everyone but the two performers to step out";
  add("bodies", two, two ? "two bodies" : bodies_detail);

  std::string range_detail;
  bool in_range = in.a.has_value() && in.b.has_value();
  for (const auto& [label, centre] : {std::pair{"A", in.a}, std::pair{"B", in.b}}) {
    if (!centre) continue;
    const double z = centre->z();
    if (z < options.min_distance_m || z > options.max_distance_m) {
      in_range = false;
      range_detail += std::string(range_detail.empty() ? "" : "; ") + label + " is at " +
                      metres(z) + " (" + metres(options.min_distance_m) + " to " +
                      metres(options.max_distance_m) + " needed)";
    }
  }
  if (in_range) range_detail = "A at " + metres(in.a->z()) + ", B at " + metres(in.b->z());
  if (range_detail.empty()) range_detail = "A or B not in view";
  add("range", in_range, range_detail);

  bool sides = false;
  std::string sides_detail = "A or B not in view";
  if (in.a && in.b) {
    sides = options.a_side * (in.a->x() - in.b->x()) > 0.0f;
    const char* a_where = options.a_side > 0 ? "the sensor's left" : "the sensor's right";
    sides_detail = sides ? std::string("A on ") + a_where
                         : std::string("A should stand on ") + a_where + " of B: swap places";
  }
  add("sides", sides, sides_detail);
  return report;
}

}  // namespace pairlab::capture
