#include "trainer/lstm.h"

namespace pairlab::trainer {
namespace {

// σ(x) = (1 + tanh(x/2)) / 2: Eigen vectorises tanh, and this form never overflows.
template <class Derived>
auto sigmoid(const Eigen::ArrayBase<Derived>& x) {
  using S = typename Derived::Scalar;
  return (S(0.5) * x).tanh() * S(0.5) + S(0.5);
}

}  // namespace

template <class T>
LstmParams<T>::LstmParams(int input_size, int hidden_size, T* data)
    : input(input_size),
      hidden(hidden_size),
      weight(data, 4 * hidden_size, input_size + hidden_size),
      bias(data + std::ptrdiff_t{4} * hidden_size * (input_size + hidden_size), 4 * hidden_size) {}

template <class T>
void LstmTape<T>::resize(int input, int hidden, int batch, int steps) {
  if (input == input_ && hidden == hidden_ && batch == batch_ && steps == steps_) return;
  input_ = input;
  hidden_ = hidden;
  batch_ = batch;
  steps_ = steps;
  const int cols = batch * steps;
  xh_.setZero(input + hidden, cols);
  gates_.resize(4 * hidden, cols);
  c_.resize(hidden, cols);
  tc_.resize(hidden, cols);
  h_.resize(hidden, cols);
  dz_.resize(4 * hidden, cols);
  dxh_.resize(input + hidden, batch);
  dh_next_.resize(hidden, batch);
  dc_next_.resize(hidden, batch);
  dc_.resize(hidden, batch);
}

template <class T>
void LstmTape<T>::forward_step(const LstmParams<T>& p, int t) {
  const int H = hidden_, B = batch_, c0 = t * B;
  auto xh = xh_.middleCols(c0, B);
  if (t == 0) {
    xh.bottomRows(H).setZero();
  } else {
    xh.bottomRows(H) = h_.middleCols(c0 - B, B);
  }
  auto z = gates_.middleCols(c0, B);
  z.noalias() = p.weight * xh;
  z.colwise() += p.bias;
  auto i = z.topRows(H).array();
  auto f = z.middleRows(H, H).array();
  auto g = z.middleRows(2 * H, H).array();
  auto o = z.bottomRows(H).array();
  i = sigmoid(i);
  f = sigmoid(f);
  g = g.tanh();
  o = sigmoid(o);
  auto c = c_.middleCols(c0, B).array();
  if (t == 0) {
    c = i * g;
  } else {
    c = f * c_.middleCols(c0 - B, B).array() + i * g;
  }
  auto tc = tc_.middleCols(c0, B).array();
  tc = c.tanh();
  h_.middleCols(c0, B).array() = o * tc;
}

template <class T>
void LstmTape<T>::begin_backward() {
  dh_next_.setZero();
  dc_next_.setZero();
}

template <class T>
void LstmTape<T>::backward_step(const LstmParams<T>& p, int t,
                                const Eigen::Ref<const Mat<T>>& dh_above) {
  const int H = hidden_, B = batch_, c0 = t * B;
  auto gates = gates_.middleCols(c0, B);
  auto i = gates.topRows(H).array();
  auto f = gates.middleRows(H, H).array();
  auto g = gates.middleRows(2 * H, H).array();
  auto o = gates.bottomRows(H).array();
  auto tc = tc_.middleCols(c0, B).array();
  auto dz = dz_.middleCols(c0, B);
  // dh_next_ holds Wₕᵀ dz_{t+1}; dc_next_ holds dc_{t+1} ⊙ f_{t+1}.
  dh_next_ += dh_above;
  auto dh = dh_next_.array();
  dz.bottomRows(H).array() = dh * tc * o * (T(1) - o);
  dc_.array() = dh * o * (T(1) - tc * tc) + dc_next_.array();
  auto dc = dc_.array();
  dz.topRows(H).array() = dc * g * i * (T(1) - i);
  dz.middleRows(2 * H, H).array() = dc * i * (T(1) - g * g);
  if (t > 0) {
    dz.middleRows(H, H).array() = dc * c_.middleCols(c0 - B, B).array() * f * (T(1) - f);
  } else {
    dz.middleRows(H, H).setZero();
  }
  dc_next_.array() = dc * f;
  dxh_.noalias() = p.weight.transpose() * dz;
  dh_next_ = dxh_.bottomRows(H);
}

template <class T>
void LstmTape<T>::accumulate_gradients(LstmParams<T>& grad) const {
  grad.weight.noalias() += dz_ * xh_.transpose();
  grad.bias += dz_.rowwise().sum();
}

template struct LstmParams<float>;
template struct LstmParams<double>;
template class LstmTape<float>;
template class LstmTape<double>;

}  // namespace pairlab::trainer
