// The trainer's hot loops behind a raw-pointer interface: the LSTM's GEMMs (forward, input
// gradient, weight gradient), the Generator's GEMV and the elementwise gate math.
//
// Why raw pointers: tuned variants (AVX2+FMA, AVX-512) are compiled for their instruction set
// inside functions marked with a target attribute and contain no Eigen, so no Eigen template is
// ever instantiated with two sets of flags (the crash of a per-target -mavx2, see
// docs/decisions/2026-12-13-trainer-threading-and-build.md). The variant is chosen once at run
// time from the CPU; PAIRLAB_KERNELS=generic|avx2|avx512 overrides it (tests run the suite with
// each). `generic` is plain Eigen and is the only one for double, so the finite-difference
// checks in double run the same orchestration code as training in float.
//
// Every matrix is column-major with a leading dimension (ld*), as in BLAS.
#pragma once

#include <string>
#include <vector>

namespace pairlab::trainer {

template <class T>
struct Kernels {
  const char* name = "";
  // C = A·op(B), or C += A·op(B) with `accumulate`. A: [m x k]. op(B) is B [k x n] or, with
  // `b_transposed`, Bᵀ of a stored [n x k].
  void (*gemm)(int m, int n, int k, const T* a, int lda, const T* b, int ldb, bool b_transposed,
               T* c, int ldc, bool accumulate) = nullptr;
  // y = A·x, A: [m x k] given as pack_for_gemv() lays it out. The result does not depend on
  // `from_the_end`; a caller that multiplies the same A again and again alternates it so that
  // the rows read last are read first (they are still in cache: the Generator's LSTM weights
  // are larger than L2).
  void (*gemv)(int m, int k, const T* packed, const T* x, T* y, bool from_the_end) = nullptr;
  // z [4H x B] (pre-activations, rows i f g o) becomes the activated gates in place, after
  // adding `bias` unless it is null. c = f ⊙ c_prev + i ⊙ g (c_prev null: no previous cell),
  // tc = tanh(c), h = o ⊙ tc. c_prev, c, tc share the leading dimension ldc.
  void (*lstm_forward)(int hidden, int batch, T* z, int ldz, const T* bias, const T* c_prev, T* c,
                       T* tc, int ldc, T* h, int ldh) = nullptr;
  // From the activated gates, tc = tanh(c_t), c_prev (null at t = 0), the total dh_t and
  // dc_next = dc_{t+1} ⊙ f_{t+1}: writes dz [4H x B] and replaces dc_next by dc_t ⊙ f_t.
  // tc, c_prev, dh and dc_next share the leading dimension ld.
  void (*lstm_backward)(int hidden, int batch, const T* gates, int ldg, const T* tc,
                        const T* c_prev, const T* dh, T* dc_next, int ld, T* dz, int ldz) = nullptr;
};

// The Generator's layout for a matrix it multiplies by one vector at every frame: strips of
// kGemvStrip rows, strip after strip, and within a strip column after column (kGemvStrip
// floats, one cache line), rows past m zero. The whole matrix is then one sequential read
// whose result needs no horizontal sums; the column-major panels it replaced took 1.6 times as
// long on a CPU whose L2 holds less than the matrix
// (docs/decisions/2026-12-16-generator-gemv-layout.md).
constexpr int kGemvStrip = 16;
template <class T>
std::vector<T> pack_for_gemv(int m, int k, const T* a, int lda);

// The variant in use: chosen on first call (PAIRLAB_KERNELS, else the best the CPU runs).
template <class T>
const Kernels<T>& kernels();

// A float variant by name, or null when it is not built in or this CPU cannot run it.
const Kernels<float>* kernel_variant(const std::string& name);
// Every float variant built in, generic first, whether or not this CPU runs it.
std::vector<std::string> kernel_variant_names();

}  // namespace pairlab::trainer
