// A session a lab with a depth sensor and no NiTE2 records: the virtual Kinect with its bodies
// switched off and the clothed body model, PairLab's own tracker finding both persons in the
// depth, the recorder storing the takes and, as a session does, each take's depth.
#include <gtest/gtest.h>

#include "capture/pairlab_tracker.h"
#include "capture/retrack.h"
#include "capture/simulate_study.h"
#include "joint_distance.h"
#include "session_fixture.h"

namespace pairlab::capture {
namespace {

TEST(DepthOnlySession, TakesRecordedFromDepthAloneCompleteWithTwoBodiesAndKeepTheirDepth) {
  testing::StudyFixture fx(2);
  SimulateOptions options;
  options.study = fx.path.string();
  options.virtual_options = "bodies=off&body=clothed";
  options.tracker_file = default_tracker_file();
  const SimulateReport report = simulate_study(options);
  ASSERT_EQ(report.takes, 2u);

  const Study study = Study::open(fx.path);
  for (Id id : fx.cells) {
    const auto takes = study.takes_of_cell(id);
    ASSERT_EQ(takes.size(), 1u) << id;
    EXPECT_EQ(takes[0].status, TakeStatus::Complete) << takes[0].key;
    EXPECT_NE(takes[0].source_detail.find("PairLab"), std::string::npos) << takes[0].source_detail;
    const std::vector<Frame> frames = study.frames(takes[0].id);
    ASSERT_GT(frames.size(), 60u) << takes[0].key;
    int both = 0;
    for (const Frame& f : frames) both += !f.a.absent() && !f.b.absent();
    // Nothing but the tracker saw them: every frame of the take has both persons.
    EXPECT_EQ(both, static_cast<int>(frames.size())) << takes[0].key;
    EXPECT_EQ(takes[0].oni_path, "study-depth/" + takes[0].key + ".oni");
    EXPECT_TRUE(std::filesystem::is_regular_file(take_depth_file(fx.path, takes[0])))
        << takes[0].key;
  }
  // Its depth tracked again gives the joints it was recorded with.
  const Take take = study.takes_of_cell(fx.cells[0])[0];
  const RetrackResult retracked = retrack_take(fx.path, take.id, {});
  int joints = 0;
  const double error = testing::mean_joint_distance(study.frames(take.id, retracked.version),
                                                    study.frames(take.id, 1), joints);
  EXPECT_GT(joints, 0);
  EXPECT_LE(error, 0.01) << take.key << ": mean joint distance " << error << " m";
}

TEST(DepthOnlySession, NoOniKeepsNoDepthAndMakesNoFolder) {
  testing::StudyFixture fx(1);
  SimulateOptions options;
  options.study = fx.path.string();
  options.virtual_options = "bodies=off";
  options.tracker_file = default_tracker_file();
  options.keep_depth = false;
  ASSERT_EQ(simulate_study(options).takes, 1u);
  const auto takes = Study::open(fx.path).takes_of_cell(fx.cells[0]);
  ASSERT_EQ(takes.size(), 1u);
  EXPECT_TRUE(takes[0].oni_path.empty());
  EXPECT_FALSE(std::filesystem::exists(fx.dir / "study-depth"));
}

TEST(DepthOnlySession, PairLabsTrackerWithoutTheVirtualKinectIsRefusedAndNothingRecorded) {
  testing::StudyFixture fx(2);
  SimulateOptions options;
  options.study = fx.path.string();
  options.direct = true;  // in process: no depth is rendered for a tracker to see
  options.tracker_file = default_tracker_file();
  try {
    simulate_study(options);
    ADD_FAILURE() << "simulated --direct with PairLab's tracker";
  } catch (const SimulateRefused& e) {
    EXPECT_NE(std::string(e.what()).find("--direct renders none"), std::string::npos) << e.what();
  }
  const Study study = Study::open(fx.path);
  for (Id id : fx.cells) EXPECT_TRUE(study.takes_of_cell(id).empty()) << id;
}

}  // namespace
}  // namespace pairlab::capture
