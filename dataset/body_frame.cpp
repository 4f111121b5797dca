#include "dataset/body_frame.h"

namespace pairlab {

std::optional<Eigen::Vector3f> body_centre(const Pose& pose) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  int known = 0;
  for (int j = 0; j < pose.joint_count(); ++j) {
    if (!pose.known(j)) continue;
    sum += pose.position.col(j);
    ++known;
  }
  if (known == 0) return std::nullopt;
  return Eigen::Vector3f(sum / static_cast<float>(known));
}

}  // namespace pairlab
