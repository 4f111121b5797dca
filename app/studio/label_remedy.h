// What to do in the window about the training takes a label policy leaves out: the studio's
// words for the library's reasons (annotate::LeftOut), so the Train page sends the user to the
// Clips page and the Study menu rather than to `pairlab annotate` commands.
#pragma once

#include <QString>
#include <vector>

#include "annotate/training_set.h"

namespace pairlab::studio {

// Empty when nothing left out can be fixed (incomplete, generated or rejected takes).
QString labelRemedy(const std::vector<annotate::SkippedTake>& skipped,
                    const annotate::LabelPolicy& labels);

}  // namespace pairlab::studio
