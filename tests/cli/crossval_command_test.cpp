// `pairlab crossval` as a researcher runs it: a table on stdout, CSV for scripts and a
// learning-curve PNG, all from the command line; a wrong size or method is a usage error.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"
#include "tests/support/simulated_study.h"
#include "trainer/method.h"
#include "trainer/method_type.h"

namespace pairlab {
namespace {

using test_support::run_pairlab;

// A study of `takes` simulated takes in `dir`.
std::string simulated_study(const testing::ScratchDir& dir, int takes) {
  const std::string path = dir / "study.pairlab";
  Study study = Study::create(path, StudyInfo{});
  test_support::add_simulated_takes(study, takes, 5);
  return path;
}

TEST(CrossvalCommand, WritesTheTableTheCsvAndTheLearningCurvePng) {
  testing::ScratchDir dir("pairlab-crossval");
  const std::string path = simulated_study(dir, 16);
  const std::string csv = dir / "cv.csv", png = dir / "cv.png";
  const auto r = run_pairlab("crossval " + path +
                             " --folds 2 --train-sizes 2,all --methods no-residual,vogt --augment "
                             "both --epochs 1 --hidden 8 --labels simulator --csv " +
                             csv + " --plot " + png);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("RMSE cm [95%]"), std::string::npos) << r.output;
  const std::string table = testing::file_bytes(csv);
  EXPECT_NE(table.find("no-residual,off,all,mean"), std::string::npos) << table;
  EXPECT_NE(table.find("vogt,off,2,1,2,"), std::string::npos) << table;
  const std::string image = testing::file_bytes(png);
  ASSERT_GT(image.size(), 1000u);
  EXPECT_EQ(image.substr(1, 3), "PNG");
  // The legend (its longest entry, "no-residual, augmented") is whole: the image's last columns are
  // blank.
  const cv::Mat plot = cv::imread(png, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(plot.empty());
  double darkest = 255;
  cv::minMaxLoc(plot.colRange(plot.cols - 8, plot.cols), &darkest);
  EXPECT_EQ(darkest, 255) << "something is drawn at the right edge: the legend is cut";

  // The same table again from the stored runs, after the fact and without training.
  const std::string stored_csv = dir / "stored.csv";
  const auto again = run_pairlab("crossval " + path + " --folds 2 --stored --csv " + stored_csv);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(testing::file_bytes(stored_csv), table);
  const auto none = run_pairlab("crossval " + path + " --folds 3 --stored");
  EXPECT_EQ(none.exit_code, 1) << none.output;
  EXPECT_NE(none.output.find("keeps no cross-validation with 3 folds and seed 1 (it keeps 2 folds "
                             "seed 1)"),
            std::string::npos)
      << none.output;

  EXPECT_EQ(run_pairlab("crossval " + path + " --train-sizes 0").exit_code, 2);
  EXPECT_EQ(run_pairlab("crossval " + path + " --methods nope").exit_code, 2);
  const auto too_many = run_pairlab("crossval " + path + " --folds 9 --labels simulator");
  EXPECT_EQ(too_many.exit_code, 1) << too_many.output;
  EXPECT_NE(too_many.output.find("participants"), std::string::npos) << too_many.output;
}

// No --methods: the methods the method table compares by default, not a list of the command's.
TEST(CrossvalCommand, WithoutMethodsItComparesTheMethodTablesDefaultOnes) {
  testing::ScratchDir dir("pairlab-crossval-methods");
  const std::string path = simulated_study(dir, 8);
  const std::string csv = dir / "cv.csv";
  const auto r = run_pairlab("crossval " + path +
                             " --folds 2 --train-sizes all --augment off --epochs 1 --hidden 8 "
                             "--labels simulator --csv " +
                             csv);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string table = testing::file_bytes(csv);
  std::vector<std::string> expected;
  for (trainer::Method m : trainer::all_methods()) {
    const bool trained =
        table.find("\n" + trainer::method_code(m) + ",off,all,mean") != std::string::npos;
    EXPECT_EQ(trained, m.type().compared_by_default()) << trainer::method_code(m) << "\n" << table;
    if (trained) expected.push_back(trainer::method_code(m));
  }
  EXPECT_GE(expected.size(), 2u) << table;
  const auto help = run_pairlab("crossval --help");
  // The help names the same methods as the default.
  const auto at = help.output.find("(default: ");
  ASSERT_NE(at, std::string::npos) << help.output;
  const std::string named = help.output.substr(at, help.output.find(')', at) - at);
  for (const std::string& code : expected) EXPECT_NE(named.find(code), std::string::npos) << named;
}

}  // namespace
}  // namespace pairlab
