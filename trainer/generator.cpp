#include "trainer/generator.h"

namespace pairlab::trainer {

Generator::Generator(const Model& model)
    : model_(model), layout_(&layout_by_name(model.layout)), pose_(model.joints()) {
  const int dims = 3 * model.joints();
  held_.setZero(dims);
  prev_.setZero(dims);
  step_ = method_type(model.method).generator_step(model);
  bones_ = kept_bones_of(model);
  lengths_.setZero(model.joints());
}

void Generator::reset(const Pose& first_target, StartPose start) {
  prev_ = start_features(*layout_, model_.norm, first_target, start);
  first_ = true;
  held_.setZero();
  step_->reset();
  if (bones_) bones_->lengths_of(prev_.data(), lengths_.data());
}

void Generator::reset_at(const Eigen::Vector3f& root) {
  Pose p(model_.joints());
  p.position.col(layout_->root) = root;
  p.state[layout_->root] = JointState::Tracked;
  reset(p, StartPose::MeanPose);
}

const Pose& Generator::step(const Pose& input) {
  encode_input(model_.norm, input, held_);
  step_->step(held_, prev_, first_);
  if (bones_ && !first_) bones_->apply(lengths_.data(), prev_.data());
  if (bones_ && first_ && bones_->symmetric()) {
    // The first frame is the start pose itself, fed back as it is (as in training), but shown
    // with the bones every later frame has.
    Eigen::VectorXf shown = prev_;
    bones_->apply(lengths_.data(), shown.data());
    decode_output(*layout_, model_.norm, shown, pose_);
  } else {
    decode_output(*layout_, model_.norm, prev_, pose_);
  }
  first_ = false;
  return pose_;
}

std::vector<Pose> generate_clip(const Model& model, const Clip& clip, StartPose start) {
  Generator g(model);
  g.reset(clip.target.front(), start);
  std::vector<Pose> out;
  out.reserve(clip.input.size());
  for (const Pose& x : clip.input) out.push_back(g.step(x));
  return out;
}

}  // namespace pairlab::trainer
