#include "app/studio/orbit_camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace pairlab::studio {
namespace {
constexpr double kRadPerPixel = 0.008;
constexpr double kZoomPerStep = 0.9;
}  // namespace

Eigen::Vector3d OrbitCamera::eye() const {
  const double c = std::cos(pitch_rad);
  // yaw 0: behind the target on the sensor's side (-z); positive yaw towards -x, the image's
  // right when seen from the sensor.
  const Eigen::Vector3d offset(-std::sin(yaw_rad) * c, std::sin(pitch_rad), -std::cos(yaw_rad) * c);
  return target + distance_m * offset;
}

std::optional<ScreenPoint> OrbitCamera::project(const Eigen::Vector3d& point, double width,
                                                double height) const {
  const Eigen::Vector3d eye_pos = eye();
  const Eigen::Vector3d forward = (target - eye_pos).normalized();
  // Right-handed camera space: looking along +z with +y up, the viewer's right is -x.
  Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitY());
  if (right.squaredNorm() < 1e-12) right = Eigen::Vector3d(-1.0, 0.0, 0.0);
  right.normalize();
  const Eigen::Vector3d up = right.cross(forward);

  const Eigen::Vector3d v = point - eye_pos;
  const double depth = v.dot(forward);
  if (depth < kNearM) return std::nullopt;
  const double focal = 0.5 * height / std::tan(0.5 * fov_y_rad);
  return ScreenPoint{0.5 * width + focal * v.dot(right) / depth,
                     0.5 * height - focal * v.dot(up) / depth, depth};
}

void OrbitCamera::orbit(double dx_px, double dy_px) {
  yaw_rad -= dx_px * kRadPerPixel;  // drag right: the scene turns right
  pitch_rad = std::clamp(pitch_rad + dy_px * kRadPerPixel, -kMaxPitchRad, kMaxPitchRad);
}

void OrbitCamera::zoom(double steps) {
  distance_m = std::clamp(distance_m * std::pow(kZoomPerStep, steps), kMinDistanceM, kMaxDistanceM);
}

}  // namespace pairlab::studio
