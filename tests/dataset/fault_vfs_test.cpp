// Faults below SQLite through the fault VFS: a full disk or failing writes in the middle of a
// take keep every frame committed before them, leave an intact file, and the study records
// again once the fault is gone.
#include "tests/fault_vfs/fault_vfs.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "dataset/study_integrity.h"
#include "fixtures.h"

namespace pairlab {
namespace {

using testing::TempDir;

// Installs the VFS for this process and makes sure no fault outlives its test.
class FaultVfs : public ::testing::Test {
 protected:
  void SetUp() override {
    fault_vfs::install();
    ASSERT_STREQ(sqlite3_vfs_find(nullptr)->zName, fault_vfs::kName);
  }
  void TearDown() override { fault_vfs::disarm(); }

  // A study with one take in `recording` and `frames` frames committed.
  Id begin_take_with_frames(Study& study, int frames) {
    const auto [a, b] = testing::add_two_participants(study);
    Take take = testing::sample_take("P01-P02-RL-high-r1-t1", a, b);
    take.status = TakeStatus::Recording;
    const Id id = study.begin_take(take);
    study.append_frames(id, testing::sample_frames(frames));
    return id;
  }

  TempDir dir;
};

void expect_contiguous(const Study& study, Id take, int count) {
  const auto frames = study.frames(take);
  ASSERT_EQ(static_cast<int>(frames.size()), count);
  for (int i = 0; i < count; ++i) ASSERT_EQ(frames[static_cast<std::size_t>(i)].index, i);
}

TEST_F(FaultVfs, AFullDiskMidTakeKeepsTheFramesBeforeItAndTheNextTakeRecords) {
  Study study = Study::create(dir / "s.pairlab", {});
  const Id take = begin_take_with_frames(study, 10);

  fault_vfs::arm({fault_vfs::Fault::Full, 0, {}});
  try {
    study.append_frames(take, testing::sample_frames(5, 25, 10));
    FAIL() << "frames were written to a full disk";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("database or disk is full"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find((dir / "s.pairlab").string()), std::string::npos)
        << e.what();
  }
  EXPECT_GT(fault_vfs::writes_refused(), 0);
  EXPECT_EQ(study.frame_count(take), 10);
  EXPECT_TRUE(study_integrity_problems(dir / "s.pairlab").empty());

  fault_vfs::disarm();  // space returns
  study.append_frames(take, testing::sample_frames(5, 25, 10));
  study.set_take_status(take, TakeStatus::Interrupted);
  const Study reader = Study::open(dir / "s.pairlab");
  expect_contiguous(reader, take, 15);
  EXPECT_EQ(reader.take(take).status, TakeStatus::Interrupted);
  EXPECT_TRUE(study_integrity_problems(dir / "s.pairlab").empty());
}

TEST_F(FaultVfs, TheDiskFillsAfterSomeWritesAndEveryFrameAcknowledgedBeforeIsThere) {
  Study study = Study::create(dir / "s.pairlab", {});
  const Id take = begin_take_with_frames(study, 1);
  const long long before = fault_vfs::writes_passed();
  study.append_frames(take, testing::sample_frames(1, 25, 1));
  const long long per_frame = fault_vfs::writes_passed() - before;
  ASSERT_GT(per_frame, 0);

  // Room for a few more single-frame commits, then the disk is full.
  fault_vfs::arm({fault_vfs::Fault::Full, per_frame * 4 + per_frame / 2, {}});
  int acknowledged = 2;
  for (int f = 2; f < 100; ++f) {
    try {
      study.append_frames(take, testing::sample_frames(1, 25, f));
      ++acknowledged;
    } catch (const StudyError&) {
      break;
    }
  }
  EXPECT_GT(acknowledged, 2);
  EXPECT_LT(acknowledged, 100);
  fault_vfs::disarm();
  expect_contiguous(Study::open(dir / "s.pairlab"), take, acknowledged);
  EXPECT_TRUE(study_integrity_problems(dir / "s.pairlab").empty());
}

TEST_F(FaultVfs, FailingWritesLeaveAnIntactStudyThatOpensAgain) {
  const auto path = dir / "s.pairlab";
  Id take = 0;
  {
    Study study = Study::create(path, {});
    take = begin_take_with_frames(study, 8);
    fault_vfs::arm({fault_vfs::Fault::IoError, 0, {}});
    EXPECT_THROW(study.append_frames(take, testing::sample_frames(4, 25, 8)), StudyError);
    EXPECT_THROW(study.set_take_status(take, TakeStatus::Interrupted), StudyError);
  }
  fault_vfs::disarm();
  EXPECT_TRUE(study_integrity_problems(path).empty());
  Study study = Study::open(path);
  expect_contiguous(study, take, 8);
  study.append_frames(take, testing::sample_frames(4, 25, 8));
  expect_contiguous(study, take, 12);
}

TEST_F(FaultVfs, TheDiskIsFullExactlyWhileTheSwitchFileExists) {
  const auto path = dir / "s.pairlab";
  const auto full = dir / "disk-full";
  Study study = Study::create(path, {});
  const Id take = begin_take_with_frames(study, 3);
  fault_vfs::arm({fault_vfs::Fault::Full, 0, full});
  study.append_frames(take, testing::sample_frames(1, 25, 3));
  { std::ofstream(full).put('x'); }
  EXPECT_THROW(study.append_frames(take, testing::sample_frames(1, 25, 4)), StudyError);
  std::filesystem::remove(full);
  study.append_frames(take, testing::sample_frames(1, 25, 4));
  expect_contiguous(study, take, 5);
}

TEST(FaultVfsPlan, ReadsThePlansTheEnvironmentMayGive) {
  EXPECT_EQ(fault_vfs::parse_plan("full-after:12").after_writes, 12);
  EXPECT_EQ(fault_vfs::parse_plan("ioerr-after:0").fault, fault_vfs::Fault::IoError);
  EXPECT_EQ(fault_vfs::parse_plan("full-while:/tmp/x").while_exists, "/tmp/x");
  for (const char* bad : {"", "full", "full-after:", "full-after:-1", "full-after:3x",
                          "empty-after:3", "full-when:/tmp/x"}) {
    try {
      fault_vfs::parse_plan(bad);
      ADD_FAILURE() << "'" << bad << "' was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace pairlab
