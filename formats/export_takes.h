// Which takes an export writes, and the participant codes it may name: the takes asked for, or
// every complete, non-generated take; codes only, never notes or other participant fields.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dataset/study.h"

namespace pairlab::formats {

std::vector<Take> takes_to_export(const Study& study, const std::optional<std::vector<Id>>& ids);

// The takes an export writes when none are named, and the ones that rule leaves out, so the
// summary can say so: interrupted takes (with `include_interrupted` they are written too, in
// id order among the complete ones) and takes still being recorded. Named takes are written
// as named and nothing is counted.
struct ExportChoice {
  std::optional<std::vector<Id>> takes;  // for the writers: empty means every complete take
  int interrupted_left_out = 0;
  int interrupted_included = 0;
  int recording_left_out = 0;
};
ExportChoice choose_export_takes(const Study& study, const std::optional<std::vector<Id>>& ids,
                                 bool include_interrupted);
// "; 3 interrupted takes left out; 1 take still being recorded left out", or empty.
std::string left_out_text(const ExportChoice& choice);
std::map<Id, std::string> participant_codes(const Study& study);
// A file name for the take: its key with anything but letters, digits, '-', '_' and '.'
// replaced by '_'.
std::string file_stem(const Take& take);
// The same rule for any name (a split's): usable as a file or HDF5 group name.
std::string safe_name(const std::string& name);

}  // namespace pairlab::formats
