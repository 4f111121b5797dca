#include "trainer/kernels.h"

#include <Eigen/Core>
#include <atomic>
#include <bit>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "trainer/half_weights.h"
#include "trainer/kernels_x86.h"

namespace pairlab::trainer {
namespace {

template <class T>
using MatX = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T>
using View = Eigen::Map<MatX<T>, 0, Eigen::OuterStride<>>;
template <class T>
using ConstView = Eigen::Map<const MatX<T>, 0, Eigen::OuterStride<>>;
template <class T>
using ConstVec = Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, 1>>;

template <class T>
void gemm(int m, int n, int k, const T* a, int lda, const T* b, int ldb, bool b_transposed, T* c,
          int ldc, bool accumulate) {
  View<T> C(c, m, n, Eigen::OuterStride<>(ldc));
  const ConstView<T> A(a, m, k, Eigen::OuterStride<>(lda));
  if (b_transposed) {
    const ConstView<T> B(b, n, k, Eigen::OuterStride<>(ldb));
    if (accumulate) {
      C.noalias() += A * B.transpose();
    } else {
      C.noalias() = A * B.transpose();
    }
  } else {
    const ConstView<T> B(b, k, n, Eigen::OuterStride<>(ldb));
    if (accumulate) {
      C.noalias() += A * B;
    } else {
      C.noalias() = A * B;
    }
  }
}

template <class T>
void gemv(int m, int k, const T* packed, const T* x, T* y, bool /*from_the_end*/) {
  using Strip = Eigen::Map<const Eigen::Matrix<T, kGemvStrip, Eigen::Dynamic>>;
  Eigen::Matrix<T, kGemvStrip, 1> sums;
  for (int r = 0; r < m; r += kGemvStrip) {
    sums.noalias() = Strip(packed + long{r} * k, kGemvStrip, k) * ConstVec<T>(x, k);
    const int rows = m - r < kGemvStrip ? m - r : kGemvStrip;
    for (int i = 0; i < rows; ++i) y[r + i] = sums[i];
  }
}

// σ(x) = (1 + tanh(x/2)) / 2: Eigen vectorises tanh, and this form never overflows.
template <class Derived>
auto sigmoid(const Eigen::ArrayBase<Derived>& x) {
  using S = typename Derived::Scalar;
  return (S(0.5) * x).tanh() * S(0.5) + S(0.5);
}

template <class T>
void lstm_forward(int H, int B, T* zp, int ldz, const T* bias, const T* c_prev, T* cp, T* tcp,
                  int ldc, T* hp, int ldh) {
  View<T> z(zp, 4 * H, B, Eigen::OuterStride<>(ldz));
  if (bias) z.colwise() += ConstVec<T>(bias, 4 * H);
  auto i = z.topRows(H).array();
  auto f = z.middleRows(H, H).array();
  auto g = z.middleRows(2 * H, H).array();
  auto o = z.bottomRows(H).array();
  i = sigmoid(i);
  f = sigmoid(f);
  g = g.tanh();
  o = sigmoid(o);
  auto c = View<T>(cp, H, B, Eigen::OuterStride<>(ldc)).array();
  if (c_prev) {
    c = f * ConstView<T>(c_prev, H, B, Eigen::OuterStride<>(ldc)).array() + i * g;
  } else {
    c = i * g;
  }
  auto tc = View<T>(tcp, H, B, Eigen::OuterStride<>(ldc)).array();
  tc = c.tanh();
  View<T>(hp, H, B, Eigen::OuterStride<>(ldh)).array() = o * tc;
}

template <class T>
void lstm_backward(int H, int B, const T* gp, int ldg, const T* tcp, const T* c_prev, const T* dhp,
                   T* dc_next, int ld, T* dzp, int ldz) {
  const ConstView<T> gates(gp, 4 * H, B, Eigen::OuterStride<>(ldg));
  auto i = gates.topRows(H).array();
  auto f = gates.middleRows(H, H).array();
  auto g = gates.middleRows(2 * H, H).array();
  auto o = gates.bottomRows(H).array();
  auto tc = ConstView<T>(tcp, H, B, Eigen::OuterStride<>(ld)).array();
  auto dh = ConstView<T>(dhp, H, B, Eigen::OuterStride<>(ld)).array();
  auto carry = View<T>(dc_next, H, B, Eigen::OuterStride<>(ld)).array();
  View<T> dz(dzp, 4 * H, B, Eigen::OuterStride<>(ldz));
  dz.bottomRows(H).array() = dh * tc * o * (T(1) - o);
  // dc is kept in dz's g rows until they are overwritten last.
  auto dc = dz.middleRows(2 * H, H).array();
  dc = dh * o * (T(1) - tc * tc) + carry;
  dz.topRows(H).array() = dc * g * i * (T(1) - i);
  if (c_prev) {
    dz.middleRows(H, H).array() =
        dc * ConstView<T>(c_prev, H, B, Eigen::OuterStride<>(ld)).array() * f * (T(1) - f);
  } else {
    dz.middleRows(H, H).setZero();
  }
  carry = dc * f;
  dc = dc * i * (T(1) - g * g);
}

template <class T>
const Kernels<T>& generic() {
  static const Kernels<T> k{"generic", &gemm<T>, &gemv<T>, &lstm_forward<T>, &lstm_backward<T>};
  return k;
}

const Kernels<float>& choose() {
  const char* wanted = std::getenv("PAIRLAB_KERNELS");
  if (wanted && *wanted) {
    if (const Kernels<float>* k = kernel_variant(wanted)) return *k;
    std::fprintf(stderr, "PAIRLAB_KERNELS=%s is not built in or not supported by this CPU\n",
                 wanted);
  }
  for (const char* best : {"avx512", "avx2"}) {
    if (const Kernels<float>* k = kernel_variant(best)) return *k;
  }
  return generic<float>();
}

}  // namespace

template <class T>
std::vector<T> pack_for_gemv(int m, int k, const T* a, int lda) {
  const int strips = (m + kGemvStrip - 1) / kGemvStrip;
  std::vector<T> packed(std::size_t(strips) * k * kGemvStrip, T(0));
  for (int j = 0; j < k; ++j) {
    for (int i = 0; i < m; ++i) {
      const int s = i / kGemvStrip;
      packed[(std::size_t(s) * k + j) * kGemvStrip + i % kGemvStrip] = a[long{j} * lda + i];
    }
  }
  return packed;
}
template std::vector<float> pack_for_gemv(int, int, const float*, int);
template std::vector<double> pack_for_gemv(int, int, const double*, int);

template <>
const Kernels<float>& kernels<float>() {
  static const Kernels<float>& chosen = choose();
  return chosen;
}

template <>
const Kernels<double>& kernels<double>() {
  return generic<double>();
}

std::vector<std::uint16_t> pack_for_gemv_half(int m, int k, const float* a, int lda) {
  const std::vector<float> packed = pack_for_gemv(m, k, a, lda);
  std::vector<std::uint16_t> half(packed.size());
  for (std::size_t i = 0; i < packed.size(); ++i) {
    half[i] = std::bit_cast<std::uint16_t>(Eigen::half(packed[i]));
  }
  return half;
}

const char* weight_precision_code(WeightPrecision precision) {
  return precision == WeightPrecision::Fp16 ? "fp16" : "fp32";
}

GemvHalf gemv_half_variant(const std::string& name) {
#if PAIRLAB_KERNELS_X86
  const Kernels<float>* k = kernel_variant(name);
  if (!k || !x86::cpu_has_f16c()) return nullptr;
  if (k == &x86::avx2_kernels()) return &x86::avx2_gemv_half;
  if (k == &x86::avx512_kernels()) return &x86::avx512_gemv_half;
#endif
  return nullptr;
}

GemvHalf gemv_half() {
  static const GemvHalf chosen = gemv_half_variant(kernels<float>().name);
  return chosen;
}

bool half_weights_supported() {
  return gemv_half() != nullptr;
}

namespace {

std::atomic<int> g_set_weights{-1};  // -1: not set; else a WeightPrecision

WeightPrecision weights_from_environment() {
  static const WeightPrecision chosen = [] {
    // Half by default: it wins on both machines measured, at no visible accuracy cost
    // (docs/decisions/2026-12-21-generator-half-weights.md); fp32 where the CPU cannot.
    const char* env = std::getenv("PAIRLAB_GENERATOR_WEIGHTS");
    if (!env || !*env) return WeightPrecision::Fp16;
    if (std::string_view(env) == "fp32") return WeightPrecision::Fp32;
    if (std::string_view(env) != "fp16") {
      std::fprintf(stderr, "PAIRLAB_GENERATOR_WEIGHTS=%s is not fp32 or fp16; using fp16\n", env);
      return WeightPrecision::Fp16;
    }
    if (!half_weights_supported()) {
      std::fprintf(stderr,
                   "PAIRLAB_GENERATOR_WEIGHTS=fp16 needs F16C and the avx2 or avx512 "
                   "kernels; using fp32\n");
    }
    return WeightPrecision::Fp16;
  }();
  return chosen;
}

}  // namespace

WeightPrecision generator_weights() {
  const int set = g_set_weights.load();
  const WeightPrecision wanted =
      set < 0 ? weights_from_environment() : static_cast<WeightPrecision>(set);
  return wanted == WeightPrecision::Fp16 && half_weights_supported() ? WeightPrecision::Fp16
                                                                     : WeightPrecision::Fp32;
}

void set_generator_weights(WeightPrecision precision) {
  g_set_weights.store(static_cast<int>(precision));
}

const Kernels<float>* kernel_variant(const std::string& name) {
  if (name == "generic") return &generic<float>();
#if PAIRLAB_KERNELS_X86
  __builtin_cpu_init();
  if (name == "avx2" && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
    return &x86::avx2_kernels();
  }
  if (name == "avx512" && __builtin_cpu_supports("avx512f")) return &x86::avx512_kernels();
#endif
  return nullptr;
}

std::vector<std::string> kernel_variant_names() {
#if PAIRLAB_KERNELS_X86
  return {"generic", "avx2", "avx512"};
#else
  return {"generic"};
#endif
}

}  // namespace pairlab::trainer
