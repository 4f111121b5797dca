// The conventional method's network (Vogt et al.): PCA coefficients of the input person's last
// frames -> tanh hidden layer -> PCA coefficients of the partner's pose:
//   z = tanh(W1 p + b1),  o = W2 z + b2,  pose = centre + basis · o
// Parameters in one flat buffer: W1 [H x I], b1 [H], W2 [O x H], b2 [O].
#pragma once

#include "trainer/lstm.h"

namespace pairlab::trainer {

template <class T>
struct Mlp {
  int input = 0, hidden = 0, output = 0;
  std::ptrdiff_t parameter_count() const {
    return std::ptrdiff_t{hidden} * input + hidden + std::ptrdiff_t{output} * hidden + output;
  }
  struct View {
    Eigen::Map<const Mat<T>> w1, w2;
    Eigen::Map<const Vec<T>> b1, b2;
  };
  View view(const T* data) const {
    const T* w1 = data;
    const T* b1 = w1 + std::ptrdiff_t{hidden} * input;
    const T* w2 = b1 + hidden;
    const T* b2 = w2 + std::ptrdiff_t{output} * hidden;
    return View{Eigen::Map<const Mat<T>>(w1, hidden, input),
                Eigen::Map<const Mat<T>>(w2, output, hidden), Eigen::Map<const Vec<T>>(b1, hidden),
                Eigen::Map<const Vec<T>>(b2, output)};
  }
  // p: [I x N] -> z: [H x N], o: [O x N]
  void forward(const T* params, const Mat<T>& p, Mat<T>& z, Mat<T>& o) const {
    const View v = view(params);
    z.noalias() = v.w1 * p;
    z.colwise() += v.b1;
    z = z.array().tanh().matrix();
    o.noalias() = v.w2 * z;
    o.colwise() += v.b2;
  }
  // Adds the gradient for dL/do to `grad` (same layout as the parameters).
  void backward(const T* params, const Mat<T>& p, const Mat<T>& z, const Mat<T>& d_o,
                T* grad) const {
    const View v = view(params);
    T* gw1 = grad;
    T* gb1 = gw1 + std::ptrdiff_t{hidden} * input;
    T* gw2 = gb1 + hidden;
    T* gb2 = gw2 + std::ptrdiff_t{output} * hidden;
    Eigen::Map<Mat<T>>(gw2, output, hidden).noalias() += d_o * z.transpose();
    Eigen::Map<Vec<T>>(gb2, output) += d_o.rowwise().sum();
    const Mat<T> dz = ((v.w2.transpose() * d_o).array() * (T(1) - z.array().square())).matrix();
    Eigen::Map<Mat<T>>(gw1, hidden, input).noalias() += dz * p.transpose();
    Eigen::Map<Vec<T>>(gb1, hidden) += dz.rowwise().sum();
  }
};

}  // namespace pairlab::trainer
