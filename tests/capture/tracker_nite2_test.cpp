// Nite2Tracker against the stand-in library (tests/capture/nite2_standin): loading, joint
// mapping and error paths. The real NiTE2 is not available here.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "capture/nite2_tracker.h"

namespace pairlab::capture {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// A private copy of the stand-in per test, so each starts from the script's first frame.
class StandinDir {
 public:
  explicit StandinDir(bool with_data) {
    std::random_device random;
    dir_ = fs::temp_directory_path() / ("pairlab-nite2-" + std::to_string(random()));
    fs::create_directories(dir_);
    fs::copy_file(PAIRLAB_NITE2_STANDIN, library());
    if (with_data) {
      fs::create_directories(dir_ / "NiTE2");
      std::ofstream(dir_ / "NiTE2" / "s.dat") << "stand-in";
    }
  }
  ~StandinDir() { fs::remove_all(dir_); }
  fs::path library() const { return dir_ / "libNiTE2.so"; }

  // Reads a counter the stand-in exports for tests, from the copy the tracker loaded.
  int counter(const char* name) const {
    void* handle = dlopen(library().c_str(), RTLD_NOW | RTLD_NOLOAD);
    if (handle == nullptr) return -1;
    auto fn = reinterpret_cast<int (*)()>(dlsym(handle, name));
    const int value = fn ? fn() : -1;
    dlclose(handle);
    return value;
  }

 private:
  fs::path dir_;
};

Nite2Options options_for(const StandinDir& dir) {
  Nite2Options options;
  options.library_paths = {dir.library()};
  return options;
}

TEST(TrackerNite2, MissingLibraryErrorNamesEverySearchedPath) {
  Nite2Options options;
  options.library_paths = {"/nonexistent/a/libNiTE2.so", "/nonexistent/b/libNiTE2.so"};
  try {
    Nite2Tracker tracker(options);
    FAIL() << "expected TrackerError";
  } catch (const TrackerError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("/nonexistent/a/libNiTE2.so"), std::string::npos) << message;
    EXPECT_NE(message.find("/nonexistent/b/libNiTE2.so"), std::string::npos) << message;
    EXPECT_NE(message.find("PAIRLAB_NITE2_LIBRARY"), std::string::npos) << message;
  }
}

TEST(TrackerNite2, DefaultSearchIncludesTheEnvironmentOverride) {
  setenv("PAIRLAB_NITE2_LIBRARY", "/opt/nite/libNiTE2.so", 1);
  const auto paths = nite2_search_paths();
  unsetenv("PAIRLAB_NITE2_LIBRARY");
  ASSERT_FALSE(paths.empty());
  EXPECT_EQ(paths.front(), fs::path("/opt/nite/libNiTE2.so"));
  EXPECT_EQ(paths.back(), fs::path("libNiTE2.so"));
}

TEST(TrackerNite2, LibraryThatIsNotNite2IsRefusedNamingTheSymbol) {
  Nite2Options options;
  options.library_paths = {"libm.so.6"};
  try {
    Nite2Tracker tracker(options);
    FAIL() << "expected TrackerError";
  } catch (const TrackerError& e) {
    EXPECT_NE(std::string(e.what()).find("niteInitialize"), std::string::npos) << e.what();
  }
}

TEST(TrackerNite2, MissingDataFilesGiveNitesStatusAndAHint) {
  StandinDir dir(/*with_data=*/false);
  try {
    Nite2Tracker tracker(options_for(dir));
    FAIL() << "expected TrackerError";
  } catch (const TrackerError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("niteInitializeUserTracker"), std::string::npos) << message;
    EXPECT_NE(message.find("NITE_STATUS_ERROR"), std::string::npos) << message;
    EXPECT_NE(message.find("NiTE2/"), std::string::npos) << message;
  }
  EXPECT_EQ(dir.counter("pairlab_standin_initialised"), -1);  // shut down and unloaded
}

TEST(TrackerNite2, JointsMapToTheNite2LayoutInMetresWithStates) {
  StandinDir dir(/*with_data=*/true);
  Nite2Tracker tracker(options_for(dir));
  EXPECT_EQ(tracker.layout().name, "nite2");
  EXPECT_NE(tracker.description().find("NiTE2 2.2.0.99"), std::string::npos);

  // Frame 0: new users (tracking requested), 1: calibrating, 2: tracked.
  for (int f = 0; f < 2; ++f) {
    auto frame = tracker.next_frame(1000ms);
    ASSERT_TRUE(frame);
    EXPECT_TRUE(frame->bodies.empty()) << "frame " << f;
  }
  auto frame = tracker.next_frame(1000ms);
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->sequence, 2);
  EXPECT_EQ(frame->device_time_us, 2 * 33333);
  EXPECT_GT(frame->host_time_us, 0);
  ASSERT_EQ(frame->bodies.size(), 2u);
  const TrackedBody& one = frame->bodies[0];
  EXPECT_EQ(one.id, 1);
  ASSERT_EQ(one.pose.joint_count(), 15);
  const int torso = nite2_layout().index_of("Torso");
  // x flipped into PairLab's camera space (+x to the sensor's left), mm -> m.
  EXPECT_NEAR(one.pose.position(0, torso), -(-400.0f + 10.0f * torso) * 0.001f, 1e-6);
  EXPECT_NEAR(one.pose.position(1, torso), (1000.0f - 50.0f * torso) * 0.001f, 1e-6);
  EXPECT_NEAR(one.pose.position(2, torso), 2.5f, 1e-6);
  EXPECT_EQ(one.pose.state[torso], JointState::Tracked);
  EXPECT_EQ(one.pose.state[nite2_layout().index_of("RightHand")], JointState::Inferred);
  EXPECT_EQ(one.pose.state[nite2_layout().index_of("LeftFoot")], JointState::NotTracked);
  EXPECT_EQ(dir.counter("pairlab_standin_outstanding_frames"), 0);
}

TEST(TrackerNite2, LostUserDisappearsAndNewUserIsTracked) {
  StandinDir dir(/*with_data=*/true);
  Nite2Tracker tracker(options_for(dir));
  std::vector<std::vector<int>> ids;
  while (true) {
    try {
      auto frame = tracker.next_frame(1000ms);
      ASSERT_TRUE(frame);
      std::vector<int> seen;
      for (const auto& body : frame->bodies) seen.push_back(body.id);
      ids.push_back(seen);
    } catch (const TrackerError&) {
      break;
    }
  }
  ASSERT_EQ(ids.size(), 90u);
  EXPECT_EQ(ids[39], (std::vector<int>{1, 2}));
  EXPECT_EQ(ids[40], std::vector<int>{1});  // reported lost: no longer a body
  EXPECT_EQ(ids[56], std::vector<int>{1});  // 3 is new at 55, calibrating at 56
  EXPECT_EQ(ids[57], (std::vector<int>{1, 3}));
}

TEST(TrackerNite2, EndOfStreamIsAnErrorNamingTheCall) {
  StandinDir dir(/*with_data=*/true);
  Nite2Tracker tracker(options_for(dir));
  for (int f = 0; f < 90; ++f) ASSERT_TRUE(tracker.next_frame(1000ms));
  try {
    tracker.next_frame(1000ms);
    FAIL() << "expected TrackerError";
  } catch (const TrackerError& e) {
    EXPECT_NE(std::string(e.what()).find("niteReadUserTrackerFrame"), std::string::npos);
  }
  EXPECT_FALSE(tracker.next_frame(20ms));  // and then nothing is signalled any more
}

TEST(TrackerNite2, OnlyOneTrackerAtATime) {
  StandinDir dir(/*with_data=*/true);
  Nite2Tracker first(options_for(dir));
  EXPECT_THROW(Nite2Tracker second(options_for(dir)), TrackerError);
}

TEST(TrackerNite2, ConfidenceThresholdsAreTheDocumentedOnes) {
  Nite2Options options;
  EXPECT_EQ(nite2_joint_state(0.0f, options), JointState::NotTracked);
  EXPECT_EQ(nite2_joint_state(0.099f, options), JointState::NotTracked);
  EXPECT_EQ(nite2_joint_state(0.1f, options), JointState::Inferred);
  EXPECT_EQ(nite2_joint_state(0.499f, options), JointState::Inferred);
  EXPECT_EQ(nite2_joint_state(0.5f, options), JointState::Tracked);
  EXPECT_EQ(nite2_joint_state(1.0f, options), JointState::Tracked);
  EXPECT_EQ(nite2_joint_state(std::nanf(""), options), JointState::NotTracked);
}

}  // namespace
}  // namespace pairlab::capture
