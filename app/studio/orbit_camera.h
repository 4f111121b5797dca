// The skeleton viewer's camera: a perspective camera orbiting a target point, over the sensor's
// camera space (metres, +y up, +z away from the sensor, +x to the sensor's left). Plain math,
// no Qt, so the projection can be tested on its own.
//
// yaw 0 / pitch 0 looks from the sensor's side along +z, so the picture shows the pair as the
// sensor sees it (+x on the left of the image). Positive yaw swings the camera to the right
// around the target, positive pitch lifts it.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace pairlab::studio {

struct ScreenPoint {
  double x = 0.0;      // pixels, from the left
  double y = 0.0;      // pixels, from the top
  double depth = 0.0;  // metres along the viewing direction
};

struct OrbitCamera {
  Eigen::Vector3d target{0.0, 0.0, 3.0};  // the point the camera looks at
  double yaw_rad = 0.0;
  double pitch_rad = 0.0;
  double distance_m = 3.0;
  double fov_y_rad = 0.87;  // about 50 degrees
  static constexpr double kNearM = 0.05;
  static constexpr double kMinDistanceM = 0.3;
  static constexpr double kMaxDistanceM = 30.0;
  static constexpr double kMaxPitchRad = 1.5;  // just short of straight down/up

  Eigen::Vector3d eye() const;
  // Projection into a width x height viewport; empty when the point is behind the near plane.
  std::optional<ScreenPoint> project(const Eigen::Vector3d& point, double width,
                                     double height) const;

  // Mouse drag of (dx, dy) pixels: orbit, with pitch clamped.
  void orbit(double dx_px, double dy_px);
  // Wheel: positive steps move closer; distance is clamped.
  void zoom(double steps);
};

}  // namespace pairlab::studio
