// The defect of wave 1, as it happened: a process holding a study open (the studio) opened it
// again (a worker), and a command in another process then deleted the WAL under it; what the
// studio saved afterwards was acknowledged and lost. Real processes: a forked child would
// inherit this process's view of SQLite's locks and could not show it.
#include <gtest/gtest.h>

#include "dataset/study.h"
#include "dataset/study_integrity.h"
#include "tests/cli/run_pairlab.h"

namespace pairlab {
namespace {

using testing::run_pairlab;
using testing::ScratchDir;

Participant participant(const std::string& code) {
  Participant p;
  p.code = code;
  p.height_m = 1.7;
  return p;
}

TEST(StudyFileRule, OpeningTheStudyAgainNeverLetsAnotherProcessDropThisOnesWrites) {
  ScratchDir dir("pairlab-one-door");
  const std::string path = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("init " + path).exit_code, 0);
  Study studio = Study::open(path);
  studio.add_participant(participant("P01"));
  for (int i = 0; i < 3; ++i) (void)Study::open(path).participants();  // workers come and go
  // A terminal's command: its connection closes when it ends.
  ASSERT_EQ(
      run_pairlab("participants add " + path + " --code P02 --height 1.8 --handedness L").exit_code,
      0);
  studio.add_participant(participant("P03"));  // acknowledged to the user
  const auto listed = run_pairlab("participants list " + path);
  for (const char* code : {"P01", "P02", "P03"}) {
    EXPECT_NE(listed.output.find(code), std::string::npos)
        << code << " is missing for another process:\n"
        << listed.output;
  }
  EXPECT_TRUE(study_integrity_problems(path).empty());
}

}  // namespace
}  // namespace pairlab
