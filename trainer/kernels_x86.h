// The x86 variants of trainer/kernels.h, for its dispatcher only.
#pragma once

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
}  // namespace pairlab::trainer::x86
#endif
