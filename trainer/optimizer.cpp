#include "trainer/optimizer.h"

#include <cmath>

namespace pairlab::trainer {

Adam::Adam(Eigen::Index size, const AdamSettings& settings)
    : settings_(settings), m_(Eigen::VectorXf::Zero(size)), v_(Eigen::VectorXf::Zero(size)) {}

void Adam::step(Eigen::Ref<Eigen::VectorXf> parameters,
                const Eigen::Ref<const Eigen::VectorXf>& grad) {
  ++t_;
  const auto& s = settings_;
  m_ = s.beta1 * m_ + (1.0f - s.beta1) * grad;
  v_ = s.beta2 * v_ + (1.0f - s.beta2) * grad.cwiseAbs2();
  const float c1 = 1.0f - std::pow(s.beta1, static_cast<float>(t_));
  const float c2 = 1.0f - std::pow(s.beta2, static_cast<float>(t_));
  const float step = s.learning_rate / c1;
  const float root_c2 = std::sqrt(c2);
  if (s.weight_decay > 0.0f) parameters *= 1.0f - s.learning_rate * s.weight_decay;
  parameters.array() -= step * m_.array() / (v_.array().sqrt() / root_c2 + s.epsilon);
}

float clip_global_norm(Eigen::Ref<Eigen::VectorXf> grad, float max_norm) {
  const float norm = grad.norm();
  if (max_norm > 0.0f && norm > max_norm) grad *= max_norm / norm;
  return norm;
}

}  // namespace pairlab::trainer
