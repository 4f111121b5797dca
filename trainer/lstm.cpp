#include "trainer/lstm.h"

#include "trainer/kernels.h"

namespace pairlab::trainer {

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
  ones_.setOnes(cols);
  wt_.resize(input + hidden, 4 * hidden);
  dxh_.setZero(input + hidden, batch);
  dh_next_.resize(hidden, batch);
  dc_next_.resize(hidden, batch);
}

template <class T>
void LstmTape<T>::precompute_input(const LstmParams<T>& p, int rows) {
  kernels<T>().gemm(4 * hidden_, batch_ * steps_, rows, p.weight.data(), 4 * hidden_, xh_.data(),
                    input_ + hidden_, false, gates_.data(), 4 * hidden_, false);
}

template <class T>
void LstmTape<T>::forward_step(const LstmParams<T>& p, int t, int precomputed_rows) {
  const Kernels<T>& k = kernels<T>();
  const int H = hidden_, B = batch_, c0 = t * B, K = input_ + H, pre = precomputed_rows;
  auto xh = xh_.middleCols(c0, B);
  if (t == 0) {
    xh.bottomRows(H).setZero();
  } else {
    xh.bottomRows(H) = h_.middleCols(c0 - B, B);
  }
  T* z = gates_.data() + std::ptrdiff_t{c0} * 4 * H;
  k.gemm(4 * H, B, K - pre, p.weight.data() + std::ptrdiff_t{pre} * 4 * H, 4 * H, xh.data() + pre,
         K, false, z, 4 * H, pre > 0);
  const std::ptrdiff_t at = std::ptrdiff_t{c0} * H;
  k.lstm_forward(H, B, z, 4 * H, p.bias.data(), t == 0 ? nullptr : c_.data() + at - B * H,
                 c_.data() + at, tc_.data() + at, H, h_.data() + at, H);
}

template <class T>
void LstmTape<T>::begin_backward(const LstmParams<T>& p) {
  wt_ = p.weight.transpose();
  dh_next_.setZero();
  dc_next_.setZero();
}

template <class T>
void LstmTape<T>::backward_step(const LstmParams<T>& p, int t,
                                const Eigen::Ref<const Mat<T>>& dh_above, int needed_from) {
  (void)p;  // Wᵀ was taken by begin_backward
  const Kernels<T>& k = kernels<T>();
  const int H = hidden_, B = batch_, c0 = t * B, K = input_ + H;
  const std::ptrdiff_t at = std::ptrdiff_t{c0} * H;
  T* dz = dz_.data() + std::ptrdiff_t{c0} * 4 * H;
  // dh_next_ holds Wₕᵀ dz_{t+1}; dc_next_ holds dc_{t+1} ⊙ f_{t+1}.
  dh_next_ += dh_above;
  k.lstm_backward(H, B, gates_.data() + std::ptrdiff_t{c0} * 4 * H, 4 * H, tc_.data() + at,
                  t > 0 ? c_.data() + at - B * H : nullptr, dh_next_.data(), dc_next_.data(), H, dz,
                  4 * H);
  k.gemm(K - needed_from, B, 4 * H, wt_.data() + needed_from, K, dz, 4 * H, false,
         dxh_.data() + needed_from, K, false);
  dh_next_ = dxh_.bottomRows(H);
}

template <class T>
void LstmTape<T>::accumulate_gradients(LstmParams<T>& grad) const {
  kernels<T>().gemm(4 * hidden_, input_ + hidden_, batch_ * steps_, dz_.data(), 4 * hidden_,
                    xh_.data(), input_ + hidden_, true, grad.weight.data(), 4 * hidden_, true);
  // As a product with ones: Eigen's rowwise sum of a column-major matrix walks it row by row.
  kernels<T>().gemm(4 * hidden_, 1, batch_ * steps_, dz_.data(), 4 * hidden_, ones_.data(),
                    batch_ * steps_, false, grad.bias.data(), 4 * hidden_, true);
}

template struct LstmParams<float>;
template struct LstmParams<double>;
template class LstmTape<float>;
template class LstmTape<double>;

}  // namespace pairlab::trainer
