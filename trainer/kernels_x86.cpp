// AVX2+FMA and AVX-512 variants of trainer/kernels.h. Each is the same body
// (trainer/kernels_simd.inc) over a handful of vector primitives, every function marked with
// its target so only these functions use the wider instructions; nothing here includes Eigen.
#include "trainer/kernels_x86.h"

#if PAIRLAB_KERNELS_X86
#include <cpuid.h>
#include <immintrin.h>

#include <cstdint>

namespace pairlab::trainer::x86 {

namespace avx2 {
namespace {
#define PAIRLAB_TARGET __attribute__((target("avx2,fma")))
#define PAIRLAB_TARGET_HALF __attribute__((target("avx2,fma,f16c")))
#define VARIANT_NAME "avx2"
constexpr int W = 8, MV = 2, NR = 6;
using V = __m256;
PAIRLAB_TARGET inline __m256i mask(int n) {
  return _mm256_cmpgt_epi32(_mm256_set1_epi32(n), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
}
PAIRLAB_TARGET inline V load(const float* p) {
  return _mm256_loadu_ps(p);
}
PAIRLAB_TARGET_HALF inline V load_half(const std::uint16_t* p) {
  return _mm256_cvtph_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}
PAIRLAB_TARGET inline V load_n(const float* p, int n) {
  return _mm256_maskload_ps(p, mask(n));
}
PAIRLAB_TARGET inline void store(float* p, V v) {
  _mm256_storeu_ps(p, v);
}
PAIRLAB_TARGET inline void store_n(float* p, V v, int n) {
  _mm256_maskstore_ps(p, mask(n), v);
}
PAIRLAB_TARGET inline V set1(float x) {
  return _mm256_set1_ps(x);
}
PAIRLAB_TARGET inline V zero() {
  return _mm256_setzero_ps();
}
PAIRLAB_TARGET inline V fmadd(V a, V b, V c) {
  return _mm256_fmadd_ps(a, b, c);
}
PAIRLAB_TARGET inline V add(V a, V b) {
  return _mm256_add_ps(a, b);
}
PAIRLAB_TARGET inline V sub(V a, V b) {
  return _mm256_sub_ps(a, b);
}
PAIRLAB_TARGET inline V mul(V a, V b) {
  return _mm256_mul_ps(a, b);
}
PAIRLAB_TARGET inline V div(V a, V b) {
  return _mm256_div_ps(a, b);
}
PAIRLAB_TARGET inline V vmin(V a, V b) {
  return _mm256_min_ps(a, b);
}
PAIRLAB_TARGET inline V vmax(V a, V b) {
  return _mm256_max_ps(a, b);
}
// x0 itself where |x0| < 0.0004 (Eigen's tiny range), else r.
PAIRLAB_TARGET inline V tiny_select(V x0, V r) {
  const V abs = _mm256_andnot_ps(_mm256_set1_ps(-0.0f), x0);
  return _mm256_blendv_ps(r, x0, _mm256_cmp_ps(abs, _mm256_set1_ps(0.0004f), _CMP_LT_OQ));
}
#include "trainer/kernels_simd.inc"
#undef PAIRLAB_TARGET
#undef PAIRLAB_TARGET_HALF
#undef VARIANT_NAME
}  // namespace
}  // namespace avx2

namespace avx512 {
namespace {
#define PAIRLAB_TARGET __attribute__((target("avx512f")))
#define PAIRLAB_TARGET_HALF PAIRLAB_TARGET  // vcvtph2ps on 512 bits is AVX-512F
#define VARIANT_NAME "avx512"
constexpr int W = 16, MV = 3, NR = 8;
using V = __m512;
PAIRLAB_TARGET inline __mmask16 mask(int n) {
  return static_cast<__mmask16>((1u << n) - 1u);
}
PAIRLAB_TARGET inline V load(const float* p) {
  return _mm512_loadu_ps(p);
}
// The zero-masked form, as vmin below.
PAIRLAB_TARGET_HALF inline V load_half(const std::uint16_t* p) {
  return _mm512_maskz_cvtph_ps(0xFFFF, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
}
PAIRLAB_TARGET inline V load_n(const float* p, int n) {
  return _mm512_maskz_loadu_ps(mask(n), p);
}
PAIRLAB_TARGET inline void store(float* p, V v) {
  _mm512_storeu_ps(p, v);
}
PAIRLAB_TARGET inline void store_n(float* p, V v, int n) {
  _mm512_mask_storeu_ps(p, mask(n), v);
}
PAIRLAB_TARGET inline V set1(float x) {
  return _mm512_set1_ps(x);
}
PAIRLAB_TARGET inline V zero() {
  return _mm512_setzero_ps();
}
PAIRLAB_TARGET inline V fmadd(V a, V b, V c) {
  return _mm512_fmadd_ps(a, b, c);
}
PAIRLAB_TARGET inline V add(V a, V b) {
  return _mm512_add_ps(a, b);
}
PAIRLAB_TARGET inline V sub(V a, V b) {
  return _mm512_sub_ps(a, b);
}
PAIRLAB_TARGET inline V mul(V a, V b) {
  return _mm512_mul_ps(a, b);
}
PAIRLAB_TARGET inline V div(V a, V b) {
  return _mm512_div_ps(a, b);
}
// The zero-masked forms: GCC 12 warns of the unmasked ones' _mm512_undefined_ps operand.
PAIRLAB_TARGET inline V vmin(V a, V b) {
  return _mm512_maskz_min_ps(0xFFFF, a, b);
}
PAIRLAB_TARGET inline V vmax(V a, V b) {
  return _mm512_maskz_max_ps(0xFFFF, a, b);
}
PAIRLAB_TARGET inline V tiny_select(V x0, V r) {
  return _mm512_mask_blend_ps(
      _mm512_cmp_ps_mask(_mm512_abs_ps(x0), _mm512_set1_ps(0.0004f), _CMP_LT_OQ), r, x0);
}
#include "trainer/kernels_simd.inc"
#undef PAIRLAB_TARGET
#undef PAIRLAB_TARGET_HALF
#undef VARIANT_NAME
}  // namespace
}  // namespace avx512

bool cpu_has_f16c() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  return __get_cpuid(1, &a, &b, &c, &d) && (c & bit_F16C) != 0;
}

void avx2_gemv_half(int m, int k, const std::uint16_t* packed, const float* x, float* y,
                    bool from_the_end) {
  avx2::f16::gemv_packed(m, k, packed, x, y, from_the_end);
}
void avx512_gemv_half(int m, int k, const std::uint16_t* packed, const float* x, float* y,
                      bool from_the_end) {
  avx512::f16::gemv_packed(m, k, packed, x, y, from_the_end);
}

const Kernels<float>& avx2_kernels() {
  return avx2::table;
}
const Kernels<float>& avx512_kernels() {
  return avx512::table;
}

}  // namespace pairlab::trainer::x86
#endif
