// `pairlab split --show NAME`: the takes of one split, by key with their side, so that two
// studies of the same takes (a depth-only session beside its truth) are checked with diff; a
// split that is not there is named, and the study is not touched.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"
#include "tests/support/simulated_study.h"

namespace pairlab {
namespace {

using testing::file_bytes;
using testing::run_pairlab;
using testing::ScratchDir;

TEST(SplitCommand, ShowListsEveryTakeOfTheSplitByKeyWithItsSide) {
  ScratchDir dir("pairlab-cli-split-show");
  const std::string path = dir / "s.pairlab";
  Split stored;
  {
    Study study = Study::create(path, StudyInfo{});
    test_support::add_simulated_takes(study, 12, 3);
    stored = *study.find_split("main");
  }
  const auto r = run_pairlab("split " + path + " --show main");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream out(r.output);
  std::vector<std::string> keys;
  int train = 0, test = 0;
  std::string side, key;
  while (out >> side >> key) {
    keys.push_back(key);
    train += side == "train";
    test += side == "test";
  }
  EXPECT_EQ(train, static_cast<int>(stored.train.size())) << r.output;
  EXPECT_EQ(test, static_cast<int>(stored.test.size())) << r.output;
  EXPECT_EQ(keys.size(), 12u) << r.output;
  EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end())) << r.output;
  // The test takes listed are the stored ones.
  Study study = Study::open(path);
  for (const Id id : stored.test)
    EXPECT_NE(r.output.find("test " + study.take(id).key + "\n"), std::string::npos) << r.output;
}

TEST(SplitCommand, ShowingASplitThatIsNotThereNamesItAndChangesNothing) {
  ScratchDir dir("pairlab-cli-split-show-missing");
  const std::string path = dir / "s.pairlab";
  {
    Study study = Study::create(path, StudyInfo{});
    test_support::add_simulated_takes(study, 5, 4);
  }
  const std::string before = file_bytes(path);
  const auto r = run_pairlab("split " + path + " --show other");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("no split named 'other'"), std::string::npos) << r.output;
  EXPECT_EQ(file_bytes(path), before);
}

}  // namespace
}  // namespace pairlab
