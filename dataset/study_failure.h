// A StudyError with the kind of the failure it reports (dataset/errors.h): a full disk, a lost
// server. Code that catches StudyError still catches it; kind_of() tells whose failure it was.
#pragma once

#include <string>

#include "dataset/errors.h"
#include "dataset/study.h"

namespace pairlab {

class StudyFailure : public StudyError, public Kinded {
 public:
  StudyFailure(ErrorKind kind, const std::string& what) : StudyError(what), Kinded(kind) {}
};

// Throws StudyFailure when `kind` is not RefusedInput, else a plain StudyError.
[[noreturn]] inline void throw_study_error(ErrorKind kind, const std::string& what) {
  if (kind == ErrorKind::RefusedInput) throw StudyError(what);
  throw StudyFailure(kind, what);
}

}  // namespace pairlab
