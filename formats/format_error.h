// A refusal of an interchange file, naming the file and the line (1-based; 0 when about the
// whole file). A StudyError, so callers that report study errors report these too.
#pragma once

#include <string>

#include "dataset/study.h"

namespace pairlab::formats {

class FormatError : public StudyError {
 public:
  FormatError(std::string file, int line, const std::string& message)
      : StudyError(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message),
        file_(std::move(file)),
        line_(line) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

}  // namespace pairlab::formats
