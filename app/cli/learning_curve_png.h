// The learning curve of a cross-validation as a PNG, drawn with OpenCV (no Qt): RMSE and hand
// error at contact against the number of training takes (log scale), one line per method and
// augmentation setting, the 95% interval as bars.
#pragma once

#include <string>
#include <vector>

#include "trainer/crossval.h"

namespace pairlab::cli {

// Throws std::runtime_error naming the file when it cannot be written.
void write_learning_curve_png(const std::vector<trainer::CrossvalSummary>& summary,
                              const std::string& path, const std::string& title);

}  // namespace pairlab::cli
