// Which training clips early stopping holds back. On tens of takes a random clip's partner
// and conditions are all in training too, so its loss says little about a new person; holding
// back whole participants measures what a lab needs (a model for people it has not seen).
#pragma once

#include <random>
#include <vector>

#include "trainer/clip.h"

namespace pairlab::trainer {

struct ValidationSplit {
  std::vector<int> train, validation;  // clip indices (shuffled for random clips)
  std::vector<Id> held_back;           // participants (empty for random clips)
};

// About `fraction` of the clips (at least one when fraction > 0 and there are 2 clips or
// more; never all). By participant when asked and every clip names both persons: participants
// in a seeded order are held back until the clips involving any of them reach the fraction;
// every such clip is validation, so no held-back participant is seen in training. A
// participant whose clips would leave training empty is skipped. Otherwise random clips.
ValidationSplit validation_split(const std::vector<Clip>& clips, double fraction,
                                 bool by_participant, std::mt19937& rng);

}  // namespace pairlab::trainer
