// Naming a take on the command line (annotate, clean, generate).
#pragma once

#include <string>

#include "dataset/study.h"

namespace pairlab::cli {

// A take by its key, or by its id (a whole number by PairLab's number rule) when no take has
// that key; the error names the text and, when it looks like an id, why it is none.
Take find_take_arg(const Study& study, const std::string& take);

}  // namespace pairlab::cli
