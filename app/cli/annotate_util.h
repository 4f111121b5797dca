// Helpers shared by `pairlab annotate` and `pairlab clean`: naming a take on the command line.
#pragma once

#include <string>

#include "dataset/study.h"

namespace pairlab::cli {

// A take by its key, or by its numeric id when no take has that key; the error names both.
Take find_take_arg(const Study& study, const std::string& take);

}  // namespace pairlab::cli
