// B's bones by construction: an output stage for the LSTM methods of the relative
// representation (root position + one bone vector per joint, features.h). Each generated bone
// vector v_j keeps its direction and takes the length L_j that bone has in the start pose ŷ_0:
//   v'_j = L_j · v_j / |v_j|
// so every frame of a generated B has ŷ_0's bones exactly (forward kinematics from the first
// frame's bones along the tree: the positions are the sums of the bone vectors). The stage
// works in normalised units (ȳ, r = μ + σ ⊙ ȳ) like the network. Its Jacobian per bone is
//   dȳ'/dȳ = diag(1/σ) · L/|v| · (I - u uᵀ) · diag(σ),   u = v/|v|
// A bone of (almost) zero length has no direction and passes through unchanged (an excluded
// joint's vector is always zero).
//
// Symmetric lengths (hyper.symmetric_bones, given a mirror: layout.h's joint -> the other
// side's): a left or right bone takes the mean of its own and its mirror bone's length in ŷ_0.
// Why: a sensor's start pose has each bone's length off by its noise (1.7 cm a bone on the
// demo's realistic sensor, about its frame-to-frame std), and kept bones carry that error along
// shoulder-elbow-wrist-hand into every frame's hand position; the mean of two halves the noise's
// variance where a person's two sides are alike (docs/decisions/2026-12-24-pilot-studies.md,
// sixth session). The lengths are of ŷ_0, data, so the Jacobian above is unchanged.
#pragma once

#include <memory>
#include <vector>

#include "trainer/loss.h"

namespace pairlab::trainer {

template <class T>
class KeptBones {
 public:
  KeptBones(Tree tree, Vec<T> mean, Vec<T> stdev, std::vector<int> mirror = {});
  int joints() const { return tree_.joints(); }
  // The lengths are not ŷ_0's own: its frame passes through apply() too.
  bool symmetric() const { return !mirror_.empty(); }

  // The bone lengths L (metres, [J]) of a start pose ŷ_0 (normalised, [3J]).
  void lengths_of(const T* start, T* lengths) const;
  // In place on one generated frame (normalised, [3J]).
  void apply(const T* lengths, T* frame) const;
  // g: dL/dȳ' of one frame, turned in place into dL/dȳ; `before` is that frame before apply().
  void backward(const T* lengths, const T* before, T* g) const;

 private:
  Tree tree_;
  Vec<T> mean_, stdev_;
  std::vector<int> mirror_;  // empty: each bone's own length
};

struct Model;
// The stage a model's generated frames pass through; nullptr unless it keeps its bones
// (hyper.keep_bones, and a method of the relative representation); symmetric with
// hyper.symmetric_bones.
std::unique_ptr<KeptBones<float>> kept_bones_of(const Model& model);

}  // namespace pairlab::trainer
