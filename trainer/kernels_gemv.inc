// The Generator's y = A·x over pack_for_gemv's strips (trainer/kernels_simd.inc includes it
// once for float weights and once for half), S strips side by side (S sequential streams), even
// and odd columns summed apart: 2·S·SV independent FMA chains, enough that the loads and not
// the FMA latency set the pace. A strip's sums are the same whichever strips are read with it
// and in whichever order. Expects in scope: the weight type E, load_weights(const E*) giving W
// floats, PAIRLAB_GEMV_TARGET, and kernels_simd.inc's primitives.

// acc[s][v] += column kk of strip s, vector v, times x[kk].
template <int S>
PAIRLAB_GEMV_TARGET inline void gemv_column(V (&acc)[S][SV], const E* base, long stride, float xk,
                                            int kk) {
  const V xv = set1(xk);
#pragma GCC unroll 4
  for (int s = 0; s < S; ++s) {
#pragma GCC unroll 2
    for (int v = 0; v < SV; ++v) {
      acc[s][v] =
          fmadd(load_weights(base + s * stride + long{kk} * kGemvStrip + v * W), xv, acc[s][v]);
    }
  }
}

template <int S>
PAIRLAB_GEMV_TARGET void gemv_strips(int m, int k, const E* packed, const float* x, float* y,
                                     int first) {
  V even[S][SV], odd[S][SV];
#pragma GCC unroll 4
  for (int s = 0; s < S; ++s) {
#pragma GCC unroll 2
    for (int v = 0; v < SV; ++v) even[s][v] = odd[s][v] = zero();
  }
  const long stride = long{k} * kGemvStrip;
  const E* base = packed + first * stride;
  int kk = 0;
  for (; kk + 2 <= k; kk += 2) {
    gemv_column<S>(even, base, stride, x[kk], kk);
    gemv_column<S>(odd, base, stride, x[kk + 1], kk + 1);
  }
  if (kk < k) gemv_column<S>(even, base, stride, x[kk], kk);
  for (int s = 0; s < S; ++s) {
    for (int v = 0; v < SV; ++v) {
      const int row = (first + s) * kGemvStrip + v * W;
      if (row >= m) return;
      store_rows(y + row, add(even[s][v], odd[s][v]), m - row < W ? m - row : W);
    }
  }
}

PAIRLAB_GEMV_TARGET void gemv_packed(int m, int k, const E* packed, const float* x, float* y,
                                     bool from_the_end) {
  const int strips = (m + kGemvStrip - 1) / kGemvStrip, pairs = strips / 2;
  const bool odd = strips % 2 == 1;
  if (odd && from_the_end) gemv_strips<1>(m, k, packed, x, y, strips - 1);
  for (int p = 0; p < pairs; ++p) {
    gemv_strips<2>(m, k, packed, x, y, 2 * (from_the_end ? pairs - 1 - p : p));
  }
  if (odd && !from_the_end) gemv_strips<1>(m, k, packed, x, y, strips - 1);
}
