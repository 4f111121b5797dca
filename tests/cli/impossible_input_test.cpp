// What a hostile tester fed `pairlab import` and `pairlab check` (issue 27), through the real
// program: values no sensor gives are refused naming file, line and field, and found by check
// when they are stored already; readers read regular files only, without waiting on a FIFO or
// reading /dev/zero for ever; a NUL byte cannot cut an error message short.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstring>
#include <fstream>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"
#include "tests/formats/ntu_generator.h"

namespace pairlab {
namespace {

namespace fs = std::filesystem;
using testing::file_bytes;
using testing::lines;
using testing::run_pairlab;
using testing::ScratchDir;

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Replaces the value of the first `attribute="..."` in `text`.
std::string with_first_value(std::string text, const std::string& attribute,
                             const std::string& value) {
  const std::string start = attribute + "=\"";
  const auto at = text.find(start);
  EXPECT_NE(at, std::string::npos) << attribute;
  const auto end = text.find('"', at + start.size());
  return text.replace(at + start.size(), end - at - start.size(), value);
}

// A run bounded by `timeout`: a reader that waits on a FIFO is a failure, not a hung suite.
testing::Run run_bounded(const std::string& arguments) {
  const std::string command =
      "timeout -s KILL 60 " + testing::pairlab_program().string() + " " + arguments + " 2>&1";
  testing::Run run;
  FILE* pipe = ::popen(command.c_str(), "r");
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
    run.output.append(buffer, n);
  }
  const int status = ::pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

class ImpossibleInput : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(run_pairlab("simulate " + study + " --takes 2 --seed 4 --direct").exit_code, 0);
    ASSERT_EQ(run_pairlab("export " + study + " " + csv).exit_code, 0);
    ASSERT_EQ(run_pairlab("export " + study + " " + eaf + " --format eaf").exit_code, 0);
  }
  ScratchDir dir{"pairlab-impossible"};
  std::string study = dir / "s.pairlab";
  std::string csv = dir / "csv";
  std::string eaf = dir / "eaf";
};

TEST_F(ImpossibleInput, ElanTimesOutsideTheTakeOrNotDecimalAreRefusedAndStoreNothing) {
  Study before = Study::open(study, StudyAccess::ReadOnly);
  const Take take = before.takes().front();
  const auto versions = before.annotation_history(take.id).size();
  const fs::path document = fs::path(eaf) / (take.key + ".eaf");
  const std::string good = file_bytes(document);
  for (const std::string value : {"-1800", "1e300", "-9223372036854775808", "900000", "0x708"}) {
    write_file(document, with_first_value(good, "TIME_VALUE", value));
    const auto run = run_pairlab("import " + study + " " + document.string() + " --format eaf");
    EXPECT_EQ(run.exit_code, 1) << value << ": " << run.output;
    EXPECT_EQ(lines(run.output), 1) << value << ": " << run.output;
    EXPECT_EQ(run.output.rfind("pairlab: " + take.key + ".eaf:", 0), 0u) << run.output;
    EXPECT_NE(run.output.find("TIME_VALUE"), std::string::npos) << run.output;
  }
  Study after = Study::open(study, StudyAccess::ReadOnly);
  EXPECT_EQ(after.annotation_history(take.id).size(), versions);
}

TEST_F(ImpossibleInput, CsvRatesTimesAndCoordinatesNoSensorGivesAreRefusedNamingLineAndColumn) {
  const std::string takes = file_bytes(fs::path(csv) / "takes.csv");
  const std::string frames = file_bytes(fs::path(csv) / "frames.csv");
  // Field by header name on a given line of a CSV text.
  const auto edited = [](const std::string& text, int line, const std::string& column,
                         const std::string& value) {
    std::vector<std::string> rows;
    std::istringstream in(text);
    for (std::string row; std::getline(in, row);) rows.push_back(row);
    const auto split = [](const std::string& row) {
      std::vector<std::string> fields;
      std::istringstream cells(row);
      for (std::string f; std::getline(cells, f, ',');) fields.push_back(f);
      if (!row.empty() && row.back() == ',') fields.push_back("");
      return fields;
    };
    const auto header = split(rows[0]);
    const auto at =
        static_cast<std::size_t>(std::find(header.begin(), header.end(), column) - header.begin());
    auto fields = split(rows[static_cast<std::size_t>(line - 1)]);
    fields[at] = value;
    std::string row;
    for (std::size_t i = 0; i < fields.size(); ++i) row += (i ? "," : "") + fields[i];
    rows[static_cast<std::size_t>(line - 1)] = row;
    std::string out;
    for (const auto& r : rows) out += r + "\n";
    return out;
  };
  struct Case {
    std::string file, column, value, expected;
  };
  const std::vector<Case> cases = {
      {"takes.csv", "fps", "1e-300", "takes.csv line 2, column fps: 1e-300 frames per second"},
      {"takes.csv", "fps", "1e30", "takes.csv line 2, column fps: 1e+30 frames per second"},
      {"frames.csv", "time_s", "1e308", "frames.csv line 2, column time_s: time 1e+308 s"},
      {"frames.csv", "SpineBase_x", "3.4e38",
       "frames.csv line 2, column SpineBase_x: 3.4e+38 m is not within 20 m"},
  };
  int n = 0;
  for (const Case& c : cases) {
    write_file(fs::path(csv) / "takes.csv", takes);
    write_file(fs::path(csv) / "frames.csv", frames);
    write_file(fs::path(csv) / c.file,
               edited(c.file == "takes.csv" ? takes : frames, 2, c.column, c.value));
    const std::string target = dir / ("new" + std::to_string(n++) + ".pairlab");
    const auto run = run_pairlab("import " + target + " " + csv);
    EXPECT_EQ(run.exit_code, 1) << c.value << ": " << run.output;
    EXPECT_EQ(lines(run.output), 1) << run.output;
    EXPECT_NE(run.output.find("pairlab: " + c.expected), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(target)) << "a refused import left " << target;
  }
  // Time going backwards: frame 1 (lines 4 and 5, A and B) after frame 2.
  write_file(fs::path(csv) / "takes.csv", takes);
  write_file(fs::path(csv) / "frames.csv",
             edited(edited(frames, 4, "time_s", "3"), 5, "time_s", "3"));
  const auto run = run_pairlab("import " + (dir / "backwards.pairlab") + " " + csv);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("frames.csv line 6, column time_s: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("goes back from the frame before's 3 s"), std::string::npos)
      << run.output;
}

TEST_F(ImpossibleInput, AFifoADeviceOrAFolderInACsvFolderIsRefusedAtOnceByName) {
  const fs::path folder = csv;
  fs::remove(folder / "frames.csv");
  ASSERT_EQ(::mkfifo((folder / "frames.csv").c_str(), 0644), 0);
  auto run = run_bounded("import " + (dir / "a.pairlab") + " " + csv);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("pairlab: frames.csv: not a regular file but a FIFO"),
            std::string::npos)
      << run.output;

  fs::remove(folder / "frames.csv");
  fs::create_symlink("/dev/zero", folder / "frames.csv");
  run = run_bounded("import " + (dir / "b.pairlab") + " " + csv);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("frames.csv: not a regular file but a character device"),
            std::string::npos)
      << run.output;

  fs::remove(folder / "takes.csv");
  fs::create_directory(folder / "takes.csv");
  run = run_bounded("import " + (dir / "c.pairlab") + " " + csv);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("takes.csv: not a regular file but a folder"), std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("empty"), std::string::npos) << run.output;
}

TEST_F(ImpossibleInput, ANulByteInAnNtuFileIsShownEscapedAndTheMessageGoesOn) {
  const fs::path file = dir.path() / "S001C001P001R001A058.skeleton";
  static const char text[] = "1\n1\n72057594037927937 0 0 0 0 0 0 0 0 2\n2\0x5 more\n";
  write_file(file, std::string(text, sizeof text - 1));
  const auto run =
      run_bounded("import " + (dir / "n.pairlab") + " " + file.string() + " --format ntu");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("S001C001P001R001A058.skeleton:4: expected a joint count, found "
                            "'2\\x00x5 more'"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find('\0'), std::string::npos);
}

// A flipped bit in a stored coordinate (0.54 m becomes 1.85e38 m, the float's top exponent
// bit) leaves SQLite's check content; PairLab's own check names the frame.
TEST_F(ImpossibleInput, CheckFindsAStoredCoordinateABitFlipMadeImpossible) {
  ASSERT_EQ(run_pairlab("check " + study).exit_code, 0);
  std::string bytes = file_bytes(study);
  Study s = Study::open(study, StudyAccess::ReadOnly);
  const Take take = s.takes().front();
  const Frame first = s.frames(take.id).front();
  ASSERT_TRUE(first.a.known(0));
  const float x = first.a.position(0, 0);
  // The blob's header (version 1, 25 joints, both present, 0) and A's first coordinate.
  std::string pattern = "\x01\x19\x03";
  pattern.push_back('\0');
  pattern.append(reinterpret_cast<const char*>(&x), sizeof x);
  const auto at = bytes.find(pattern);
  ASSERT_NE(at, std::string::npos) << "the first frame's blob is not in the file";
  bytes[at + 7] = static_cast<char>(bytes[at + 7] ^ 0x40);
  write_file(study, bytes);
  const auto run = run_pairlab("check " + study);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(
      run.output.find("frame 0 of take " + std::to_string(take.id) + ": person A, SpineBase_x "),
      std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("m is not within 20 m of the sensor"), std::string::npos) << run.output;
}

// A value too large for BVH's fixed-point numbers was written as 32 bytes of whatever the
// stack held; now the export refuses it, naming the take, and leaves nothing.
TEST_F(ImpossibleInput, ABvhExportOfAValueBeyondItsNumbersIsRefusedNotWrittenAsGarbage) {
  {
    Study s = Study::open(study);
    Take t = s.takes().front();
    t.key = "far";
    std::vector<Frame> frames = s.frames(t.id);
    for (auto& f : frames) f.a.position(0, 0) = 1e25f;  // what an unchecked store could hold
    s.add_take(t, frames);
  }
  const std::string out = dir / "bvh";
  const auto run = run_pairlab("export " + study + " " + out + " --format bvh --take far");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("take 'far', person A: the value "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("cannot be written as a BVH number"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace pairlab
