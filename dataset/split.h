// Train/test splits of a study's takes, deterministic for a seed. Only takes that are
// `complete` and not generated are split; the others belong to neither part.
//
// Stratified (the paper's 3:1, 477/159 on the default plan): the takes are grouped by
// condition ("RR-high", ...; takes without a known condition form one more group). Each group
// gives round-down(n * fraction) takes to test; the takes still missing to reach
// round(N * fraction) in total go one each to the groups with the largest remainders
// (largest-remainder apportionment; equal remainders are ordered by the seed). Which takes of a
// group go to test is a seeded shuffle of the group in the order of the takes' keys.
//
// The draw depends on the takes' keys, never on their ids or the order given: the same takes
// recorded in another order (takes simulated at once get their ids as they finish) or copied
// into another study give the same split for the same seed.
//
// Participant-disjoint: a set of test participants is chosen (seeded, greedy, see split.cpp)
// so that the takes involving any of them come closest to the test fraction. Every take with a
// test participant - as A or as B - is in test, so no test participant is ever seen in
// training; a take pairing a test with a training participant goes to test (nothing is
// thrown away). See docs/decisions/2026-12-13-splits.md.
#pragma once

#include <string>
#include <vector>

#include "dataset/study.h"
#include "dataset/types.h"

namespace pairlab {

struct SplitOptions {
  std::string name;  // empty: "<kind>-<seed>"
  SplitKind kind = SplitKind::Stratified;
  unsigned seed = 0;
  double test_fraction = 0.25;
};

// The takes a split draws from: complete and not generated, in the order given.
std::vector<Take> splittable_takes(const std::vector<Take>& takes);

// The stratum of a take: its condition code, or "unknown".
std::string split_stratum(const Take& take);

// Makes the split (not stored; id 0). train and test are sorted by take id. Throws
// RefusedInput (dataset/errors.h) for a fraction outside (0, 1).
Split make_split(const std::vector<Take>& takes, const SplitOptions& options);

// make_split over the study's takes, stored with Study::add_split; returns it with its id.
Split write_split(Study& study, const SplitOptions& options);

}  // namespace pairlab
