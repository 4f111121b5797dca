// `pairlab copy SRC DST`: a study from a file to a server or back (or file to file, server to
// server), row for row with the same ids, times and bytes, so the copy is the same study.
//
// Resumable: rows already in DST are kept (append-only tables) or brought up to date (takes,
// runs, the plan, settings), and frames go over one take per transaction, so a copy that was
// interrupted is finished by running it again. A DST that holds another study is refused.
// DST is marked incomplete (setting "pairlab-copy/incomplete") until the last row is over.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dataset/study_location.h"

namespace pairlab {

struct StudyCopyReport {
  long long rows_copied = 0;  // new or brought up to date in DST
  long long rows_kept = 0;    // already in DST from an earlier run
  int takes = 0;
};

// Copies SRC into DST (created when it does not exist). `progress` gets each table's name.
StudyCopyReport copy_study(const StudyLocation& source, const StudyLocation& destination,
                           const std::function<void(const std::string&)>& progress = {});

// Every row of every table of the study, one line each in primary-key order, values spelled
// exactly (doubles to 17 digits, blobs in hex): two studies are the same when these are equal.
std::vector<std::string> study_rows(const StudyLocation& location);

}  // namespace pairlab
