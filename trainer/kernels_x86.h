// The x86 variants of trainer/kernels.h, for its dispatcher only.
#pragma once

#include <cstdint>

#include "trainer/kernels.h"

#if defined(__x86_64__) && defined(__GNUC__)
#define PAIRLAB_KERNELS_X86 1
#else
#define PAIRLAB_KERNELS_X86 0
#endif

#if PAIRLAB_KERNELS_X86
namespace pairlab::trainer::x86 {
// Callers check the CPU first: these run AVX2+FMA and AVX-512F instructions respectively.
const Kernels<float>& avx2_kernels();
const Kernels<float>& avx512_kernels();
// F16C, which the half GEMVs need besides their variant's instruction set.
bool cpu_has_f16c();
// The variants' GEMV over half weights (trainer/half_weights.h).
void avx2_gemv_half(int m, int k, const std::uint16_t* packed, const float* x, float* y,
                    bool from_the_end);
void avx512_gemv_half(int m, int k, const std::uint16_t* packed, const float* x, float* y,
                      bool from_the_end);
}  // namespace pairlab::trainer::x86
#endif
