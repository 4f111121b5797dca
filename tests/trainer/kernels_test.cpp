// Every tuned kernel variant against the generic (Eigen) one on random shapes, most of them not
// multiples of any vector width, with leading dimensions wider than the rows so that writes
// outside a result would show. The whole trainer suite also runs once per variant
// (PAIRLAB_KERNELS, tests/trainer/CMakeLists.txt).
#include "trainer/kernels.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <random>

#include "trainer/half_weights.h"
#include "trainer/sequence_net.h"

namespace pairlab::trainer {
namespace {

constexpr float kUntouched = 12345.0f;

std::vector<float> random_values(std::size_t n, std::mt19937& rng, float scale = 1.0f) {
  std::normal_distribution<float> normal(0.0f, scale);
  std::vector<float> v(n);
  for (float& x : v) x = normal(rng);
  return v;
}

// A [rows x cols] matrix with leading dimension rows + 3; the padding holds kUntouched.
struct Padded {
  int rows, cols, ld;
  std::vector<float> data;
  Padded(int r, int c, std::mt19937& rng, float scale = 1.0f)
      : rows(r), cols(c), ld(r + 3), data(random_values(std::size_t(ld) * c + 5, rng, scale)) {
    for (int j = 0; j < c; ++j) {
      for (int i = r; i < ld; ++i) at(i, j) = kUntouched;
    }
    for (std::size_t k = std::size_t(ld) * c; k < data.size(); ++k) data[k] = kUntouched;
  }
  float& at(int i, int j) { return data[std::size_t(j) * ld + i]; }
  float at(int i, int j) const { return data[std::size_t(j) * ld + i]; }
  float* ptr() { return data.data(); }
};

void expect_padding_untouched(const Padded& m, const char* what) {
  for (int j = 0; j < m.cols; ++j) {
    for (int i = m.rows; i < m.ld; ++i) ASSERT_EQ(m.at(i, j), kUntouched) << what << " " << i;
  }
  for (std::size_t k = std::size_t(m.ld) * m.cols; k < m.data.size(); ++k) {
    ASSERT_EQ(m.data[k], kUntouched) << what << " past the end";
  }
}

void expect_close(const Padded& got, const Padded& want, float tolerance, const char* what) {
  for (int j = 0; j < want.cols; ++j) {
    for (int i = 0; i < want.rows; ++i) {
      ASSERT_NEAR(got.at(i, j), want.at(i, j), tolerance * (1.0f + std::abs(want.at(i, j))))
          << what << " (" << i << ", " << j << ")";
    }
  }
  expect_padding_untouched(got, what);
}

class KernelVariant : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    variant_ = kernel_variant(GetParam());
    if (!variant_) GTEST_SKIP() << GetParam() << " is not supported by this CPU";
  }
  const Kernels<float>* variant_ = nullptr;
  const Kernels<float>& generic_ = *kernel_variant("generic");
};

TEST_P(KernelVariant, GemmAgreesWithGenericOnOddShapesBothLayoutsAndAccumulation) {
  std::mt19937 rng(7);
  for (int m : {1, 7, 17, 50, 131}) {
    for (int n : {1, 2, 5, 9, 16, 19}) {
      for (int k : {1, 3, 75, 300}) {
        for (bool transposed : {false, true}) {
          for (bool accumulate : {false, true}) {
            Padded a(m, k, rng), b(transposed ? n : k, transposed ? k : n, rng);
            Padded want(m, n, rng), got = want;
            generic_.gemm(m, n, k, a.ptr(), a.ld, b.ptr(), b.ld, transposed, want.ptr(), want.ld,
                          accumulate);
            variant_->gemm(m, n, k, a.ptr(), a.ld, b.ptr(), b.ld, transposed, got.ptr(), got.ld,
                           accumulate);
            // Rounding grows with the length of the sums, not with their (cancelling) values.
            SCOPED_TRACE(testing::Message() << m << "x" << n << "x" << k << " t=" << transposed
                                            << " acc=" << accumulate);
            expect_close(got, want, 1e-6f * std::sqrt(float(k)), "C");
          }
        }
      }
    }
  }
}

TEST_P(KernelVariant, GemvAgreesWithGenericAndDoesNotDependOnItsRowOrder) {
  std::mt19937 rng(9);
  // Odd and even strip counts (a strip is kGemvStrip rows), partial last strips, odd k.
  for (int m : {1, 13, 16, 33, 75, 130, 1024}) {
    for (int k : {0, 1, 7, 9, 406}) {
      SCOPED_TRACE(testing::Message() << m << "x" << k);
      Padded a(m, k, rng), x(k, 1, rng), want(m, 1, rng), got = want, back = want;
      const std::vector<float> packed = pack_for_gemv(m, k, a.ptr(), a.ld);
      generic_.gemv(m, k, packed.data(), x.ptr(), want.ptr(), false);
      variant_->gemv(m, k, packed.data(), x.ptr(), got.ptr(), false);
      variant_->gemv(m, k, packed.data(), x.ptr(), back.ptr(), true);
      expect_close(got, want, 1e-6f * std::sqrt(float(k + 1)), "y");
      expect_padding_untouched(back, "y from the end");
      for (int i = 0; i < m; ++i) ASSERT_EQ(back.at(i, 0), got.at(i, 0)) << i;
    }
  }
}

// Half weights change the weights, not the arithmetic: the half GEMV equals the float one over
// the same weights rounded to half, bit for bit, in either row order.
TEST_P(KernelVariant, HalfWeightGemvEqualsTheFloatGemvOverTheRoundedWeights) {
  const GemvHalf gemv_half = gemv_half_variant(GetParam());
  if (!gemv_half) GTEST_SKIP() << GetParam() << " has no half-weight GEMV on this CPU (F16C)";
  std::mt19937 rng(13);
  for (int m : {1, 13, 16, 33, 75, 1024}) {
    for (int k : {0, 1, 7, 406}) {
      SCOPED_TRACE(testing::Message() << m << "x" << k);
      Padded a(m, k, rng, 0.1f), x(k, 1, rng), want(m, 1, rng), got = want, back = want;
      const std::vector<std::uint16_t> half = pack_for_gemv_half(m, k, a.ptr(), a.ld);
      Padded rounded = a;
      for (int j = 0; j < k; ++j) {
        for (int i = 0; i < m; ++i) rounded.at(i, j) = float(Eigen::half(a.at(i, j)));
      }
      const std::vector<float> packed = pack_for_gemv(m, k, rounded.ptr(), rounded.ld);
      ASSERT_EQ(half.size(), packed.size());
      variant_->gemv(m, k, packed.data(), x.ptr(), want.ptr(), false);
      gemv_half(m, k, half.data(), x.ptr(), got.ptr(), false);
      gemv_half(m, k, half.data(), x.ptr(), back.ptr(), true);
      expect_padding_untouched(got, "y");
      expect_padding_untouched(back, "y from the end");
      for (int i = 0; i < m; ++i) {
        ASSERT_EQ(got.at(i, 0), want.at(i, 0)) << i;
        ASSERT_EQ(back.at(i, 0), want.at(i, 0)) << i;
      }
    }
  }
}

TEST_P(KernelVariant, LstmGatesAgreeWithGenericIncludingSaturatedAndTinyInputs) {
  std::mt19937 rng(11);
  for (int H : {1, 5, 16, 19, 37}) {
    for (int B : {1, 3, 16}) {
      for (bool with_bias : {false, true}) {
        for (bool with_prev : {false, true}) {
          SCOPED_TRACE(testing::Message() << "H=" << H << " B=" << B << " bias=" << with_bias
                                          << " prev=" << with_prev);
          Padded z(4 * H, B, rng, 4.0f), bias(4 * H, 1, rng), prev(H, B, rng);
          // Saturated gates and the tiny range where tanh(x) is x.
          z.at(0, 0) = 30.0f;
          z.at(4 * H - 1, B - 1) = -30.0f;
          z.at(2 * H, 0) = 1e-5f;
          Padded zg = z, cg(H, B, rng), tcg(H, B, rng), hg(H, B, rng);
          Padded zv = z, cv = cg, tcv = tcg, hv = hg;
          generic_.lstm_forward(H, B, zg.ptr(), zg.ld, with_bias ? bias.ptr() : nullptr,
                                with_prev ? prev.ptr() : nullptr, cg.ptr(), tcg.ptr(), cg.ld,
                                hg.ptr(), hg.ld);
          variant_->lstm_forward(H, B, zv.ptr(), zv.ld, with_bias ? bias.ptr() : nullptr,
                                 with_prev ? prev.ptr() : nullptr, cv.ptr(), tcv.ptr(), cv.ld,
                                 hv.ptr(), hv.ld);
          expect_close(zv, zg, 1e-6f, "gates");
          expect_close(cv, cg, 1e-6f, "c");
          expect_close(tcv, tcg, 1e-6f, "tanh(c)");
          expect_close(hv, hg, 1e-6f, "h");

          Padded dh(H, B, rng), dcg(H, B, rng), dzg(4 * H, B, rng);
          Padded dcv = dcg, dzv = dzg;
          generic_.lstm_backward(H, B, zg.ptr(), zg.ld, tcg.ptr(), with_prev ? prev.ptr() : nullptr,
                                 dh.ptr(), dcg.ptr(), dh.ld, dzg.ptr(), dzg.ld);
          variant_->lstm_backward(H, B, zg.ptr(), zg.ld, tcg.ptr(),
                                  with_prev ? prev.ptr() : nullptr, dh.ptr(), dcv.ptr(), dh.ld,
                                  dzv.ptr(), dzv.ld);
          expect_close(dzv, dzg, 1e-6f, "dz");
          expect_close(dcv, dcg, 1e-6f, "dc");
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Tuned, KernelVariant, ::testing::Values("avx2", "avx512"),
                         [](const auto& info) { return info.param; });

TEST(Kernels, TheRequestedVariantIsTheOneInUse) {
  const char* wanted = std::getenv("PAIRLAB_KERNELS");
  if (!wanted || !*wanted) {
    // Unrequested: the widest this CPU runs.
    for (const char* best : {"avx512", "avx2", "generic"}) {
      if (kernel_variant(best)) {
        EXPECT_STREQ(kernels<float>().name, best);
        return;
      }
    }
  }
  if (!kernel_variant(wanted)) GTEST_SKIP() << wanted << " is not supported by this CPU";
  EXPECT_STREQ(kernels<float>().name, wanted);
}

// The packed layout itself: the generic GEMV over it is the plain product of the matrix, in
// float and in double (the variants are compared with the generic one above).
TEST(Kernels, GemvOverThePackedLayoutIsTheProductOfTheMatrix) {
  std::mt19937 rng(13);
  for (int m : {1, 15, 16, 17, 75}) {
    for (int k : {0, 3, 406}) {
      SCOPED_TRACE(testing::Message() << m << "x" << k);
      const int lda = m + 2;
      const std::vector<float> af = random_values(std::size_t(lda) * k, rng);
      const std::vector<float> xf = random_values(std::size_t(k), rng);
      const std::vector<double> ad(af.begin(), af.end()), xd(xf.begin(), xf.end());
      std::vector<float> yf(std::size_t(m), kUntouched);
      std::vector<double> yd(std::size_t(m), kUntouched);
      kernel_variant("generic")->gemv(m, k, pack_for_gemv(m, k, af.data(), lda).data(), xf.data(),
                                      yf.data(), false);
      kernels<double>().gemv(m, k, pack_for_gemv(m, k, ad.data(), lda).data(), xd.data(), yd.data(),
                             true);
      for (int i = 0; i < m; ++i) {
        double want = 0.0;
        for (int j = 0; j < k; ++j) want += ad[std::size_t(j) * lda + i] * xd[j];
        ASSERT_NEAR(yd[i], want, 1e-12 * (1.0 + k)) << i;
        ASSERT_NEAR(yf[i], want, 1e-5 * (1.0 + std::abs(want)) * std::sqrt(k + 1.0)) << i;
      }
    }
  }
}

// The network in float through the kernels in use, against the same network in double through
// Eigen (which the finite-difference checks cover), on sizes no vector width divides.
TEST(Kernels, FloatNetworkMatchesTheDoubleNetworkForwardAndBackward) {
  const NetShape shape{7, 5, 19, 2, true};
  const int batch = 3, steps = 6;
  SequenceNet<float> nf(shape);
  SequenceNet<double> nd(shape);
  std::mt19937 rng(5);
  const auto params = random_values(std::size_t(nf.parameter_count()), rng, 0.3f);
  Eigen::VectorXf pf = Eigen::Map<const Eigen::VectorXf>(params.data(), params.size());
  Eigen::VectorXd pd = pf.cast<double>();
  const auto rnd = [&](int r, int c) {
    const auto v = random_values(std::size_t(r) * c, rng);
    return Eigen::Map<const Mat<float>>(v.data(), r, c).eval();
  };
  const Mat<float> x = rnd(7, batch * steps), y0 = rnd(5, batch), g = rnd(5, batch * steps);
  const Vec<float> scale = rnd(5, 1).array().abs() + 0.1f;

  SequenceNet<float>::Tape tf;
  nf.resize(tf, batch, steps);
  nf.forward(nf.view(pf.data()), tf, x, y0, scale);
  Eigen::VectorXf gf = Eigen::VectorXf::Zero(pf.size());
  auto gvf = nf.view(gf.data());
  nf.backward(nf.view(pf.data()), tf, g, scale, gvf);

  SequenceNet<double>::Tape td;
  nd.resize(td, batch, steps);
  const Vec<double> scaled = scale.cast<double>();
  nd.forward(nd.view(pd.data()), td, x.cast<double>(), y0.cast<double>(), scaled);
  Eigen::VectorXd gd = Eigen::VectorXd::Zero(pd.size());
  auto gvd = nd.view(gd.data());
  nd.backward(nd.view(pd.data()), td, g.cast<double>(), scaled, gvd);

  EXPECT_LT((tf.output.cast<double>() - td.output).cwiseAbs().maxCoeff(),
            1e-5 * (1.0 + td.output.cwiseAbs().maxCoeff()));
  EXPECT_LT((gf.cast<double>() - gd).norm(), 1e-5 * gd.norm()) << kernels<float>().name;
}

}  // namespace
}  // namespace pairlab::trainer
