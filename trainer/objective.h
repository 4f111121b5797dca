// The training objectives: loss (and gradient) of a model's parameters on a set of encoded
// clips. The LSTM objective splits every mini-batch by clips over the pool's threads; each
// thread keeps its own tape and gradient, sized once and reused, and the parts are summed.
#pragma once

#include <memory>
#include <vector>

#include "trainer/mlp.h"
#include "trainer/model.h"
#include "trainer/threads.h"

namespace pairlab::trainer {

class Objective {
 public:
  virtual ~Objective() = default;
  // Loss of the clips `which` (indices into the encoded clips); with grad != nullptr also its
  // gradient (overwritten).
  virtual double evaluate(const Eigen::VectorXf& params, const std::vector<int>& which,
                          Eigen::VectorXf* grad) = 0;
};

std::unique_ptr<Objective> make_objective(const Model& model, const std::vector<EncodedClip>& clips,
                                          ThreadPool& pool);

// The recurrent network's objective, shared by the four LSTM methods (method_lstm.cpp).
std::unique_ptr<Objective> make_lstm_objective(const Model& model,
                                               const std::vector<EncodedClip>& clips,
                                               ThreadPool& pool);

// Window features of the conventional method for every frame of a clip: [window·3J x F],
// column f holds frames f-window+1 .. f (clamped at the first frame), oldest first.
Eigen::MatrixXf vogt_windows(const EncodedClip& clip, int window);

}  // namespace pairlab::trainer
