// What the torture tests' stations were told was saved, and the check that the study still
// has every bit of it: one definition for the file's torture test and the server's.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "dataset/study.h"

namespace pairlab::testing {

// PAIRLAB_TORTURE_ROUNDS and the like: a positive whole number, else `fallback`.
inline int torture_setting(const char* name, int fallback) {
  const char* value = std::getenv(name);
  return value ? std::max(1, std::atoi(value)) : fallback;
}

struct SavedAnnotation {
  std::string take;
  std::string annotator;
  int version;
  int contact;
};

// The acknowledgement `pairlab annotate set` prints: "saved take K by A, version V: contact C".
inline std::optional<SavedAnnotation> saved_annotation_in(const std::string& output) {
  static const std::regex line(R"(saved take (\S+) by (\S+), version (\d+): contact (\d+))");
  std::smatch m;
  if (!std::regex_search(output, m, line)) return std::nullopt;
  return SavedAnnotation{m[1], m[2], std::stoi(m[3]), std::stoi(m[4])};
}

// Every acknowledged version is in `study` with the contact it was saved with; each one that is
// not fails the test, named. Returns how many were lost. Each take's history is read once: a
// soak acknowledges thousands of versions.
inline int lost_annotations(const Study& study, const std::vector<std::string>& keys,
                            const std::vector<SavedAnnotation>& saved) {
  std::map<std::string, std::map<std::pair<std::string, int>, std::optional<int>>> stored;
  for (const auto& key : keys) {
    for (const auto& version : study.annotation_history(study.find_take(key)->id)) {
      stored[key][{version.annotator, version.version}] = version.contact_frame;
    }
  }
  int lost = 0;
  for (const auto& a : saved) {
    const auto& versions = stored[a.take];
    const auto found = versions.find({a.annotator, a.version});
    const bool kept = found != versions.end() && found->second == a.contact;
    lost += !kept;
    EXPECT_TRUE(kept) << a.annotator << " was told version " << a.version << " of " << a.take
                      << " (contact " << a.contact << ") was saved; the study does not have it";
  }
  return lost;
}

}  // namespace pairlab::testing
