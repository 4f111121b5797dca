#include "trainer/augment.h"

#include <algorithm>
#include <cmath>

namespace pairlab::trainer {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Mean root position over the frames where the root is known (origin when never).
Eigen::Vector3f mean_root(const Layout& layout, const std::vector<Pose>& poses) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  int n = 0;
  for (const Pose& p : poses) {
    if (p.known(layout.root)) {
      sum += p.position.col(layout.root);
      ++n;
    }
  }
  return n ? Eigen::Vector3f(sum / static_cast<float>(n)) : sum;
}

// The horizontal unit vector from A to B (x when they share a place).
Eigen::Vector3f facing(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  Eigen::Vector3f d(b.x() - a.x(), 0.0f, b.z() - a.z());
  if (d.norm() < 1e-4f) return Eigen::Vector3f::UnitX();
  return d.normalized();
}

// Reflection through the vertical plane through `point` with horizontal normal `normal`; each
// joint lands on its mirror joint, state and all.
Pose reflected(const Layout& layout, const Pose& pose, const Eigen::Vector3f& point,
               const Eigen::Vector3f& normal) {
  Pose out = pose;
  for (int j = 0; j < pose.joint_count(); ++j) {
    const Eigen::Vector3f p = pose.position.col(j);
    const int m = layout.mirror[j];
    out.position.col(m) = p - 2.0f * (p - point).dot(normal) * normal;
    out.state[m] = pose.state[j];
  }
  return out;
}

Hand mirrored_hand(Hand h) {
  return h == Hand::Left ? Hand::Right : h == Hand::Right ? Hand::Left : Hand::Both;
}

JointState worse(JointState a, JointState b) {
  if (a == JointState::NotTracked || b == JointState::NotTracked) return JointState::NotTracked;
  if (a == JointState::Inferred || b == JointState::Inferred) return JointState::Inferred;
  return JointState::Tracked;
}

Pose sample(const std::vector<Pose>& poses, double at) {
  const int last = static_cast<int>(poses.size()) - 1;
  at = std::clamp(at, 0.0, static_cast<double>(last));
  const int lo = static_cast<int>(std::floor(at));
  const int hi = std::min(last, lo + 1);
  const auto w = static_cast<float>(at - lo);
  Pose out = poses[lo];
  if (hi == lo || w == 0.0f) return out;
  out.position = (1.0f - w) * poses[lo].position + w * poses[hi].position;
  for (int j = 0; j < out.joint_count(); ++j)
    out.state[j] = worse(poses[lo].state[j], poses[hi].state[j]);
  return out;
}

}  // namespace

Clip mirror_clip(const Layout& layout, const Clip& clip) {
  const Eigen::Vector3f a = mean_root(layout, clip.input), b = mean_root(layout, clip.target);
  const Eigen::Vector3f d = facing(a, b);
  const Eigen::Vector3f normal(-d.z(), 0.0f, d.x());
  const Eigen::Vector3f middle = 0.5f * (a + b);
  Clip out = clip;
  for (auto* poses : {&out.input, &out.target}) {
    for (Pose& p : *poses) p = reflected(layout, p, middle, normal);
  }
  out.input_hand = mirrored_hand(clip.input_hand);
  out.target_hand = mirrored_hand(clip.target_hand);
  out.hands = HandCombination{mirrored_hand(clip.hands.a), mirrored_hand(clip.hands.b)};
  return out;
}

std::vector<Pose> mirrored_partner(const Layout& layout, const Clip& clip) {
  const Eigen::Vector3f a = mean_root(layout, clip.input), b = mean_root(layout, clip.target);
  const Eigen::Vector3f d = facing(a, b);
  const Eigen::Vector3f normal(-d.z(), 0.0f, d.x());
  std::vector<Pose> out;
  out.reserve(clip.target.size());
  for (const Pose& p : clip.target) out.push_back(reflected(layout, p, b, normal));
  return out;
}

Clip rotate_clip(const Layout& layout, const Clip& clip, double radians) {
  const Eigen::Vector3f middle =
      0.5f * (mean_root(layout, clip.input) + mean_root(layout, clip.target));
  const auto c = static_cast<float>(std::cos(radians)), s = static_cast<float>(std::sin(radians));
  Clip out = clip;
  for (auto* poses : {&out.input, &out.target}) {
    for (Pose& p : *poses) {
      for (int j = 0; j < p.joint_count(); ++j) {
        const float x = p.position(0, j) - middle.x(), z = p.position(2, j) - middle.z();
        p.position(0, j) = middle.x() + c * x + s * z;
        p.position(2, j) = middle.z() - s * x + c * z;
      }
    }
  }
  return out;
}

Clip warp_clip(const Clip& clip, double speed, double bend) {
  const int F = clip.frames();
  const int frames = std::max(2, static_cast<int>(std::lround((F - 1) / speed)) + 1);
  Clip out = clip;
  out.input.clear();
  out.target.clear();
  for (int k = 0; k < frames; ++k) {
    const double u = static_cast<double>(k) / (frames - 1);
    const double at = (u + bend * std::sin(kPi * u) / kPi) * (F - 1);
    out.input.push_back(sample(clip.input, at));
    out.target.push_back(sample(clip.target, at));
  }
  return out;
}

Clip scale_person(const Layout& layout, const Clip& clip, bool target, double factor) {
  Clip out = clip;
  std::vector<Pose>& poses = target ? out.target : out.input;
  float floor_y = std::numeric_limits<float>::infinity();
  for (const Pose& p : poses) {
    for (int j = 0; j < p.joint_count(); ++j)
      if (p.known(j)) floor_y = std::min(floor_y, p.position(1, j));
  }
  if (!std::isfinite(floor_y)) return out;
  const auto f = static_cast<float>(factor);
  for (Pose& p : poses) {
    if (!p.known(layout.root)) continue;  // no place to scale about: left as recorded
    const Eigen::Vector3f base(p.position(0, layout.root), floor_y, p.position(2, layout.root));
    p.position = ((p.position.colwise() - base) * f).colwise() + base;
  }
  return out;
}

Clip translate_clip(const Clip& clip, const Eigen::Vector3f& shift) {
  Clip out = clip;
  for (auto* poses : {&out.input, &out.target}) {
    for (Pose& p : *poses) p.position.colwise() += shift;
  }
  return out;
}

Clip augment_clip(const Layout& layout, const Clip& clip, const HyperParameters& h,
                  std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  // Every draw happens whatever is enabled, so one setting's change does not reshuffle the
  // others' draws.
  const double speed = 1.0 + h.aug_time_warp * unit(rng);
  const double bend = std::min(0.9, 2.0 * h.aug_time_warp) * unit(rng);
  const double scale_a = 1.0 + h.aug_bone_scale * unit(rng);
  const double scale_b = 1.0 + h.aug_bone_scale * unit(rng);
  const bool mirror = std::uniform_real_distribution<double>(0.0, 1.0)(rng) < h.aug_mirror;
  const double angle = h.aug_rotate_deg * kPi / 180.0 * unit(rng);
  const Eigen::Vector3f shift(static_cast<float>(h.aug_translate_m * unit(rng)), 0.0f,
                              static_cast<float>(h.aug_translate_m * unit(rng)));
  if (!h.augment) return clip;
  Clip out = h.aug_time_warp > 0.0 ? warp_clip(clip, speed, bend) : clip;
  if (h.aug_bone_scale > 0.0) {
    out = scale_person(layout, out, false, scale_a);
    out = scale_person(layout, out, true, scale_b);
  }
  if (mirror) out = mirror_clip(layout, out);
  if (h.aug_rotate_deg > 0.0) out = rotate_clip(layout, out, angle);
  if (h.aug_translate_m > 0.0) out = translate_clip(out, shift);
  return out;
}

std::vector<Clip> augmented_epoch(const Layout& layout, const std::vector<Clip>& clips,
                                  const HyperParameters& h, int epoch) {
  std::mt19937 rng(h.seed * 1000003u + static_cast<unsigned>(epoch));
  std::bernoulli_distribution drop(std::clamp(h.input_dropout, 0.0, 1.0));
  std::vector<Clip> out;
  out.reserve(clips.size());
  for (const Clip& c : clips) {
    out.push_back(augment_clip(layout, c, h, rng));
    if (h.input_dropout > 0.0) {
      // A dropped input joint is held at its last known value by the encoder, like a joint the
      // sensor lost: the network learns not to lean on any one joint of A.
      for (Pose& p : out.back().input) {
        for (int j = 0; j < p.joint_count(); ++j)
          if (drop(rng)) p.state[j] = JointState::NotTracked;
      }
    }
  }
  return out;
}

}  // namespace pairlab::trainer
