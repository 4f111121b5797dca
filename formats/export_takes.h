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
std::map<Id, std::string> participant_codes(const Study& study);
// A file name for the take: its key with anything but letters, digits, '-', '_' and '.'
// replaced by '_'.
std::string file_stem(const Take& take);
// The same rule for any name (a split's): usable as a file or HDF5 group name.
std::string safe_name(const std::string& name);

}  // namespace pairlab::formats
