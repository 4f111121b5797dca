// A tracker file is checked before anything of it is used: a file that is not one, of another
// format version, cut short or damaged is refused with its path and what is wrong.
#include "tracker/tracker_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "dataset/errors.h"
#include "tests/support/temp_folder.h"
#include "tracker/depth_tracker.h"

namespace pairlab::tracker {
namespace {

using test_support::bytes_of;
namespace fs = std::filesystem;

class TrackerFileTest : public ::testing::Test {
 protected:
  // A real forest of one tree: a root split and two leaves with a vote each.
  static Forest small_forest() {
    Forest forest;
    Tree tree;
    tree.nodes.resize(3);
    tree.nodes[0].split = {0.1f, 0.0f, 0.0f, 0.0f, 0.05f};
    tree.nodes[0].left = 1;
    tree.nodes[0].right = 2;
    tree.nodes[1].left = -1;
    tree.nodes[2].left = -2;
    tree.leaf_first = {0, 1, 2};
    tree.votes = {{3, 0.8f, {0, 0.1f, 0.05f}}, {7, 0.5f, {0.02f, 0, 0.03f}}};
    forest.trees.push_back(tree);
    return forest;
  }
  fs::path good() {
    const fs::path path = dir_ / "good.tracker";
    write_tracker_file(path, small_forest(), "seed=1 test");
    return path;
  }
  fs::path with(const std::string& name, const std::string& bytes) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  // The message of the refusal of `path`, which must name the file.
  std::string refusal(const fs::path& path) {
    try {
      DepthTracker::load(path);
    } catch (const RefusedInput& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path.string()), std::string::npos) << what;
      return what;
    }
    ADD_FAILURE() << path << " was loaded";
    return {};
  }

  test_support::TempFolder folder_{"tracker-file"};
  const std::filesystem::path& dir_ = folder_.path();
};

TEST_F(TrackerFileTest, AGoodFileLoadsAndDescribesItselfByItsHash) {
  const fs::path path = good();
  const DepthTracker tracker = DepthTracker::load(path);
  const std::string hash = sha256_hex(bytes_of(path));
  EXPECT_EQ(tracker.description(), "PairLab tracker 1 (sha256 " + hash.substr(0, 8) + ")");
  const TrackerFile file = read_tracker_file(path);
  EXPECT_EQ(file.trained, "seed=1 test");
  ASSERT_EQ(file.forest.trees.size(), 1u);
  EXPECT_EQ(file.forest.trees[0].votes.size(), 2u);
}

TEST_F(TrackerFileTest, AMissingFileIsRefusedNamingIt) {
  EXPECT_NE(refusal(dir_ / "none.tracker").find("No such file"), std::string::npos);
}

TEST_F(TrackerFileTest, SomethingElseIsRefusedAsNotATrackerFile) {
  const std::string what = refusal(with("notes.tracker", "take,frame\n1,2\n"));
  EXPECT_NE(what.find("not a PairLab tracker file"), std::string::npos) << what;
}

TEST_F(TrackerFileTest, AnotherFormatVersionIsRefusedSayingWhichOne) {
  std::string bytes = bytes_of(good());
  bytes.replace(0, 17, "PAIRLAB-TRACKER 9");
  const std::string what = refusal(with("future.tracker", bytes));
  EXPECT_NE(what.find("format 9"), std::string::npos) << what;
}

TEST_F(TrackerFileTest, AFileCutShortIsRefusedAsCutShort) {
  const std::string bytes = bytes_of(good());
  const std::string what = refusal(with("cut.tracker", bytes.substr(0, bytes.size() - 10)));
  EXPECT_NE(what.find("cut short"), std::string::npos) << what;
}

TEST_F(TrackerFileTest, AChangedByteIsRefusedAsDamaged) {
  std::string bytes = bytes_of(good());
  bytes[bytes.size() - 3] = static_cast<char>(bytes[bytes.size() - 3] ^ 0x40);
  const std::string what = refusal(with("damaged.tracker", bytes));
  EXPECT_NE(what.find("damaged"), std::string::npos) << what;
}

TEST_F(TrackerFileTest, AForestPointingOutsideItselfIsRefusedEvenWithAGoodHash) {
  Forest forest = small_forest();
  forest.trees[0].nodes[0].right = 7;
  const fs::path path = dir_ / "bad-tree.tracker";
  write_tracker_file(path, forest, "seed=1 test");
  const std::string what = refusal(path);
  EXPECT_NE(what.find("node 0 points outside the tree"), std::string::npos) << what;
}

}  // namespace
}  // namespace pairlab::tracker
