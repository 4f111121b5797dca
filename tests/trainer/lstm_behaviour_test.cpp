#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "trainer/loss.h"
#include "trainer/optimizer.h"
#include "trainer/sequence_net.h"

namespace pairlab::trainer {
namespace {

double sigmoid(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

TEST(LstmClosedForm, WithOnlyBiasesTheCellFollowsTheTextbookRecurrence) {
  const int I = 2, H = 3, B = 1, T = 3;
  std::vector<double> buffer(LstmParams<double>::size(I, H), 0.0);
  LstmParams<double> p(I, H, buffer.data());
  for (int k = 0; k < 4 * H; ++k) p.bias[k] = 0.1 * (k + 1) - 0.6;
  LstmTape<double> tape;
  tape.resize(I, H, B, T);
  double c[3] = {0, 0, 0};
  for (int t = 0; t < T; ++t) {
    tape.input(t).setConstant(5.0);  // ignored: the input weights are zero
    tape.forward_step(p, t);
    for (int k = 0; k < H; ++k) {
      const double i = sigmoid(p.bias[k]), f = sigmoid(p.bias[H + k]);
      const double g = std::tanh(p.bias[2 * H + k]), o = sigmoid(p.bias[3 * H + k]);
      c[k] = f * c[k] + i * g;
      EXPECT_NEAR(tape.hidden(t)(k, 0), o * std::tanh(c[k]), 1e-12) << "step " << t;
    }
  }
}

TEST(LstmClosedForm, ResidualPathWithASilentHeadHoldsTheStartPose) {
  NetShape shape{2, 3, 4, 1, true};
  SequenceNet<double> net(shape);
  Vec<double> params = Vec<double>::Random(net.parameter_count());
  auto view = net.view(params.data());
  view.head_weight.setZero();
  view.head_bias.setZero();
  SequenceNet<double>::Tape tape;
  net.resize(tape, 2, 6);
  const Mat<double> x = Mat<double>::Random(2, 12), y0 = Mat<double>::Random(3, 2);
  net.forward(view, tape, x, y0, Vec<double>::Ones(3));
  for (int t = 0; t < 6; ++t) EXPECT_EQ(tape.output.middleCols(t * 2, 2), y0);
}

// Only memory solves it: the value shown at the first step must be reproduced T steps later,
// with zeros in between.
TEST(LstmMemory, LearnsToRecallTheFirstInputAfterTwelveSteps) {
  const int T = 12, B = 32;
  NetShape shape{1, 1, 12, 1, false};
  SequenceNet<float> net(shape);
  Eigen::VectorXf params(net.parameter_count());
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.3f, 0.3f);
  for (Eigen::Index k = 0; k < params.size(); ++k) params[k] = u(rng);
  Adam adam(params.size(), AdamSettings{1e-2f});
  SequenceNet<float>::Tape tape;
  net.resize(tape, B, T);
  Targets<float> targets;
  targets.rep.setZero(1, T * B);
  targets.rep_mask.setZero(1, T * B);
  targets.rep_mask.rightCols(B).setOnes();
  const Tree tree{{-1}, {0}};
  const LossSpec spec{Representation::Absolute, 1.0, 0.0, 1.0};
  const Vec<float> one = Vec<float>::Ones(1), zero = Vec<float>::Zero(1);
  std::bernoulli_distribution coin(0.5);
  Mat<float> x(1, T * B), g, scratch;
  const Mat<float> y0 = Mat<float>::Zero(1, B);
  Eigen::VectorXf grad(params.size());
  double loss = 1.0;
  for (int step = 0; step < 1500 && loss > 0.02; ++step) {
    x.setZero();
    for (int b = 0; b < B; ++b) {
      x(0, b) = coin(rng) ? 1.0f : -1.0f;
      targets.rep(0, (T - 1) * B + b) = x(0, b);
    }
    const auto view = net.view(params.data());
    net.forward(view, tape, x, y0, one);
    loss = sequence_loss<float>(spec, tree, zero, one, tape.output, targets, count_known(targets),
                                g, scratch);
    grad.setZero();
    auto gview = net.view(grad.data());
    net.backward(view, tape, g, one, gview);
    clip_global_norm(grad, 1.0f);
    adam.step(params, grad);
  }
  EXPECT_LT(loss, 0.05);  // guessing the sign's mean (0) would score 1.0
}

}  // namespace
}  // namespace pairlab::trainer
