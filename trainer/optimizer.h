// Adam over one flat parameter vector, and clipping of the gradient's global L2 norm.
#pragma once

#include <Eigen/Core>

namespace pairlab::trainer {

struct AdamSettings {
  float learning_rate = 1e-3f;
  float beta1 = 0.9f;
  float beta2 = 0.999f;
  float epsilon = 1e-8f;
  // Decoupled weight decay (AdamW): every step also shrinks θ by lr·weight_decay·θ, the same
  // for every parameter whatever its gradient's scale.
  float weight_decay = 0.0f;
};

class Adam {
 public:
  Adam(Eigen::Index size, const AdamSettings& settings);
  void step(Eigen::Ref<Eigen::VectorXf> parameters, const Eigen::Ref<const Eigen::VectorXf>& grad);
  void set_learning_rate(float lr) { settings_.learning_rate = lr; }
  long long steps() const { return t_; }

 private:
  AdamSettings settings_;
  Eigen::VectorXf m_, v_;
  long long t_ = 0;
};

// Scales `grad` so its norm is at most max_norm (no-op when max_norm <= 0); returns the norm
// before clipping.
float clip_global_norm(Eigen::Ref<Eigen::VectorXf> grad, float max_norm);

}  // namespace pairlab::trainer
