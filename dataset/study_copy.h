// `pairlab copy SRC DST`: a study from a file to a server or back (or file to file, server to
// server), row for row with the same ids, times and bytes, so the copy is the same study.
//
// One snapshot: SRC is read in one read transaction, and DST is compared row for row with that
// snapshot before it counts as done, so a study in use copies as it was at one moment.
//
// A new file DST is built beside it under a temporary name (with SRC's permissions) and moved
// to its name only when whole: an interrupted copy leaves nothing at DST's name, and running
// it again starts afresh (the next copy removes what a killed one left beside DST).
// A server DST, or a file DST that already holds this study, is filled in place and resumable:
// rows already in DST are kept (append-only tables) or brought up to date (takes, runs, the
// plan, settings), frames go over one take per transaction, and DST is marked incomplete
// (setting kUnfinishedCopy, which `pairlab check` reports) until the last row is over.
// A DST that holds another study is refused.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dataset/study_location.h"

namespace pairlab {

// The setting that marks a study as an unfinished copy; its value is the source.
inline constexpr const char* kUnfinishedCopy = "pairlab-copy/incomplete";

struct StudyCopyReport {
  long long rows_copied = 0;  // new or brought up to date in DST
  long long rows_kept = 0;    // already in DST from an earlier run
  int takes = 0;
  long long rows_compared = 0;  // DST's rows, equal to SRC's in the snapshot copied
};

// Copies SRC into DST (created when it does not exist). `progress` gets each table's name.
StudyCopyReport copy_study(const StudyLocation& source, const StudyLocation& destination,
                           const std::function<void(const std::string&)>& progress = {});

// Every row of every table of the study, one line each in primary-key order, values spelled
// exactly (doubles to 17 digits, blobs in hex): two studies are the same when these are equal.
std::vector<std::string> study_rows(const StudyLocation& location);

// The tables copy_study copies, in the order it copies them (every referenced row first), and
// those it leaves out, each with the reason. Together they are every table of a new study on
// either engine (StudyCopy.EveryTableOfANewStudyIsCopiedOrLeftOutForAReason), so a table a
// migration adds cannot be forgotten by the copy.
std::vector<std::string> copied_tables();
struct TableLeftOut {
  const char* name;
  const char* reason;
};
const std::vector<TableLeftOut>& tables_left_out();

}  // namespace pairlab
