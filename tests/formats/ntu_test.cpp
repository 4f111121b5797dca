// NTU RGB+D import and export through a real study file.
#include "formats/ntu.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "dataset/layout.h"
#include "formats/format_error.h"
#include "formats/ntu_file.h"
#include "tests/dataset/fixtures.h"
#include "tests/formats/ntu_generator.h"

namespace pairlab::formats {
namespace {

using pairlab::testing::NtuScene;
using pairlab::testing::TempDir;

std::vector<std::string> lines_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_lines(const std::filesystem::path& path, const std::vector<std::string>& lines) {
  std::ofstream out(path);
  for (const auto& line : lines) out << line << '\n';
}

float centre_x(const Pose& pose) {
  float sum = 0;
  int n = 0;
  for (int j = 0; j < pose.joint_count(); ++j) {
    if (pose.known(j)) sum += pose.position(0, j), ++n;
  }
  return sum / static_cast<float>(n);
}

struct NtuImport : ::testing::Test {
  TempDir dir;
  std::filesystem::path input = dir / "ntu";
  Study study = Study::create(dir / "s.study", StudyInfo{});
  void SetUp() override { std::filesystem::create_directories(input); }
  std::filesystem::path sample(const std::string& name, const NtuScene& scene = {}) {
    const auto path = input / (name + ".skeleton");
    pairlab::testing::write_ntu_file(path, scene);
    return path;
  }
};

TEST_F(NtuImport, SampleNameBecomesTakeKeyMetadataAndPseudonymousParticipants) {
  sample("S001C002P008R001A058");
  const NtuImportReport report = import_ntu(study, input);
  ASSERT_EQ(report.takes, 1);
  const Take take = study.take(report.take_ids[0]);
  EXPECT_EQ(take.key, "S001C002P008R001A058");
  EXPECT_EQ(take.layout, "kinect_v2");
  EXPECT_EQ(take.source, TakeSource::Import);
  EXPECT_NE(take.source_detail.find("setup 1, camera 2, performer 8, replication 1, action A058"),
            std::string::npos)
      << take.source_detail;
  EXPECT_EQ(study.participant(take.participant_a).code, "NTU-P008");
  EXPECT_EQ(study.participant(take.participant_b).code, "NTU-P008-partner");
  EXPECT_EQ(report.participants_created, 2);
  EXPECT_EQ(study.frame_count(take.id), NtuScene{}.frames);
}

TEST_F(NtuImport, PersonOnTheSensorsLeftIsAInEveryFrameWhateverTheBodyOrder) {
  NtuScene scene;
  scene.right_first = true;  // the file lists B's body first
  sample("S001C001P001R001A058", scene);
  const auto frames = study.frames(import_ntu(study, input).take_ids[0]);
  ASSERT_EQ(static_cast<int>(frames.size()), scene.frames);
  for (const Frame& f : frames) {
    ASSERT_GT(centre_x(f.a), 0.0f) << "frame " << f.index;
    ASSERT_LT(centre_x(f.b), 0.0f) << "frame " << f.index;
  }
  // Positions and tracking states arrive as written (7 significant digits in the file).
  const auto expected = pairlab::testing::ntu_joint(0.45f, 3.0f, 2, 7);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(frames[2].a.position(c, 7), expected[c], 1e-6f);
  EXPECT_EQ(frames[0].a.state[11], JointState::NotTracked);
  EXPECT_EQ(frames[1].a.state[11], JointState::Tracked);
  EXPECT_EQ(frames[2].a.state[3], JointState::Inferred);
  EXPECT_DOUBLE_EQ(frames[3].time_s, 3.0 / 30.0);
}

TEST_F(NtuImport, ThirdBodyIsDroppedAndCounted) {
  NtuScene scene;
  scene.third_from = 10;
  sample("S001C001P001R001A059", scene);
  const NtuImportReport report = import_ntu(study, input);
  EXPECT_EQ(report.frames_with_extra_bodies, scene.frames - 10);
  EXPECT_EQ(report.takes_with_extra_bodies, 1);
  for (const Frame& f : study.frames(report.take_ids[0])) {
    ASSERT_NEAR(centre_x(f.a), 0.45f, 0.1f) << "frame " << f.index;
    ASSERT_NEAR(centre_x(f.b), -0.45f, 0.1f) << "frame " << f.index;
  }
}

TEST_F(NtuImport, FramesWithoutBodiesStayAsFramesWithBothPersonsAbsent) {
  NtuScene scene;
  scene.empty_from = 5;
  scene.empty_to = 8;
  sample("S001C001P001R001A058", scene);
  const NtuImportReport report = import_ntu(study, input);
  EXPECT_EQ(report.frames_without_bodies, 3);
  const auto frames = study.frames(report.take_ids[0]);
  ASSERT_EQ(static_cast<int>(frames.size()), scene.frames);
  EXPECT_TRUE(frames[6].a.absent() && frames[6].b.absent());
  // Who is who survives the gap.
  EXPECT_GT(centre_x(frames[9].a), 0.0f);
}

TEST_F(NtuImport, FileWithoutAnySkeletonIsSkippedWithACount) {
  NtuScene empty;
  empty.empty_from = 0;
  empty.empty_to = empty.frames;
  sample("S001C001P001R001A058", empty);
  sample("S001C001P001R002A058");
  const NtuImportReport report = import_ntu(study, input);
  EXPECT_EQ(report.files_without_bodies, 1);
  EXPECT_EQ(report.takes, 1);
  EXPECT_EQ(study.takes().size(), 1u);
}

TEST_F(NtuImport, TruncatedFileIsRefusedWithFileAndLineAndNothingIsWritten) {
  sample("S001C001P001R001A058");  // a good file first: it must not stay behind
  const auto bad = sample("S001C001P001R002A058");
  auto lines = lines_of(bad);
  lines.resize(lines.size() - 30);
  write_lines(bad, lines);
  try {
    import_ntu(study, input);
    FAIL() << "a truncated file was accepted";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.file(), "S001C001P001R002A058.skeleton");
    EXPECT_EQ(e.line(), static_cast<int>(lines.size()));
    EXPECT_NE(std::string(e.what()).find("ends early"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(study.takes().empty());
  EXPECT_TRUE(study.participants().empty());
}

TEST_F(NtuImport, BadNumberIsRefusedNamingItsLine) {
  const auto bad = sample("S001C001P001R001A058");
  auto lines = lines_of(bad);
  lines[6] = "0.1x " + lines[6].substr(lines[6].find(' ') + 1);  // line 7: a joint of body 1
  write_lines(bad, lines);
  try {
    import_ntu(study, input);
    FAIL() << "a bad number was accepted";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_NE(std::string(e.what()).find("'0.1x' is not a number"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(study.takes().empty());
}

// The class of issue 27 for NTU: every misspelt number and every value no sensor gives is
// refused naming its line, and nothing is stored.
TEST_F(NtuImport, EveryImpossibleOrMisspeltValueIsRefusedNamingItsLine) {
  struct Case {
    int line;  // 1-based
    std::size_t field;
    std::string value;
    std::string why;
  };
  const std::vector<Case> cases = {
      {7, 0, "3.4e38", "x: 3.4e+38 m is not within 20 m of the sensor"},
      {7, 1, "540", "y: 540 m is not within 20 m"},
      {7, 2, "0x1", "is hexadecimal"},
      {7, 0, "nan", "'nan' is not a number"},
      {7, 0, "1e39", "too large or too small for a 32-bit float"},
      {7, 0, "+0.1", "has a '+'"},
      {7, 5, "1e400", "too large or too small a number"},
      {7, 11, "3", "is not a tracking state"},
      {7, 11, "02", "is not a tracking state"},
      {1, 0, "0x28", "is hexadecimal"},
      {2, 0, "01", "leading zero"},
      {3, 0, "-1", "is not a body id"},
      {4, 0, "2.5e1", "is not a whole number"},
  };
  const auto file = sample("S001C001P001R001A058");
  const auto good = lines_of(file);
  for (const Case& c : cases) {
    auto lines = good;
    std::istringstream in(lines[static_cast<std::size_t>(c.line - 1)]);
    std::vector<std::string> fields;
    for (std::string f; in >> f;) fields.push_back(f);
    fields[c.field] = c.value;
    std::string line;
    for (const auto& f : fields) line += (line.empty() ? "" : " ") + f;
    lines[static_cast<std::size_t>(c.line - 1)] = line;
    write_lines(file, lines);
    try {
      import_ntu(study, input);
      ADD_FAILURE() << c.value << " was accepted";
    } catch (const FormatError& e) {
      EXPECT_EQ(e.line(), c.line) << c.value << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.why), std::string::npos)
          << c.value << ": " << e.what();
    }
  }
  EXPECT_TRUE(study.takes().empty());
  write_lines(file, good);
  NtuImportOptions options;
  options.fps = 1e30;
  try {
    import_ntu(study, input, options);
    ADD_FAILURE() << "a frame rate of 1e30 was accepted";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("not a sensor's frame rate"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(study.takes().empty());
}

TEST_F(NtuImport, WrongJointCountAndTrailingTextAreRefused) {
  const auto bad = sample("S001C001P001R001A058");
  auto lines = lines_of(bad);
  lines[3] = "20";
  write_lines(bad, lines);
  EXPECT_THROW(import_ntu(study, input), FormatError);
  pairlab::testing::write_ntu_file(bad, {});
  lines = lines_of(bad);
  lines.push_back("2");
  write_lines(bad, lines);
  try {
    import_ntu(study, input);
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_EQ(e.line(), static_cast<int>(lines.size()));
  }
}

TEST_F(NtuImport, DamagedFilesCanBeSkippedWithACountAndTheirMessage) {
  sample("S001C001P001R001A058");
  const auto bad = sample("S001C001P001R002A058");
  auto lines = lines_of(bad);
  lines.resize(100);
  write_lines(bad, lines);
  NtuImportOptions options;
  options.skip_damaged = true;
  const NtuImportReport report = import_ntu(study, input, options);
  EXPECT_EQ(report.takes, 1);
  EXPECT_EQ(report.files_damaged, 1);
  ASSERT_EQ(report.damaged.size(), 1u);
  EXPECT_NE(report.damaged[0].find("S001C001P001R002A058.skeleton:100"), std::string::npos);
}

TEST_F(NtuImport, OnlyTheActionsAskedForAreImported) {
  sample("S001C001P001R001A058");
  sample("S001C001P001R001A001");
  sample("S002C001P003R001A059");
  NtuImportOptions options;
  options.actions = {*parse_ntu_action("A058"), *parse_ntu_action("59")};
  const NtuImportReport report = import_ntu(study, input, options);
  EXPECT_EQ(report.takes, 2);
  EXPECT_EQ(report.files_filtered, 1);
  EXPECT_FALSE(study.find_take("S001C001P001R001A001"));
  EXPECT_FALSE(parse_ntu_action("A05x"));
}

TEST_F(NtuImport, TakeKeyTheStudyHasIsRefusedNamingTheFile) {
  sample("S001C001P001R001A058");
  import_ntu(study, input);
  try {
    import_ntu(study, input);
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_EQ(e.file(), "S001C001P001R001A058.skeleton");
  }
  EXPECT_EQ(study.takes().size(), 1u);
}

// Found while making the fuzzer's seed corpus: a long file name that is not a sample name made
// a participant code longer than a code may be, refused without naming the file.
TEST_F(NtuImport, ALongNonSampleFileNameGivesCodesThatFitAndTheFileAsKey) {
  sample("three_bodies_2_frames recorded at the lab");
  const NtuImportReport report = import_ntu(study, input);
  ASSERT_EQ(report.takes, 1);
  const Take take = study.take(report.take_ids[0]);
  EXPECT_EQ(take.key, "three_bodies_2_frames recorded at the lab");
  EXPECT_EQ(study.participant(take.participant_a).code, "NTU-three_bodies_2_frame");
  EXPECT_EQ(study.participant(take.participant_b).code, "NTU-three_bodies_2_frame-partner");
}

void expect_same_takes(const Study& from, const Study& to) {
  const auto takes = from.takes();
  ASSERT_EQ(to.takes().size(), takes.size());
  for (const Take& t : takes) {
    const auto back = to.find_take(t.key);
    ASSERT_TRUE(back) << t.key;
    EXPECT_EQ(to.participant(back->participant_a).code, from.participant(t.participant_a).code);
    EXPECT_EQ(to.participant(back->participant_b).code, from.participant(t.participant_b).code);
    EXPECT_EQ(back->fps, t.fps);
    EXPECT_EQ(back->hands, t.hands);
    EXPECT_EQ(back->height, t.height);
    EXPECT_EQ(back->source, t.source);
    EXPECT_EQ(back->source_detail, t.source_detail);
    const auto a = from.frames(t.id), b = to.frames(back->id);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].index, b[i].index);
      ASSERT_NEAR(a[i].time_s, b[i].time_s, 1e-9);
      ASSERT_EQ(a[i].a.state, b[i].a.state) << "frame " << i;
      ASSERT_EQ(a[i].b.state, b[i].b.state) << "frame " << i;
      for (int j = 0; j < 25; ++j) {
        if (a[i].a.known(j)) {
          ASSERT_LT((a[i].a.position.col(j) - b[i].a.position.col(j)).norm(), 1e-6f);
        }
        if (a[i].b.known(j)) {
          ASSERT_LT((a[i].b.position.col(j) - b[i].b.position.col(j)).norm(), 1e-6f);
        }
      }
    }
  }
}

TEST(NtuRoundTrip, ExportThenImportGivesTheSameTakesAndFrames) {
  TempDir dir;
  Study study = Study::create(dir / "a.study", StudyInfo{});
  const auto [a, b] = pairlab::testing::add_two_participants(study);
  auto frames = pairlab::testing::sample_frames(30);
  for (int f = 10; f < 14; ++f) frames[f].b = Pose(25);  // B out of view for a while
  study.add_take(pairlab::testing::sample_take("T1 odd/key", a, b), frames);
  // A take where A stands on the sensor's right: the manifest keeps who is who.
  auto swapped = pairlab::testing::sample_frames(12);
  for (auto& f : swapped) std::swap(f.a, f.b);
  Take second = pairlab::testing::sample_take("T2", b, a);
  second.hands.reset();
  study.add_take(second, swapped);

  const NtuExportReport out = export_ntu(study, dir / "ntu");
  EXPECT_EQ(out.takes, 2);
  EXPECT_EQ(out.frames, 42);
  EXPECT_TRUE(std::filesystem::exists(dir / "ntu" / "T1_odd_key.skeleton"));
  Study back = Study::create(dir / "b.study", StudyInfo{});
  const NtuImportReport in = import_ntu(back, dir / "ntu");
  EXPECT_EQ(in.takes, 2);
  expect_same_takes(study, back);
  // Privacy: the export names participant codes and nothing else about them.
  const std::string manifest = pairlab::testing::file_bytes(dir / "ntu" / kNtuManifest);
  EXPECT_EQ(manifest.find("1.62"), std::string::npos);
}

TEST(NtuRoundTrip, NtuSamplesReadBackAfterExportWithoutTheManifest) {
  TempDir dir;
  std::filesystem::create_directories(dir / "in");
  pairlab::testing::write_ntu_file(dir / "in" / "S003C001P002R002A060.skeleton", NtuScene{});
  Study first = Study::create(dir / "a.study", StudyInfo{});
  import_ntu(first, dir / "in");
  export_ntu(first, dir / "out");
  std::filesystem::remove(dir / "out" / kNtuManifest);  // as a plain NTU reader sees it
  Study second = Study::create(dir / "b.study", StudyInfo{});
  import_ntu(second, dir / "out");
  expect_same_takes(first, second);
}

TEST(NtuExport, ExistingFolderWithFilesIsRefusedAndLeftAlone) {
  TempDir dir;
  Study study = Study::create(dir / "a.study", StudyInfo{});
  const auto [a, b] = pairlab::testing::add_two_participants(study);
  study.add_take(pairlab::testing::sample_take("T1", a, b), pairlab::testing::sample_frames(3));
  std::filesystem::create_directories(dir / "out");
  std::ofstream(dir / "out" / "keep.txt") << "mine";
  EXPECT_THROW(export_ntu(study, dir / "out"), StudyError);
  EXPECT_EQ(pairlab::testing::file_bytes(dir / "out" / "keep.txt"), "mine");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 4);  // a.study, its -wal and -shm, out: no partial folder left
}

TEST(NtuExport, OtherLayoutsAreRefusedBeforeAnythingIsWritten) {
  TempDir dir;
  Study study = Study::create(dir / "a.study", StudyInfo{});
  const auto [a, b] = pairlab::testing::add_two_participants(study);
  Take take = pairlab::testing::sample_take("N", a, b);
  take.layout = "nite2";
  study.add_take(take, pairlab::testing::sample_frames(3, 15));
  EXPECT_THROW(export_ntu(study, dir / "out"), StudyError);
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
}  // namespace pairlab::formats
