// Small helpers the sub-commands share: opening the study named on the command line, and
// printing aligned text tables.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "dataset/study.h"

namespace pairlab::cli {

// Opens an existing study; the error names the file. Commands that only read pass ReadOnly:
// they then work on read-only media and never wait for, or get in the way of, a writer.
Study open_study(const std::string& path, StudyAccess access = StudyAccess::ReadWrite);

// A plain text table: the first row is the header; columns are padded to their widest cell.
class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header);
  void add(std::vector<std::string> row);
  void print(std::ostream& out) const;

 private:
  std::vector<std::vector<std::string>> rows_;
};

std::string format_fixed(double value, int decimals);

}  // namespace pairlab::cli
