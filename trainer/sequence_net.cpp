#include "trainer/sequence_net.h"

#include <stdexcept>

namespace pairlab::trainer {

template <class T>
SequenceNet<T>::SequenceNet(const NetShape& shape) : shape_(shape) {
  if (shape.input <= 0 || shape.output <= 0 || shape.hidden <= 0 || shape.layers <= 0) {
    throw std::invalid_argument("network sizes must be positive");
  }
  count_ = LstmParams<T>::size(shape.input + shape.output, shape.hidden);
  for (int l = 1; l < shape.layers; ++l) count_ += LstmParams<T>::size(shape.hidden, shape.hidden);
  count_ += std::ptrdiff_t{shape.output} * shape.hidden + shape.output;
}

template <class T>
typename SequenceNet<T>::View SequenceNet<T>::view(T* data) const {
  View v;
  T* at = data;
  for (int l = 0; l < shape_.layers; ++l) {
    const int in = l == 0 ? shape_.input + shape_.output : shape_.hidden;
    v.layers.emplace_back(in, shape_.hidden, at);
    at += LstmParams<T>::size(in, shape_.hidden);
  }
  new (&v.head_weight) Eigen::Map<Mat<T>>(at, shape_.output, shape_.hidden);
  at += std::ptrdiff_t{shape_.output} * shape_.hidden;
  new (&v.head_bias) Eigen::Map<Vec<T>>(at, shape_.output);
  return v;
}

template <class T>
void SequenceNet<T>::resize(Tape& tape, int batch, int steps) const {
  tape.layers.resize(shape_.layers);
  for (int l = 0; l < shape_.layers; ++l) {
    const int in = l == 0 ? shape_.input + shape_.output : shape_.hidden;
    tape.layers[l].resize(in, shape_.hidden, batch, steps);
  }
  if (tape.batch == batch && tape.steps == steps) return;
  tape.batch = batch;
  tape.steps = steps;
  tape.output.resize(shape_.output, batch * steps);
  tape.gd.resize(shape_.output, batch * steps);
  tape.gy.resize(shape_.output, batch);
  tape.carry.resize(shape_.output, batch);
  tape.dh.resize(shape_.hidden, batch);
}

template <class T>
void SequenceNet<T>::forward(const View& p, Tape& tape, const Eigen::Ref<const Mat<T>>& x,
                             const Eigen::Ref<const Mat<T>>& y0, const Vec<T>& scale) const {
  const int B = tape.batch, L = shape_.layers, Dx = shape_.input;
  for (int t = 0; t < tape.steps; ++t) {
    const Eigen::Ref<const Mat<T>> prev =
        t == 0 ? y0 : Eigen::Ref<const Mat<T>>(tape.output.middleCols((t - 1) * B, B));
    auto in = tape.layers[0].input(t);
    in.topRows(Dx) = x.middleCols(t * B, B);
    in.bottomRows(shape_.output) = prev;
    tape.layers[0].forward_step(p.layers[0], t);
    for (int l = 1; l < L; ++l) {
      tape.layers[l].input(t) = tape.layers[l - 1].hidden(t);
      tape.layers[l].forward_step(p.layers[l], t);
    }
    auto out = tape.output.middleCols(t * B, B);
    out.noalias() = p.head_weight * tape.layers[L - 1].hidden(t);
    out.colwise() += p.head_bias;
    if (shape_.residual) {
      out = (out.array().colwise() * scale.array()).matrix() + prev;
    }
  }
}

template <class T>
void SequenceNet<T>::backward(const View& p, Tape& tape, const Eigen::Ref<const Mat<T>>& g,
                              const Vec<T>& scale, View& grad) const {
  const int B = tape.batch, L = shape_.layers, Dy = shape_.output;
  for (auto& layer : tape.layers) layer.begin_backward();
  tape.carry.setZero();
  for (int t = tape.steps - 1; t >= 0; --t) {
    tape.gy = g.middleCols(t * B, B) + tape.carry;
    auto gd = tape.gd.middleCols(t * B, B);
    if (shape_.residual) {
      gd = (tape.gy.array().colwise() * scale.array()).matrix();
    } else {
      gd = tape.gy;
    }
    tape.dh.noalias() = p.head_weight.transpose() * gd;
    tape.layers[L - 1].backward_step(p.layers[L - 1], t, tape.dh);
    for (int l = L - 2; l >= 0; --l) {
      tape.layers[l].backward_step(p.layers[l], t, tape.layers[l + 1].d_input());
    }
    // What reaches ŷ_{t-1}: through the feedback input, and along the residual path.
    tape.carry = tape.layers[0].d_input().bottomRows(Dy);
    if (shape_.residual) tape.carry += tape.gy;
  }
  grad.head_weight.noalias() += tape.gd * tape.layers[L - 1].all_hidden().transpose();
  grad.head_bias += tape.gd.rowwise().sum();
  for (int l = 0; l < L; ++l) tape.layers[l].accumulate_gradients(grad.layers[l]);
}

template class SequenceNet<float>;
template class SequenceNet<double>;

}  // namespace pairlab::trainer
