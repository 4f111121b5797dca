// Half-precision weights for the Generator's LSTM matrices: stored as IEEE binary16 (half the
// bytes of float, for a CPU whose L2 does not hold the 1.66 MB of float weights), each weight
// converted to float as it is loaded into a register (F16C), every sum in float. Used only
// where the CPU has F16C and the kernels in use have a half GEMV (avx2, avx512); elsewhere the
// Generator keeps float weights. The choice and its measurement:
// docs/decisions/2026-12-21-generator-half-weights.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pairlab::trainer {

enum class WeightPrecision { Fp32, Fp16 };
const char* weight_precision_code(WeightPrecision precision);  // fp32 fp16

// F16C, and a variant in use (trainer/kernels.h) with a half GEMV.
bool half_weights_supported();

// The weights of every Generator made from now on: set_generator_weights(), else
// PAIRLAB_GENERATOR_WEIGHTS=fp32|fp16 (read once), else fp16; Fp16 where it is not supported
// is Fp32. A Generator keeps the weights it was made with.
WeightPrecision generator_weights();
void set_generator_weights(WeightPrecision precision);

// pack_for_gemv's layout (trainer/kernels.h) with every weight rounded to the nearest half,
// ties to even.
std::vector<std::uint16_t> pack_for_gemv_half(int m, int k, const float* a, int lda);

// y = A·x over pack_for_gemv_half's layout, as Kernels::gemv over pack_for_gemv's: the same
// sums in the same order over the weights as rounded. Null where half weights are not
// supported.
using GemvHalf = void (*)(int m, int k, const std::uint16_t* packed, const float* x, float* y,
                          bool from_the_end);
GemvHalf gemv_half();
// The half GEMV of a variant by name (trainer/kernels.h, kernel_variant), or null.
GemvHalf gemv_half_variant(const std::string& name);

}  // namespace pairlab::trainer
