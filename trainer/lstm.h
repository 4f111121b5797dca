// One LSTM layer over a sequence of mini-batches, with back-propagation through time.
//
// Per step t, for a batch held as columns ([features x batch]):
//   z_t = W [x_t; h_{t-1}] + b                      W: [4H x (I+H)], b: [4H]
//   i = σ(z_i)  f = σ(z_f)  g = tanh(z_g)  o = σ(z_o)  (row blocks of z in this order, PyTorch's)
//   c_t = f ⊙ c_{t-1} + i ⊙ g
//   h_t = o ⊙ tanh(c_t)                             h_{-1} = c_{-1} = 0
// Backward, given dh_t (from above plus the recurrence) and dc_{t+1}:
//   do = dh ⊙ tanh(c_t);  dc = dh ⊙ o ⊙ (1 - tanh²(c_t)) + dc_{t+1} ⊙ f_{t+1}
//   di = dc ⊙ g;  dg = dc ⊙ i;  df = dc ⊙ c_{t-1}
//   dz = [di·i(1-i); df·f(1-f); dg·(1-g²); do·o(1-o)]
//   d[x_t; h_{t-1}] = Wᵀ dz,   dW = Σ_t dz_t [x_t; h_{t-1}]ᵀ,   db = Σ_t dz_t·1
// The per-step dz and [x; h] are kept for the whole sequence so dW is one large product at the
// end instead of T thin ones (that is where most of the speed comes from). The products and the
// gate math go through trainer/kernels.h (AVX2/AVX-512 variants chosen at run time).
//
// Parameters live in a caller's flat buffer (`LstmParams` views it), so a whole network is one
// vector for Adam, clipping and the model file. `LstmTape` holds every buffer the sequence
// needs; it is sized once per (batch, length) and reused.
#pragma once

#include <Eigen/Core>
#include <cstddef>

namespace pairlab::trainer {

template <class T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;

template <class T>
struct LstmParams {
  int input = 0;
  int hidden = 0;
  Eigen::Map<Mat<T>> weight{nullptr, 0, 0};  // [4H x (I+H)]: input columns, then recurrent
  Eigen::Map<Vec<T>> bias{nullptr, 0};       // [4H]

  LstmParams() = default;
  LstmParams(int input_size, int hidden_size, T* data);
  static std::ptrdiff_t size(int input_size, int hidden_size) {
    return std::ptrdiff_t{4} * hidden_size * (input_size + hidden_size) + 4 * hidden_size;
  }
};

template <class T>
class LstmTape {
 public:
  // Allocates only when the shape changes.
  void resize(int input, int hidden, int batch, int steps);
  int batch() const { return batch_; }
  int steps() const { return steps_; }

  // Rows [0, I) of step t's [x; h] block: the caller writes the step's input here.
  auto input(int t) { return xh_.block(0, t * batch_, input_, batch_); }
  // h_t, [H x B].
  auto hidden(int t) const { return h_.middleCols(t * batch_, batch_); }
  auto hidden(int t) { return h_.middleCols(t * batch_, batch_); }
  const Mat<T>& all_hidden() const { return h_; }  // [H x (T·B)]

  // When input rows [0, rows) of every step are known before the sequence runs (written with
  // input(t) for all t), their share of all gates is one product over T·B columns instead of T
  // thin ones; pass the same `rows` to forward_step.
  void precompute_input(const LstmParams<T>& p, int rows);
  // Computes step t from the input already written with input(t).
  void forward_step(const LstmParams<T>& p, int t, int precomputed_rows = 0);
  // Call before the first backward_step of a sequence (keeps Wᵀ in the kernels' layout).
  void begin_backward(const LstmParams<T>& p);
  // One step back (t from steps-1 down to 0). dh_above: gradient of the loss wrt h_t from
  // everything except this layer's own recurrence. Afterwards d_input() holds dL/dx_t; rows
  // below `needed_from` are not computed (a caller that has no use for them saves their product).
  void backward_step(const LstmParams<T>& p, int t, const Eigen::Ref<const Mat<T>>& dh_above,
                     int needed_from = 0);
  auto d_input() const { return dxh_.topRows(input_); }
  // Adds dW and db of the whole sequence to `grad` (a view of the gradient buffer).
  void accumulate_gradients(LstmParams<T>& grad) const;

 private:
  int input_ = 0, hidden_ = 0, batch_ = 0, steps_ = 0;
  Mat<T> xh_;                 // [(I+H) x (T·B)]
  Mat<T> gates_;              // activated i f g o, [4H x (T·B)]
  Mat<T> c_;                  // [H x (T·B)]
  Mat<T> tc_;                 // tanh(c)
  Mat<T> h_;                  // [H x (T·B)]
  Mat<T> dz_;                 // [4H x (T·B)]
  Vec<T> ones_;               // [T·B], for db
  Mat<T> wt_;                 // Wᵀ, [(I+H) x 4H]
  Mat<T> dxh_;                // [(I+H) x B], one step
  Mat<T> dh_next_, dc_next_;  // [H x B]
};

}  // namespace pairlab::trainer
