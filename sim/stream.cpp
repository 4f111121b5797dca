#include "sim/stream.h"

#include <utility>

#include "sim/random.h"

namespace pairlab::sim {

PerformerStream::PerformerStream(Participant a, Participant b, std::uint64_t study_seed,
                                 NoiseModel noise, double fps)
    : a_(std::move(a)), b_(std::move(b)), study_seed_(study_seed), noise_(noise), fps_(fps) {
  noise_.validate();
  body_a_ = body_of(a_, study_seed_);
  body_b_ = body_of(b_, study_seed_);
  Rng rng(derive_seed(study_seed_, "stream:" + a_.code + "|" + b_.code));
  placement_.centre_x_m = rng.bounded_normal(0.0, 0.04);
  placement_.distance_m = 3.0 + rng.bounded_normal(0.0, 0.04);
  placement_.separation_m = rng.uniform(0.9, 1.1);
  placement_.heading_error_rad = {rng.bounded_normal(0.0, 0.035), rng.bounded_normal(0.0, 0.035)};
  start_take();
}

void PerformerStream::start_take() {
  const auto all = HandCombination::all();
  const int cycle = static_cast<int>(all.size()) * 3;
  condition_.hands = all[(takes_ % cycle) / 3];
  condition_.height = static_cast<Height>(takes_ % 3);
  condition_.repetition = 1 + takes_ / cycle;
  TakeScenario scenario = cell_scenario(a_, b_, condition_.hands, condition_.height,
                                        condition_.repetition, study_seed_, noise_);
  scenario.fps = fps_;
  scenario.placement = placement_;
  scenario.sway_from_body = true;
  scenario.clock_offset_s = emitted_ / fps_;
  scenario.seed = derive_seed(scenario.seed, "stream");
  take_ = simulate_take(scenario);
  in_take_ = 0;
  ++takes_;
}

Frame PerformerStream::next() {
  if (in_take_ >= static_cast<int>(take_.frames.size())) start_take();
  Frame frame = take_.frames[in_take_];
  truth_ = take_.truth[in_take_];
  for (Frame* f : {&frame, &truth_}) {
    f->index = static_cast<int>(emitted_);
    f->time_s = emitted_ / fps_;
  }
  ++in_take_;
  ++emitted_;
  return frame;
}

}  // namespace pairlab::sim
