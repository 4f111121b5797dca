// Live generation: one input pose in, the partner's pose for the same frame out. Every buffer
// is allocated in the constructor; step() allocates nothing.
#pragma once

#include <vector>

#include "trainer/model.h"

namespace pairlab::trainer {

class Generator {
 public:
  explicit Generator(const Model& model);  // keeps a reference: the model must outlive it
  // Starts a sequence. The first frame's output is the start pose ŷ_0 itself.
  void reset(const Pose& first_target, StartPose start);
  // Resets with the mean pose at the given root position (no recorded target at all).
  void reset_at(const Eigen::Vector3f& root);
  // The generated partner pose for this frame (valid until the next call).
  const Pose& step(const Pose& input);
  const Layout& layout() const { return *layout_; }

 private:
  void lstm_step();
  void vogt_step();
  const Model& model_;
  const Layout* layout_;
  int dims_ = 0;
  bool first_ = true;
  bool odd_step_ = false;  // alternates the GEMVs' row order (trainer/kernels.h)
  Eigen::VectorXf held_, prev_, out_;
  std::vector<Eigen::VectorXf> xh_, gates_, c_, tc_;
  std::vector<LstmParams<float>> layers_;
  // The LSTM and head weights as the step's GEMVs read them (pack_for_gemv, trainer/kernels.h).
  std::vector<std::vector<float>> packed_layers_;
  std::vector<float> packed_head_;
  Eigen::Map<const Eigen::VectorXf> head_b_{nullptr, 0};
  // Vogt: the last `window` input frames, oldest first after rotation by `ring_`.
  Eigen::VectorXf window_, centred_, coeff_, hidden_, vogt_out_;
  int ring_ = 0;
  Pose pose_;
};

// Runs a whole clip: ŷ_0 from the clip's first target frame, then one step per input frame.
std::vector<Pose> generate_clip(const Model& model, const Clip& clip, StartPose start);

}  // namespace pairlab::trainer
