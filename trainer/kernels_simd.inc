// The body of one x86 kernel variant (trainer/kernels_x86.cpp includes it once per instruction
// set). Expects in scope: PAIRLAB_TARGET, PAIRLAB_TARGET_HALF (PAIRLAB_TARGET and F16C), the
// vector type V of W floats, the primitives load, load_half (W halves to floats), load_n,
// store, store_n, set1, zero, fmadd, add, sub, mul, div, vmin, vmax, tiny_select, and the
// micro-kernel shape MV (vectors of rows) x NR (columns).
//
// No packing: the GEMMs here are a weight matrix against 16-32 columns, or a long dz·xhᵀ whose
// panels stay in L2 with the K blocking below; measured in
// docs/decisions/2026-12-13-trainer-kernels.md.

// Rows of one micro-kernel block, and the K block that keeps a panel of op(B) in L2.
constexpr int MR = MV * W;
constexpr int KC = 256;

// `rows` in (0, W]: a full vector or a masked tail.
PAIRLAB_TARGET inline V load_rows(const float* p, int rows) {
  return rows == W ? load(p) : load_n(p, rows);
}
PAIRLAB_TARGET inline void store_rows(float* p, V v, int rows) {
  if (rows == W) {
    store(p, v);
  } else {
    store_n(p, v, rows);
  }
}

// C[0:NV·W, 0:NC] (+)= A·op(B) over k; with Masked the last vector has only `tail` rows.
// B element (kk, j) at b[kk·bk + j·bn].
template <int NV, int NC, bool Masked>
PAIRLAB_TARGET void micro(int k, const float* a, int lda, const float* b, long bk, long bn,
                          float* c, int ldc, bool accumulate, int tail) {
  V acc[NV][NC];
#pragma GCC unroll 8
  for (int j = 0; j < NC; ++j) {
#pragma GCC unroll 4
    for (int v = 0; v < NV; ++v) {
      const float* at = c + j * long{ldc} + v * W;
      acc[v][j] = !accumulate ? zero() : Masked && v == NV - 1 ? load_n(at, tail) : load(at);
    }
  }
  for (int kk = 0; kk < k; ++kk) {
    const float* ak = a + kk * long{lda};
    V av[NV];
#pragma GCC unroll 4
    for (int v = 0; v < NV; ++v) {
      av[v] = Masked && v == NV - 1 ? load_n(ak + v * W, tail) : load(ak + v * W);
    }
    const float* bkk = b + kk * bk;
#pragma GCC unroll 8
    for (int j = 0; j < NC; ++j) {
      const V bj = set1(bkk[j * bn]);
#pragma GCC unroll 4
      for (int v = 0; v < NV; ++v) acc[v][j] = fmadd(av[v], bj, acc[v][j]);
    }
  }
#pragma GCC unroll 8
  for (int j = 0; j < NC; ++j) {
#pragma GCC unroll 4
    for (int v = 0; v < NV; ++v) {
      float* at = c + j * long{ldc} + v * W;
      if (Masked && v == NV - 1) {
        store_n(at, acc[v][j], tail);
      } else {
        store(at, acc[v][j]);
      }
    }
  }
}

template <int NV, bool Masked>
PAIRLAB_TARGET void micro_columns(int cols, int k, const float* a, int lda, const float* b, long bk,
                                  long bn, float* c, int ldc, bool accumulate, int tail) {
  switch (cols) {
#define PAIRLAB_COLUMNS(n)                                                  \
  case n:                                                                   \
    if constexpr (n <= NR) {                                                \
      micro<NV, n, Masked>(k, a, lda, b, bk, bn, c, ldc, accumulate, tail); \
    }                                                                       \
    break;
    PAIRLAB_COLUMNS(1)
    PAIRLAB_COLUMNS(2)
    PAIRLAB_COLUMNS(3)
    PAIRLAB_COLUMNS(4)
    PAIRLAB_COLUMNS(5)
    PAIRLAB_COLUMNS(6)
    PAIRLAB_COLUMNS(7)
    PAIRLAB_COLUMNS(8)
#undef PAIRLAB_COLUMNS
    default:
      break;
  }
}

template <int NV>
PAIRLAB_TARGET void micro_rows(int tail, int cols, int k, const float* a, int lda, const float* b,
                               long bk, long bn, float* c, int ldc, bool accumulate) {
  if (tail == W) {
    micro_columns<NV, false>(cols, k, a, lda, b, bk, bn, c, ldc, accumulate, tail);
  } else {
    micro_columns<NV, true>(cols, k, a, lda, b, bk, bn, c, ldc, accumulate, tail);
  }
}

PAIRLAB_TARGET void micro_block(int rows, int cols, int k, const float* a, int lda, const float* b,
                                long bk, long bn, float* c, int ldc, bool accumulate) {
  const int nv = (rows + W - 1) / W, tail = rows - (nv - 1) * W;
  if constexpr (MV >= 3) {
    if (nv == 3) return micro_rows<3>(tail, cols, k, a, lda, b, bk, bn, c, ldc, accumulate);
  }
  if (nv == 2) return micro_rows<2>(tail, cols, k, a, lda, b, bk, bn, c, ldc, accumulate);
  micro_rows<1>(tail, cols, k, a, lda, b, bk, bn, c, ldc, accumulate);
}

// One column (the GEMMs' n = 1), GC columns per pass: GC sequential streams, y in L1.
// x element kk at x[kk·incx].
PAIRLAB_TARGET void gemv(int m, int k, const float* a, int lda, const float* x, long incx, float* y,
                         bool accumulate) {
  constexpr int GC = 8;
  for (int k0 = 0; k0 < k; k0 += GC) {
    const int kc = k - k0 < GC ? k - k0 : GC;
    const bool add_to_y = accumulate || k0 > 0;
    V xs[GC];
    const float* ac[GC];
#pragma GCC unroll 8
    for (int j = 0; j < GC; ++j) {
      xs[j] = j < kc ? set1(x[(k0 + j) * incx]) : zero();
      ac[j] = a + (k0 + (j < kc ? j : 0)) * long{lda};
    }
    int i = 0;
    if (kc == GC) {
      for (; i + W <= m; i += W) {
        V s = add_to_y ? load(y + i) : zero();
#pragma GCC unroll 8
        for (int j = 0; j < GC; ++j) s = fmadd(load(ac[j] + i), xs[j], s);
        store(y + i, s);
      }
    }
    for (; i < m; i += W) {
      const int rows = m - i < W ? m - i : W;
      V s = add_to_y ? load_rows(y + i, rows) : zero();
      for (int j = 0; j < kc; ++j) s = fmadd(load_rows(ac[j] + i, rows), xs[j], s);
      store_rows(y + i, s, rows);
    }
  }
}

// The Generator's GEMV over pack_for_gemv's strips, once over float weights and once over half
// (trainer/half_weights.h). Both are one body (kernels_gemv.inc); the half one is compiled with
// PAIRLAB_TARGET_HALF so that the float variant never needs F16C.
static_assert(kGemvStrip % W == 0, "a strip is whole vectors");
constexpr int SV = kGemvStrip / W;
namespace f32 {
#define PAIRLAB_GEMV_TARGET PAIRLAB_TARGET
using E = float;
PAIRLAB_GEMV_TARGET inline V load_weights(const E* p) {
  return load(p);
}
#include "trainer/kernels_gemv.inc"
#undef PAIRLAB_GEMV_TARGET
}  // namespace f32
namespace f16 {
#define PAIRLAB_GEMV_TARGET PAIRLAB_TARGET_HALF
using E = std::uint16_t;
PAIRLAB_GEMV_TARGET inline V load_weights(const E* p) {
  return load_half(p);
}
#include "trainer/kernels_gemv.inc"
#undef PAIRLAB_GEMV_TARGET
}  // namespace f16

PAIRLAB_TARGET void gemm(int m, int n, int k, const float* a, int lda, const float* b, int ldb,
                         bool b_transposed, float* c, int ldc, bool accumulate) {
  if (m <= 0 || n <= 0) return;
  if (k <= 0) {
    if (!accumulate) {
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < m; ++i) c[j * long{ldc} + i] = 0.0f;
      }
    }
    return;
  }
  const long bk = b_transposed ? ldb : 1, bn = b_transposed ? 1 : ldb;
  if (n == 1) return gemv(m, k, a, lda, b, bk, c, accumulate);
  for (int k0 = 0; k0 < k; k0 += KC) {
    const int kc = k - k0 < KC ? k - k0 : KC;
    const bool acc = accumulate || k0 > 0;
    for (int i = 0; i < m; i += MR) {
      const int rows = m - i < MR ? m - i : MR;
      for (int j = 0; j < n; j += NR) {
        const int cols = n - j < NR ? n - j : NR;
        micro_block(rows, cols, kc, a + k0 * long{lda} + i, lda, b + k0 * bk + j * bn, bk, bn,
                    c + j * long{ldc} + i, ldc, acc);
      }
    }
  }
}

// Eigen's rational tanh (generic_fast_tanh_float, FMA clamp), so the variants agree with the
// generic kernels to rounding.
PAIRLAB_TARGET inline V tanh_v(V x0) {
  const V x = vmax(vmin(x0, set1(7.99881172180175781f)), set1(-7.99881172180175781f));
  const V x2 = mul(x, x);
  V p = fmadd(x2, set1(-2.76076847742355e-16f), set1(2.00018790482477e-13f));
  p = fmadd(x2, p, set1(-8.60467152213735e-11f));
  p = fmadd(x2, p, set1(5.12229709037114e-08f));
  p = fmadd(x2, p, set1(1.48572235717979e-05f));
  p = fmadd(x2, p, set1(6.37261928875436e-04f));
  p = fmadd(x2, p, set1(4.89352455891786e-03f));
  p = mul(x, p);
  V q = fmadd(x2, set1(1.19825839466702e-06f), set1(1.18534705686654e-04f));
  q = fmadd(x2, q, set1(2.26843463243900e-03f));
  q = fmadd(x2, q, set1(4.89352518554385e-03f));
  return tiny_select(x0, div(p, q));
}

PAIRLAB_TARGET inline V sigmoid_v(V x) {
  return fmadd(tanh_v(mul(x, set1(0.5f))), set1(0.5f), set1(0.5f));
}

PAIRLAB_TARGET void lstm_forward(int H, int B, float* z, int ldz, const float* bias,
                                 const float* c_prev, float* c, float* tc, int ldc, float* h,
                                 int ldh) {
  for (int b = 0; b < B; ++b) {
    float* zb = z + b * long{ldz};
    const long cb = b * long{ldc};
    for (int r = 0; r < H; r += W) {
      const int rows = H - r < W ? H - r : W;
      V zi = load_rows(zb + r, rows), zf = load_rows(zb + H + r, rows),
        zg = load_rows(zb + 2 * H + r, rows), zo = load_rows(zb + 3 * H + r, rows);
      if (bias) {
        zi = add(zi, load_rows(bias + r, rows));
        zf = add(zf, load_rows(bias + H + r, rows));
        zg = add(zg, load_rows(bias + 2 * H + r, rows));
        zo = add(zo, load_rows(bias + 3 * H + r, rows));
      }
      const V i = sigmoid_v(zi), f = sigmoid_v(zf), g = tanh_v(zg), o = sigmoid_v(zo);
      store_rows(zb + r, i, rows);
      store_rows(zb + H + r, f, rows);
      store_rows(zb + 2 * H + r, g, rows);
      store_rows(zb + 3 * H + r, o, rows);
      const V ig = mul(i, g);
      const V cv = c_prev ? fmadd(f, load_rows(c_prev + cb + r, rows), ig) : ig;
      const V t = tanh_v(cv);
      store_rows(c + cb + r, cv, rows);
      store_rows(tc + cb + r, t, rows);
      store_rows(h + b * long{ldh} + r, mul(o, t), rows);
    }
  }
}

PAIRLAB_TARGET void lstm_backward(int H, int B, const float* gates, int ldg, const float* tc,
                                  const float* c_prev, const float* dh, float* dc_next, int ld,
                                  float* dz, int ldz) {
  const V one = set1(1.0f);
  for (int b = 0; b < B; ++b) {
    const float* gb = gates + b * long{ldg};
    float* zb = dz + b * long{ldz};
    const long at = b * long{ld};
    for (int r = 0; r < H; r += W) {
      const int rows = H - r < W ? H - r : W;
      const V i = load_rows(gb + r, rows), f = load_rows(gb + H + r, rows),
              g = load_rows(gb + 2 * H + r, rows), o = load_rows(gb + 3 * H + r, rows);
      const V t = load_rows(tc + at + r, rows), d = load_rows(dh + at + r, rows);
      store_rows(zb + 3 * H + r, mul(mul(mul(d, t), o), sub(one, o)), rows);
      const V dc = add(mul(mul(d, o), sub(one, mul(t, t))), load_rows(dc_next + at + r, rows));
      store_rows(zb + r, mul(mul(mul(dc, g), i), sub(one, i)), rows);
      store_rows(zb + 2 * H + r, mul(mul(dc, i), sub(one, mul(g, g))), rows);
      const V df =
          c_prev ? mul(mul(mul(dc, load_rows(c_prev + at + r, rows)), f), sub(one, f)) : zero();
      store_rows(zb + H + r, df, rows);
      store_rows(dc_next + at + r, mul(dc, f), rows);
    }
  }
}

const Kernels<float> table{VARIANT_NAME, &gemm, &f32::gemv_packed, &lstm_forward, &lstm_backward};
