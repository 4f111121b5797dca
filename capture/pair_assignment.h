// The pair assignment lives below capture/ (dataset/pair_assignment.h) so the NTU import links
// no sensor code; capture's callers keep their names for it here.
#pragma once

#include "dataset/pair_assignment.h"

namespace pairlab::capture {

using pairlab::PairAssigner;
using pairlab::PairAssignmentOptions;
using pairlab::PairedFrame;
using pairlab::PairReport;

}  // namespace pairlab::capture
