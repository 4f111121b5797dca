#include "trainer/generator.h"

#include "trainer/kernels.h"
#include "trainer/mlp.h"

namespace pairlab::trainer {

Generator::Generator(const Model& model)
    : model_(model), layout_(&layout_by_name(model.layout)), pose_(model.joints()) {
  dims_ = 3 * model.joints();
  held_.setZero(dims_);
  prev_.setZero(dims_);
  out_.setZero(dims_);
  if (model.method == Method::Vogt) {
    const int w = model.hyper.vogt_window;
    window_.setZero(static_cast<Eigen::Index>(w) * dims_);
    centred_.setZero(window_.size());
    coeff_.setZero(model.vogt.input_basis.cols());
    hidden_.setZero(model.hyper.vogt_hidden);
    vogt_out_.setZero(model.vogt.output_basis.cols());
    return;
  }
  const NetShape shape = model.net_shape();
  SequenceNet<float> net(shape);
  if (model.parameters.size() != net.parameter_count()) {
    throw std::invalid_argument("model parameters do not match its shape");
  }
  auto view = net.view(model.parameters.data());
  layers_ = view.layers;
  packed_head_ = pack_for_gemv(shape.output, shape.hidden, view.head_weight.data(), shape.output);
  new (&head_b_) Eigen::Map<const Eigen::VectorXf>(view.head_bias.data(), shape.output);
  for (const auto& layer : layers_) {
    packed_layers_.push_back(pack_for_gemv(4 * layer.hidden, layer.input + layer.hidden,
                                           layer.weight.data(), 4 * layer.hidden));
    xh_.push_back(Eigen::VectorXf::Zero(layer.input + layer.hidden));
    gates_.push_back(Eigen::VectorXf::Zero(4 * layer.hidden));
    c_.push_back(Eigen::VectorXf::Zero(layer.hidden));
    tc_.push_back(Eigen::VectorXf::Zero(layer.hidden));
  }
}

void Generator::reset(const Pose& first_target, StartPose start) {
  prev_ = start_features(*layout_, model_.norm, first_target, start);
  first_ = true;
  held_.setZero();
  window_.setZero();
  ring_ = 0;
  for (auto& v : xh_) v.setZero();
  for (auto& v : c_) v.setZero();
}

void Generator::reset_at(const Eigen::Vector3f& root) {
  Pose p(model_.joints());
  p.position.col(layout_->root) = root;
  p.state[layout_->root] = JointState::Tracked;
  reset(p, StartPose::MeanPose);
}

void Generator::lstm_step() {
  const Kernels<float>& k = kernels<float>();
  const int L = static_cast<int>(layers_.size());
  for (int l = 0; l < L; ++l) {
    const auto& p = layers_[l];
    const int H = p.hidden;
    auto& xh = xh_[l];
    if (l == 0) {
      xh.head(dims_) = held_;
      xh.segment(dims_, dims_) = prev_;
    } else {
      xh.head(p.input) = xh_[l - 1].tail(layers_[l - 1].hidden);
    }
    const int K = p.input + H;
    k.gemv(4 * H, K, packed_layers_[l].data(), xh.data(), gates_[l].data(), odd_step_);
    // c is updated in place (c_{t-1} is zero after reset); h_t goes where the next step reads
    // h_{t-1}.
    k.lstm_forward(H, 1, gates_[l].data(), 4 * H, p.bias.data(), c_[l].data(), c_[l].data(),
                   tc_[l].data(), H, xh.data() + p.input, H);
  }
  const int H = layers_[L - 1].hidden;
  k.gemv(static_cast<int>(out_.size()), H, packed_head_.data(),
         xh_[L - 1].data() + layers_[L - 1].input, out_.data(), odd_step_);
  odd_step_ = !odd_step_;
  out_ += head_b_;
  if (model_.method != Method::NoResidual) {
    prev_ += out_.cwiseProduct(model_.norm.step_scale);
  } else {
    prev_ = out_;
  }
}

void Generator::vogt_step() {
  const int w = model_.hyper.vogt_window;
  if (first_) {
    for (int k = 0; k < w; ++k)
      window_.segment(static_cast<Eigen::Index>(k) * dims_, dims_) = held_;
  } else {
    // Shift the window by one frame (cheap next to the products below).
    for (int k = 0; k + 1 < w; ++k) {
      window_.segment(static_cast<Eigen::Index>(k) * dims_, dims_) =
          window_.segment(static_cast<Eigen::Index>(k + 1) * dims_, dims_);
    }
    window_.tail(dims_) = held_;
  }
  const auto& v = model_.vogt;
  centred_ = window_ - v.input_centre;
  coeff_.noalias() = v.input_basis.transpose() * centred_;
  Mlp<float> mlp{static_cast<int>(coeff_.size()), model_.hyper.vogt_hidden,
                 static_cast<int>(vogt_out_.size())};
  const auto p = mlp.view(model_.parameters.data());
  hidden_.noalias() = p.w1 * coeff_;
  hidden_ = (hidden_ + p.b1).array().tanh();
  vogt_out_.noalias() = p.w2 * hidden_;
  vogt_out_ += p.b2;
  prev_ = v.output_centre;
  prev_.noalias() += v.output_basis * vogt_out_;
}

const Pose& Generator::step(const Pose& input) {
  encode_input(model_.norm, input, held_);
  if (model_.method == Method::Vogt) {
    vogt_step();
  } else if (!first_) {
    lstm_step();
  }
  first_ = false;
  decode_output(*layout_, model_.norm, prev_, pose_);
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
