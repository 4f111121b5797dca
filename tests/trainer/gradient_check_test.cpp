// Analytic gradients against central finite differences, in double precision so the check can
// be tight (relative error ~1e-6) rather than a loose float tolerance.
#include <gtest/gtest.h>

#include <optional>
#include <random>

#include "trainer/contact_loss.h"
#include "trainer/kept_bones.h"
#include "trainer/loss.h"
#include "trainer/mlp.h"
#include "trainer/sequence_net.h"

namespace pairlab::trainer {
namespace {

using Md = Mat<double>;
using Vd = Vec<double>;

Md random_matrix(int rows, int cols, std::mt19937& rng, double scale = 1.0) {
  std::normal_distribution<double> normal(0.0, scale);
  Md m(rows, cols);
  for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = normal(rng);
  return m;
}

Md random_mask(int rows, int cols, std::mt19937& rng) {
  std::bernoulli_distribution keep(0.8);
  Md m(rows, cols);
  for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = keep(rng) ? 1.0 : 0.0;
  return m;
}

// A small tree: root 0, a chain 0-1-2 and a branch 0-3.
Tree small_tree() {
  return Tree{{-1, 0, 1, 0}, {0, 1, 3, 2}};
}

struct Problem {
  NetShape shape;
  LossSpec spec;
  Tree tree = small_tree();
  int batch = 3, steps = 5;
  Md x, y0;
  Vd scale, mean, stdev;
  Targets<double> targets;
};

Problem make_problem(const NetShape& shape, const LossSpec& spec, std::mt19937& rng) {
  Problem p;
  p.shape = shape;
  p.spec = spec;
  const int cols = p.batch * p.steps;
  p.x = random_matrix(shape.input, cols, rng);
  p.y0 = random_matrix(shape.output, p.batch, rng, 0.5);
  p.scale = (random_matrix(shape.output, 1, rng).array().abs() + 0.2).matrix();
  p.mean = random_matrix(shape.output, 1, rng, 0.3);
  p.stdev = (random_matrix(shape.output, 1, rng, 0.2).array().abs() + 0.1).matrix();
  p.targets.rep = random_matrix(shape.output, cols, rng);
  p.targets.rep_mask = random_mask(shape.output, cols, rng);
  p.targets.abs = random_matrix(shape.output, cols, rng, 0.3);
  p.targets.abs_mask = random_mask(shape.output, cols, rng);
  if (spec.w_bone > 0.0) {  // drawn last: the other checks keep their numbers
    const int joints = p.tree.joints();
    p.targets.bone = (random_matrix(joints, cols, rng, 0.3).array().abs() + 0.05).matrix();
    p.targets.bone_mask = random_mask(joints, cols, rng);
  }
  if (spec.w_contact > 0.0 || spec.w_contact_near > 0.0) {  // drawn last, as the bone term's
    // Sequence 0: one pair (A's hand against joint 2), 1: two pairs (joints 2 and 3), 2: no
    // contact known. A's hands near B's, so the soft-argmin has a minimum to move.
    p.targets.contact_joints = {{2}, {2, 3}, {3}};
    p.targets.contact_frame = {2.0, 4.0, -1.0};
    p.targets.contact_a = random_matrix(6, cols, rng, 0.3);
    p.targets.contact_known = random_mask(1, cols, rng);
    p.targets.contact_distance = (random_matrix(1, cols, rng, 0.2).array().abs()).matrix();
    p.targets.contact_near_weight.resize(1, cols);
    for (int c = 0; c < cols; ++c)
      p.targets.contact_near_weight(0, c) =
          near_contact_weight(p.targets.first_frame + c / p.batch, 3.0, 2.0);
  }
  return p;
}

double loss_and_grad(const Problem& p, const SequenceNet<double>& net, const Vd& params, Vd* grad,
                     const KeptBones<double>* bones = nullptr) {
  typename SequenceNet<double>::Tape tape;
  net.resize(tape, p.batch, p.steps);
  auto view = net.view(params.data());
  net.forward(view, tape, p.x, p.y0, p.scale, bones);
  Md g, scratch;
  const double loss = sequence_loss(p.spec, p.tree, p.mean, p.stdev, tape.output, p.targets,
                                    count_known(p.targets), g, scratch);
  if (grad) {
    grad->setZero(params.size());
    auto gview = net.view(grad->data());
    net.backward(view, tape, g, p.scale, gview, bones);
  }
  return loss;
}

// With `keep_bones`, the network's output passes through the kept-bones stage (kept_bones.h),
// its lengths symmetric with a `mirror`.
void expect_gradients_match(const NetShape& shape, const LossSpec& spec, unsigned seed,
                            bool keep_bones = false, const std::vector<int>& mirror = {}) {
  std::mt19937 rng(seed);
  Problem p = make_problem(shape, spec, rng);
  SequenceNet<double> net(shape);
  Vd params = random_matrix(static_cast<int>(net.parameter_count()), 1, rng, 0.4);
  std::optional<KeptBones<double>> kept;
  if (keep_bones) kept.emplace(p.tree, p.mean, p.stdev, mirror);
  const KeptBones<double>* bones = kept ? &*kept : nullptr;
  Vd grad;
  loss_and_grad(p, net, params, &grad, bones);
  const double h = 1e-5;
  double max_rel = 0.0;
  for (Eigen::Index k = 0; k < params.size(); ++k) {
    Vd plus = params, minus = params;
    plus[k] += h;
    minus[k] -= h;
    const double numeric = (loss_and_grad(p, net, plus, nullptr, bones) -
                            loss_and_grad(p, net, minus, nullptr, bones)) /
                           (2 * h);
    const double rel =
        std::abs(numeric - grad[k]) / std::max(1e-3, std::abs(numeric) + std::abs(grad[k]));
    max_rel = std::max(max_rel, rel);
    ASSERT_LT(rel, 1e-5) << "parameter " << k << " analytic " << grad[k] << " numeric " << numeric;
  }
  EXPECT_GT(grad.norm(), 1e-3);  // the check would be empty if every gradient were zero
}

TEST(GradientCheck, ProposedModelMatchesFiniteDifferencesThroughFeedbackAndTree) {
  expect_gradients_match({5, 12, 6, 1, true}, {Representation::Relative, 1.0, 0.7, 0.5}, 1);
}

TEST(GradientCheck, TwoLayerResidualLstmMatchesFiniteDifferences) {
  expect_gradients_match({4, 12, 5, 2, true}, {Representation::Relative, 0.5, 1.0, 0.5}, 2);
}

TEST(GradientCheck, AbsoluteRepresentationModelMatchesFiniteDifferences) {
  expect_gradients_match({5, 12, 6, 1, true}, {Representation::Absolute, 1.0, 0.0, 0.5}, 3);
}

TEST(GradientCheck, RelativeOnlyModelMatchesFiniteDifferences) {
  expect_gradients_match({5, 12, 6, 1, true}, {Representation::Relative, 1.0, 0.0, 0.5}, 4);
}

TEST(GradientCheck, NoResidualModelMatchesFiniteDifferences) {
  expect_gradients_match({5, 12, 6, 2, false}, {Representation::Relative, 1.0, 1.0, 0.5}, 5);
}

// The bone-length term (B's bones as long as in the clip's first frame), with the other two.
TEST(GradientCheck, BoneLengthTermMatchesFiniteDifferences) {
  LossSpec spec{Representation::Relative, 1.0, 0.7, 0.5};
  spec.w_bone = 0.3;
  spec.bone_scale_m = 0.2;
  expect_gradients_match({5, 12, 6, 1, true}, spec, 6);
  spec.w_rep = 0.0;  // the term alone
  spec.w_abs = 0.0;
  expect_gradients_match({5, 12, 6, 2, true}, spec, 7);
}

// The contact terms (contact_loss.h): the soft-argmin frame of the meeting hands' distance and
// that distance near the true contact, alone, with the others, and through kept bones.
TEST(GradientCheck, ContactTimingTermMatchesFiniteDifferences) {
  LossSpec spec{Representation::Relative, 0.0, 0.0, 0.5};
  spec.w_contact = 0.8;
  spec.contact_frame_scale = 2.0;
  spec.contact_temperature_m = 0.3;  // wide enough that every frame has a share
  expect_gradients_match({5, 12, 6, 1, true}, spec, 11);
  spec.w_rep = 1.0;
  spec.w_abs = 0.7;
  expect_gradients_match({4, 12, 5, 2, true}, spec, 12, true);
}

// A cool temperature (the problem's distances are tenths of a metre, so 5 cm here is as sharp
// as the pilots' 5 mm against their centimetres): a few frames carry the soft closest frame.
TEST(GradientCheck, ContactTimingTermAtACoolTemperatureMatchesFiniteDifferences) {
  LossSpec spec{Representation::Relative, 1.0, 0.7, 0.5};
  spec.w_contact = 0.8;
  spec.contact_frame_scale = 2.0;
  spec.contact_temperature_m = 0.05;
  expect_gradients_match({5, 12, 6, 1, true}, spec, 17);
  expect_gradients_match({4, 12, 5, 2, true}, spec, 18, true);
}

TEST(GradientCheck, NearContactDistanceTermMatchesFiniteDifferences) {
  LossSpec spec{Representation::Relative, 0.0, 0.0, 0.5};
  spec.w_contact_near = 0.6;
  spec.contact_near_scale_m = 0.2;
  expect_gradients_match({5, 12, 6, 1, true}, spec, 13);
  spec.w_rep = 1.0;
  spec.w_contact = 0.5;
  spec.contact_temperature_m = 0.3;
  expect_gradients_match({5, 12, 6, 1, false}, spec, 14, true);
}

// B's bones kept by construction: the output stage after the residual sum, so the gradient
// runs through it into the fed-back pose and along the residual path.
TEST(GradientCheck, KeptBonesOutputMatchesFiniteDifferences) {
  expect_gradients_match({5, 12, 6, 1, true}, {Representation::Relative, 1.0, 0.7, 0.5}, 8, true);
  expect_gradients_match({4, 12, 5, 2, true}, {Representation::Relative, 1.0, 0.0, 0.5}, 9, true);
  expect_gradients_match({5, 12, 6, 1, false}, {Representation::Relative, 1.0, 1.0, 0.5}, 10, true);
}

// Symmetric lengths (joints 1 and 3 of the small tree are a left/right pair): the lengths are
// the start pose's, data, so the stage's Jacobian is the same with other lengths.
TEST(GradientCheck, SymmetricKeptBonesMatchFiniteDifferences) {
  const std::vector<int> mirror{0, 3, 2, 1};
  expect_gradients_match({5, 12, 6, 1, true}, {Representation::Relative, 1.0, 0.7, 0.5}, 15, true,
                         mirror);
  expect_gradients_match({5, 12, 6, 1, false}, {Representation::Relative, 1.0, 1.0, 0.5}, 16, true,
                         mirror);
}

// The multi-answer loss: per sequence the lower of two answers, its gradient that answer's.
double min_answer_loss_and_grad(const Problem& p, const Targets<double>& alternative,
                                const std::vector<bool>& has, const SequenceNet<double>& net,
                                const Vd& params, Vd* grad) {
  typename SequenceNet<double>::Tape tape;
  net.resize(tape, p.batch, p.steps);
  auto view = net.view(params.data());
  net.forward(view, tape, p.x, p.y0, p.scale);
  Md g, scratch;
  const double loss = min_answer_loss(p.spec, p.tree, p.mean, p.stdev, tape.output, p.targets,
                                      alternative, has, count_known(p.targets), g, scratch);
  if (grad) {
    grad->setZero(params.size());
    auto gview = net.view(grad->data());
    net.backward(view, tape, g, p.scale, gview);
  }
  return loss;
}

TEST(GradientCheck, MultiAnswerLossMatchesFiniteDifferences) {
  std::mt19937 rng(7);
  const NetShape shape{5, 12, 6, 1, true};
  Problem p = make_problem(shape, {Representation::Relative, 1.0, 0.7, 0.5}, rng);
  SequenceNet<double> net(shape);
  const Vd params = random_matrix(static_cast<int>(net.parameter_count()), 1, rng, 0.4);
  // Sequence 0's other answer is close to what the network generates (so it is chosen),
  // sequence 1 has none, sequence 2's is random (the recorded one may win).
  typename SequenceNet<double>::Tape tape;
  net.resize(tape, p.batch, p.steps);
  net.forward(net.view(params.data()), tape, p.x, p.y0, p.scale);
  Targets<double> alt = p.targets;
  Md abs_generated;
  relative_to_absolute(p.tree, p.mean, p.stdev, tape.output, abs_generated);
  alt.rep = random_matrix(shape.output, p.batch * p.steps, rng);
  alt.abs = random_matrix(shape.output, p.batch * p.steps, rng, 0.3);
  for (int t = 0; t < p.steps; ++t) {
    alt.rep.col(t * p.batch) = tape.output.col(t * p.batch) + 0.05 * Vd::Ones(shape.output);
    alt.abs.col(t * p.batch) = abs_generated.col(t * p.batch);
  }
  const std::vector<bool> has{true, false, true};
  Vd grad;
  const double loss = min_answer_loss_and_grad(p, alt, has, net, params, &grad);
  EXPECT_LT(loss, loss_and_grad(p, net, params, nullptr));  // the other answer was taken
  const double h = 1e-5;
  for (Eigen::Index k = 0; k < params.size(); ++k) {
    Vd plus = params, minus = params;
    plus[k] += h;
    minus[k] -= h;
    const double numeric = (min_answer_loss_and_grad(p, alt, has, net, plus, nullptr) -
                            min_answer_loss_and_grad(p, alt, has, net, minus, nullptr)) /
                           (2 * h);
    const double rel =
        std::abs(numeric - grad[k]) / std::max(1e-3, std::abs(numeric) + std::abs(grad[k]));
    ASSERT_LT(rel, 1e-5) << "parameter " << k << " analytic " << grad[k] << " numeric " << numeric;
  }
  EXPECT_GT(grad.norm(), 1e-3);
}

// The conventional method's loss as VogtObjective computes it: the MLP's PCA coefficients
// through the output basis to a pose, masked mean squared error against the target.
struct VogtProblem {
  Mlp<double> mlp{7, 9, 4};
  Md p, basis, y, mask;
  Vd centre;
  double w = 0.8;
};

double vogt_loss_and_grad(const VogtProblem& v, const Vd& params, Vd* grad) {
  Md z, o;
  v.mlp.forward(params.data(), v.p, z, o);
  Md pose = v.basis * o;
  pose.colwise() += v.centre;
  const Md diff = (pose - v.y).cwiseProduct(v.mask);
  const double count = std::max(1.0, v.mask.sum());
  if (grad) {
    grad->setZero(params.size());
    const Md d_o = v.basis.transpose() * diff * (2.0 * v.w / count);
    v.mlp.backward(params.data(), v.p, z, d_o, grad->data());
  }
  return v.w * diff.squaredNorm() / count;
}

TEST(GradientCheck, ConventionalMlpMatchesFiniteDifferences) {
  std::mt19937 rng(6);
  VogtProblem v;
  const int frames = 11, pose_dims = 10;
  v.p = random_matrix(v.mlp.input, frames, rng);
  v.basis = random_matrix(pose_dims, v.mlp.output, rng, 0.5);
  v.centre = random_matrix(pose_dims, 1, rng, 0.3);
  v.y = random_matrix(pose_dims, frames, rng);
  v.mask = random_mask(pose_dims, frames, rng);
  Vd params = random_matrix(static_cast<int>(v.mlp.parameter_count()), 1, rng, 0.4);
  Vd grad;
  vogt_loss_and_grad(v, params, &grad);
  const double h = 1e-5;
  for (Eigen::Index k = 0; k < params.size(); ++k) {
    Vd plus = params, minus = params;
    plus[k] += h;
    minus[k] -= h;
    const double numeric =
        (vogt_loss_and_grad(v, plus, nullptr) - vogt_loss_and_grad(v, minus, nullptr)) / (2 * h);
    const double rel =
        std::abs(numeric - grad[k]) / std::max(1e-3, std::abs(numeric) + std::abs(grad[k]));
    ASSERT_LT(rel, 1e-5) << "parameter " << k << " analytic " << grad[k] << " numeric " << numeric;
  }
  // Not an empty check: every block (W1, b1, W2, b2) has a gradient to compare.
  const auto blocks = {std::ptrdiff_t{0}, std::ptrdiff_t{v.mlp.hidden} * v.mlp.input,
                       std::ptrdiff_t{v.mlp.hidden} * (v.mlp.input + 1),
                       v.mlp.parameter_count() - v.mlp.output};
  for (std::ptrdiff_t start : blocks)
    EXPECT_GT(std::abs(grad[start]) + std::abs(grad[start + 1]), 1e-6);
}

}  // namespace
}  // namespace pairlab::trainer
