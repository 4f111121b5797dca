// `pairlab tracker train | evaluate` as a user runs them: the real program, its output and its
// exit code (docs/cli.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "tests/support/pairlab_process.h"
#include "tests/support/temp_folder.h"
#include "tests/tracker/tracker_support.h"

namespace pairlab::tracker {
namespace {

namespace fs = std::filesystem;
using test_support::run_pairlab;

class TrackerCommand : public ::testing::Test {
 protected:
  test_support::TempFolder folder_{"tracker-cmd"};
  const std::filesystem::path& dir_ = folder_.path();
};

TEST_F(TrackerCommand, TrainRefusesToOverwriteAFileAndLeavesItAlone) {
  const fs::path out = dir_ / "mine.tracker";
  std::ofstream(out) << "my notes\n";
  const auto run = run_pairlab("tracker train " + out.string() + " --images 1");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find(out.string() + " exists"), std::string::npos) << run.output;
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "my notes");
}

TEST_F(TrackerCommand, EvaluateRefusesABadTrackerFileNamingIt) {
  const fs::path bad = dir_ / "bad.tracker";
  std::ofstream(bad) << "PAIRLAB-TRACKER 1\nlayout nite2\n";
  const auto run = run_pairlab("tracker evaluate --takes 1 --tracker " + bad.string());
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_EQ(run.output,
            "pairlab: tracker file " + bad.string() + ": line 2: expected \"layout kinect_v2\"\n");
}

TEST_F(TrackerCommand, EvaluatePrintsItsOneLineAgainstTheTruth) {
  const auto run =
      run_pairlab("tracker evaluate --takes 1 --tracker " + testing::built_tracker_file().string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::regex line(
      "mean joint error [0-9.]+ cm, hands at contact [0-9.]+ cm, persons assigned [0-9.]+ %, "
      "[0-9]+ fps\n");
  std::smatch m;
  EXPECT_TRUE(std::regex_search(run.output, m, line)) << run.output;
}

TEST_F(TrackerCommand, AnUnknownBodyModelIsAUsageError) {
  const auto run = run_pairlab("tracker evaluate --body-model marble");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("marble"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace pairlab::tracker
