// pairlab import/export --format ntu|eaf|bvh as a user runs them.
#include <gtest/gtest.h>

#include <fstream>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"
#include "tests/formats/ntu_generator.h"

namespace pairlab {
namespace {

using testing::run_pairlab;
using testing::ScratchDir;

TEST(FormatsCommand, NtuFolderImportsOnlyTheActionsAskedForAndExportsToEveryFormat) {
  ScratchDir dir("pairlab-cli-formats");
  std::filesystem::create_directories(dir.path() / "ntu" / "nested");
  testing::NtuScene crowded;
  crowded.third_from = 5;
  testing::write_ntu_file(dir.path() / "ntu" / "S001C001P008R001A058.skeleton", crowded);
  testing::write_ntu_file(dir.path() / "ntu" / "nested" / "S001C002P008R001A059.skeleton", {});
  testing::write_ntu_file(dir.path() / "ntu" / "S001C001P008R001A001.skeleton", {});
  const std::string study = dir / "ntu.pairlab";
  auto run =
      run_pairlab("import " + study + " " + (dir / "ntu") + " --format ntu --action A058,A059");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(
      run.output.find("imported 2 takes, 80 frames from 2 NTU files (2 participants created)"),
      std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("1 files of other actions left out"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("a third body dropped in 35 frames of 1 takes"), std::string::npos)
      << run.output;

  for (const char* format : {"ntu", "bvh", "c3d", "hdf5", "eaf", "csv"}) {
    run = run_pairlab("export " + study + " " + (dir / (std::string("out-") + format)) +
                      " --format " + format);
    ASSERT_EQ(run.exit_code, 0) << format << ": " << run.output;
  }
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out-ntu" / "S001C001P008R001A058.skeleton"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out-bvh" / "S001C001P008R001A058_A.bvh"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out-c3d" / "S001C001P008R001A058.c3d"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out-eaf" / "S001C002P008R001A059.eaf"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out-hdf5" / "pairlab.h5"));
  // An export never writes into a folder that has files.
  run = run_pairlab("export " + study + " " + (dir / "out-bvh") + " --format bvh");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("already exists and is not empty"), std::string::npos) << run.output;
}

TEST(FormatsCommand, TruncatedNtuFileIsOneLocatedLineAndLeavesNoStudy) {
  ScratchDir dir("pairlab-cli-formats-bad");
  const auto file = dir.path() / "S001C001P001R001A058.skeleton";
  testing::write_ntu_file(file, {});
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  const std::string study = dir / "new.pairlab";
  const auto run = run_pairlab("import " + study + " " + file.string() + " --format ntu");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.output.rfind("pairlab: S001C001P001R001A058.skeleton:", 0), 0u) << run.output;
  EXPECT_FALSE(std::filesystem::exists(study));
}

TEST(FormatsCommand, ElanFileForAnUnknownTakeIsRefusedAndStoresNothing) {
  ScratchDir dir("pairlab-cli-formats-eaf");
  std::filesystem::create_directories(dir.path() / "ntu");
  testing::write_ntu_file(dir.path() / "ntu" / "S001C001P001R001A058.skeleton", {});
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("import " + study + " " + (dir / "ntu") + " --format ntu").exit_code, 0);
  std::ofstream(dir.path() / "other.eaf")
      << "<?xml version=\"1.0\"?>\n<ANNOTATION_DOCUMENT AUTHOR=\"ann\">\n<HEADER>\n"
         "<MEDIA_DESCRIPTOR MEDIA_URL=\"file:///x/S009C001P001R001A058.mp4\"/>\n</HEADER>\n"
         "</ANNOTATION_DOCUMENT>\n";
  const auto run = run_pairlab("import " + study + " " + (dir / "other.eaf") + " --format eaf");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("pairlab: other.eaf:4: no take in the study matches the linked media"),
            std::string::npos)
      << run.output;
  EXPECT_TRUE(Study::open(study).annotators().empty());
}

}  // namespace
}  // namespace pairlab
