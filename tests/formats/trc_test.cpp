// OpenSim TRC export (formats/trc.cpp), read back by splitting its tab-separated lines as
// OpenSim's TRCFileAdapter does: five header lines, a blank line, then one row per frame.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "formats/interchange.h"
#include "tests/dataset/fixtures.h"

namespace pairlab::formats {
namespace {

using pairlab::testing::TempDir;

std::vector<std::vector<std::string>> trc_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (std::size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1)
      fields.push_back(line.substr(start, tab - start));
    fields.push_back(line.substr(start));
    rows.push_back(fields);
  }
  return rows;
}

struct Trc : ::testing::Test {
  TempDir dir;
  Study study = Study::create(dir / "a.study", StudyInfo{});
  void SetUp() override {
    const auto [a, b] = pairlab::testing::add_two_participants(study);
    auto frames = pairlab::testing::sample_frames(10);
    frames[3].a.state[11] = JointState::NotTracked;  // A's right hand lost for a frame
    for (auto& f : frames) f.b = Pose(25);           // B never in view
    Take take = pairlab::testing::sample_take("T1", a, b);
    take.fps = 30.0;
    study.add_take(take, frames);
  }
  InterchangeResult export_as(const std::string& units) {
    ExportRequest request;
    request.format = "trc";
    request.folder = dir / ("trc-" + units);
    if (!units.empty()) request.options = {{"units", units}};
    return export_from(study, request);
  }
};

TEST_F(Trc, EveryJointIsAMarkerOfOneFilePerPersonInMillimetresByDefault) {
  const auto result = export_as("");
  EXPECT_EQ(result.summary,
            "exported 1 TRC files (mm) of 1 takes, 10 frames to " + (dir / "trc-").string());
  EXPECT_EQ(result.details, " (1 persons never tracked: no file)");
  EXPECT_FALSE(std::filesystem::exists(dir / "trc-" / "T1_B.trc"));
  const auto rows = trc_rows(dir / "trc-" / "T1_A.trc");
  ASSERT_EQ(rows.size(), 6u + 10u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"PathFileType", "4", "(X/Y/Z)", "T1_A.trc"}));
  EXPECT_EQ(rows[1][4], "Units");
  EXPECT_EQ(rows[2],
            (std::vector<std::string>{"30.00", "30.00", "10", "25", "mm", "30.00", "1", "10"}));
  EXPECT_EQ(rows[3][0], "Frame#");
  EXPECT_EQ(rows[3][2], "SpineBase");
  EXPECT_EQ(rows[3][2 + 3 * 11], "HandRight");
  ASSERT_EQ(rows[4].size(), 2u + 3u * 25u);
  EXPECT_EQ(rows[4][2], "X1");
  EXPECT_EQ(rows[4].back(), "Z25");
  EXPECT_EQ(rows[5], std::vector<std::string>{""});
  const Frame first = study.frames(study.takes().front().id).front();
  const auto& row = rows[6];
  ASSERT_EQ(row.size(), 2u + 3u * 25u);
  EXPECT_EQ(row[0], "1");
  EXPECT_EQ(row[1], "0.000000");
  EXPECT_NEAR(std::stod(row[2 + 3 * 11 + 1]), first.a.position(1, 11) * 1000.0, 1e-3);
  // The lost hand is a gap OpenSim reads as a missing marker, not a zero.
  const auto& lost = rows[6 + 3];
  EXPECT_EQ(lost[2 + 3 * 11], "");
  EXPECT_EQ(lost[2 + 3 * 11 + 2], "");
  EXPECT_NE(lost[2 + 3 * 10], "");
}

TEST_F(Trc, MetresAreTheSamePositionsAThousandTimesSmaller) {
  export_as("mm");
  export_as("m");
  const auto mm = trc_rows(dir / "trc-mm" / "T1_A.trc");
  const auto m = trc_rows(dir / "trc-m" / "T1_A.trc");
  EXPECT_EQ(m[2][4], "m");
  for (std::size_t field = 2; field < mm[8].size(); ++field) {
    EXPECT_NEAR(std::stod(m[8][field]) * 1000.0, std::stod(mm[8][field]), 1e-3) << field;
  }
}

}  // namespace
}  // namespace pairlab::formats
