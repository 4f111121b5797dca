// HDF5 export read back through the HDF5 C API, and by Python's h5py the way docs/formats.md
// tells Python users to read it.
#include "formats/hdf5.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "tests/dataset/fixtures.h"

namespace pairlab::formats {
namespace {

using pairlab::testing::TempDir;

// A study with three takes: T1 and T2 annotated (T1 adjudicated), all three in split "paper".
struct Fixture {
  TempDir dir;
  Study study = Study::create(dir / "a.study", StudyInfo{});
  std::vector<Frame> frames = pairlab::testing::sample_frames(20);
  Id t1 = 0, t2 = 0, t3 = 0;

  Fixture() {
    auto [a, b] = pairlab::testing::add_two_participants(study);
    Participant p = study.participant(a);
    p.note = "lives next to the lab";
    study.update_participant(p);
    frames[4].b = Pose(25);  // B out of view
    frames[5].a.state[11] = JointState::NotTracked;
    Take take = pairlab::testing::sample_take("T1", a, b);
    take.fps = 29.97;
    t1 = study.add_take(take, frames);
    t2 = study.add_take(pairlab::testing::sample_take("T2", b, a),
                        pairlab::testing::sample_frames(12));
    t3 = study.add_take(pairlab::testing::sample_take("T3", a, b),
                        pairlab::testing::sample_frames(5));
    Annotation ana;
    ana.take_id = t1;
    ana.annotator = "ana";
    ana.contact_frame = 9;
    ana.hand_a = Hand::Right;
    ana.hand_b = Hand::Left;
    ana.trim_start = 2;
    ana.trim_end = 17;
    ana.flags = kFlagOcclusion;
    ana.accepted = true;
    ana.adjudicated = true;
    study.add_annotation(ana);
    Annotation ben;  // not adjudicated: T2 gets no annotation in the file
    ben.take_id = t2;
    ben.annotator = "ben";
    ben.contact_frame = 4;
    study.add_annotation(ben);
    Split split;
    split.name = "paper";
    split.seed = 3;
    split.train = {t1, t3};
    split.test = {t2};
    study.add_split(split);
  }
};

struct H5 {
  explicit H5(hid_t id) : id(id) { EXPECT_GE(id, 0); }
  ~H5() {
    if (id < 0) return;
    switch (H5Iget_type(id)) {
      case H5I_FILE:
        H5Fclose(id);
        break;
      case H5I_GROUP:
        H5Gclose(id);
        break;
      case H5I_DATASET:
        H5Dclose(id);
        break;
      case H5I_ATTR:
        H5Aclose(id);
        break;
      case H5I_DATATYPE:
        H5Tclose(id);
        break;
      case H5I_DATASPACE:
        H5Sclose(id);
        break;
      default:
        break;
    }
  }
  operator hid_t() const { return id; }
  hid_t id;
};

std::vector<hsize_t> shape(hid_t set) {
  H5 space(H5Dget_space(set));
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

std::string string_attribute(hid_t object, const char* name) {
  H5 attr(H5Aopen(object, name, H5P_DEFAULT));
  H5 type(H5Aget_type(attr));
  char* text = nullptr;
  EXPECT_GE(H5Aread(attr, type, &text), 0);
  std::string value = text ? text : "";
  H5free_memory(text);
  return value;
}

template <typename T>
T number_attribute(hid_t object, const char* name, hid_t memory_type) {
  H5 attr(H5Aopen(object, name, H5P_DEFAULT));
  T value{};
  EXPECT_GE(H5Aread(attr, memory_type, &value), 0);
  return value;
}

std::vector<std::string> string_dataset(hid_t group, const char* name) {
  H5 set(H5Dopen2(group, name, H5P_DEFAULT));
  H5 type(H5Dget_type(set));
  std::vector<char*> texts(shape(set)[0]);
  if (texts.empty()) return {};
  EXPECT_GE(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()), 0);
  std::vector<std::string> values;
  for (char* t : texts) {
    values.emplace_back(t);
    H5free_memory(t);
  }
  return values;
}

TEST(Hdf5Export, ReadBackGivesBothPersonsInMetresWithStatesTimesAnnotationAndSplits) {
  Fixture fx;
  const auto report = export_hdf5(fx.study, fx.dir / "h5", std::vector<Id>{fx.t1, fx.t2});
  EXPECT_EQ(report.takes, 2);
  EXPECT_EQ(report.frames, 32);
  EXPECT_EQ(report.annotated, 1);
  EXPECT_EQ(report.splits, 1);

  H5 file(H5Fopen((fx.dir / "h5" / kHdf5File).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  EXPECT_EQ(string_attribute(file, "format"), "pairlab-hdf5");
  EXPECT_EQ(number_attribute<int>(file, "format_version", H5T_NATIVE_INT), 1);
  H5 take(H5Gopen2(file, "takes/T1", H5P_DEFAULT));
  EXPECT_EQ(string_attribute(take, "key"), "T1");
  EXPECT_EQ(string_attribute(take, "participant_a"), "P01");
  EXPECT_EQ(string_attribute(take, "participant_b"), "P02");
  EXPECT_EQ(string_attribute(take, "layout"), "kinect_v2");
  EXPECT_EQ(string_attribute(take, "hands"), "RL");
  EXPECT_EQ(string_attribute(take, "height"), "high");
  EXPECT_DOUBLE_EQ(number_attribute<double>(take, "fps", H5T_NATIVE_DOUBLE), 29.97);

  H5 a(H5Dopen2(take, "a", H5P_DEFAULT));
  H5 a_type(H5Dget_type(a));
  EXPECT_EQ(H5Tget_class(a_type), H5T_FLOAT);
  EXPECT_EQ(H5Tget_size(a_type), 4u);  // float32
  ASSERT_EQ(shape(a), (std::vector<hsize_t>{20, 25, 3}));
  for (const char* person : {"a", "b"}) {
    H5 set(H5Dopen2(take, person, H5P_DEFAULT));
    std::vector<float> xyz(20 * 25 * 3);
    ASSERT_GE(H5Dread(set, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, xyz.data()), 0);
    H5 states_set(H5Dopen2(take, (std::string(person) + "_state").c_str(), H5P_DEFAULT));
    ASSERT_EQ(shape(states_set), (std::vector<hsize_t>{20, 25}));
    std::vector<std::uint8_t> states(20 * 25);
    ASSERT_GE(H5Dread(states_set, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, states.data()),
              0);
    for (int f = 0; f < 20; ++f) {
      const Pose& pose = person[0] == 'a' ? fx.frames[f].a : fx.frames[f].b;
      for (int j = 0; j < 25; ++j) {
        const std::size_t at = static_cast<std::size_t>(f * 25 + j);
        ASSERT_EQ(states[at], static_cast<std::uint8_t>(pose.state[j])) << person << f << j;
        for (int c = 0; c < 3; ++c) {
          const float v = xyz[at * 3 + static_cast<std::size_t>(c)];
          if (pose.known(j)) {
            ASSERT_EQ(v, pose.position(c, j)) << person << " frame " << f << " joint " << j;
          } else {
            ASSERT_TRUE(std::isnan(v)) << person << " frame " << f << " joint " << j;
          }
        }
      }
    }
  }
  H5 time(H5Dopen2(take, "time_s", H5P_DEFAULT));
  std::vector<double> times(20);
  ASSERT_GE(H5Dread(time, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, times.data()), 0);
  for (int f = 0; f < 20; ++f) EXPECT_EQ(times[f], fx.frames[f].time_s);

  H5 annotation(H5Gopen2(take, "annotation", H5P_DEFAULT));
  EXPECT_EQ(string_attribute(annotation, "annotator"), "ana");
  EXPECT_EQ(number_attribute<long long>(annotation, "contact_frame", H5T_NATIVE_LLONG), 9);
  EXPECT_EQ(string_attribute(annotation, "hand_a"), "R");
  EXPECT_EQ(string_attribute(annotation, "hand_b"), "L");
  EXPECT_EQ(number_attribute<long long>(annotation, "trim_start", H5T_NATIVE_LLONG), 2);
  EXPECT_EQ(number_attribute<long long>(annotation, "trim_end", H5T_NATIVE_LLONG), 17);
  EXPECT_EQ(number_attribute<long long>(annotation, "accepted", H5T_NATIVE_LLONG), 1);
  EXPECT_EQ(string_attribute(annotation, "flags"), "occlusion");
  // T2's only annotation is not adjudicated: no annotation group.
  EXPECT_LE(H5Lexists(file, "takes/T2/annotation", H5P_DEFAULT), 0);
  // T3 was not exported, so the split lists only T1 and T2.
  EXPECT_LE(H5Lexists(file, "takes/T3", H5P_DEFAULT), 0);
  H5 split(H5Gopen2(file, "splits/paper", H5P_DEFAULT));
  EXPECT_EQ(string_dataset(split, "train"), std::vector<std::string>{"T1"});
  EXPECT_EQ(string_dataset(split, "test"), std::vector<std::string>{"T2"});
  EXPECT_EQ(string_attribute(split, "kind"), "stratified");

  // Participant codes only: the participant's note is nowhere in the file.
  const std::string bytes = pairlab::testing::file_bytes(fx.dir / "h5" / kHdf5File);
  EXPECT_EQ(bytes.find("lives next to the lab"), std::string::npos);
}

TEST(Hdf5Export, ASplitNameThatIsNoGroupNameIsMadeOneAndKeptAsAnAttribute) {
  Fixture fx;
  Split split;
  split.name = "by/participant 2";
  split.train = {fx.t2};
  split.test = {fx.t1, fx.t3};
  fx.study.add_split(split);
  export_hdf5(fx.study, fx.dir / "h5");
  H5 file(H5Fopen((fx.dir / "h5" / kHdf5File).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  H5 group(H5Gopen2(file, "splits/by_participant_2", H5P_DEFAULT));
  EXPECT_EQ(string_attribute(group, "name"), "by/participant 2");
  EXPECT_EQ(string_dataset(group, "test"), (std::vector<std::string>{"T1", "T3"}));
}

TEST(Hdf5Export, ACancelledExportLeavesNothingAtTheDestination) {
  Fixture fx;
  int calls = 0;
  EXPECT_THROW(export_hdf5(fx.study, fx.dir / "h5", std::nullopt,
                           [&](int done, int total) {
                             ++calls;
                             EXPECT_EQ(total, 3);
                             return done < 2;
                           }),
               Cancelled);
  EXPECT_EQ(calls, 2);
  EXPECT_FALSE(std::filesystem::exists(fx.dir / "h5"));
  for (const auto& entry : std::filesystem::directory_iterator(fx.dir.path())) {
    EXPECT_EQ(entry.path().filename().string().rfind("a.study", 0), 0u) << entry.path();
  }
}

TEST(Hdf5Export, AFolderWithFilesIsRefusedAndKept) {
  Fixture fx;
  std::filesystem::create_directories(fx.dir / "h5");
  { std::ofstream(fx.dir / "h5" / "mine.txt") << "mine"; }
  EXPECT_THROW(export_hdf5(fx.study, fx.dir / "h5"), StudyError);
  EXPECT_EQ(pairlab::testing::file_bytes(fx.dir / "h5" / "mine.txt"), "mine");
  EXPECT_FALSE(std::filesystem::exists(fx.dir / "h5" / kHdf5File));
}

// Debian's python3-h5py is installed for /usr/bin/python3; a `python3` earlier on PATH (pyenv)
// may not have it.
constexpr const char* kPython = "/usr/bin/python3";

std::string run(const std::string& command, int& status) {
  std::string output;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) {
    status = -1;
    return output;
  }
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  status = ::pclose(pipe);
  return output;
}

TEST(Hdf5Export, PythonReadsItWithH5pyAsDocumented) {
  int status = 0;
  run(std::string(kPython) + " -c 'import h5py, numpy' 2>/dev/null", status);
  if (status != 0) {
    GTEST_SKIP() << kPython
                 << " cannot import h5py (install python3-h5py: scripts/install-deps.sh)";
  }
  Fixture fx;
  export_hdf5(fx.study, fx.dir / "h5", std::vector<Id>{fx.t1, fx.t2});
  const auto script = fx.dir / "read.py";
  // The snippet of docs/formats.md, "HDF5", plus prints of what it read.
  std::ofstream(script) << R"(import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as f:
    for name, take in f["takes"].items():
        a = take["a"][:]                       # [frames, joints, 3] float32, metres, NaN = not tracked
        b = take["b"][:]
        a_state = take["a_state"][:]           # 0 not tracked, 1 inferred, 2 tracked
        t = take["time_s"][:]
        joints = list(take.attrs["joints"])
        hand = joints.index("HandRight")
        ann = take.get("annotation")           # the adjudicated annotation, if any
        contact = ann.attrs.get("contact_frame") if ann is not None else None
        print(name, take.attrs["participant_a"], a.dtype, a.shape, b.shape, int(np.isnan(a).any(axis=2).sum()),
              int((a_state == 1).sum()), "%.9g" % a[0, hand, 0], "%.9g" % t[-1], contact)
    print("train", [s for s in f["splits/paper/train"].asstr()[:]])
    print("test", [s for s in f["splits/paper/test"].asstr()[:]])
)";
  const std::string output = run(std::string(kPython) + " " + script.string() + " " +
                                     (fx.dir / "h5" / kHdf5File).string() + " 2>&1",
                                 status);
  ASSERT_EQ(status, 0) << output;
  int t1_inferred = 0;
  for (const Frame& f : fx.frames) {
    for (auto s : f.a.state) t1_inferred += s == JointState::Inferred;
  }
  std::ostringstream hand_x;
  hand_x.precision(9);
  hand_x << fx.frames[0].a.position(0, kinect_v2_layout().index_of("HandRight"));
  std::ostringstream last_time;
  last_time.precision(9);
  last_time << fx.frames.back().time_s;
  // T1: 1 joint of A untracked in frame 5, A fully there otherwise.
  const std::string t1 = "T1 P01 float32 (20, 25, 3) (20, 25, 3) 1 " + std::to_string(t1_inferred) +
                         " " + hand_x.str() + " " + last_time.str() + " 9\n";
  EXPECT_NE(output.find(t1), std::string::npos) << output << "\nexpected: " << t1;
  EXPECT_NE(output.find("T2 P02 float32 (12, 25, 3) (12, 25, 3) 0 "), std::string::npos) << output;
  EXPECT_NE(output.find(" None\n"), std::string::npos) << output;  // T2: no adjudicated version
  EXPECT_NE(output.find("train ['T1']\ntest ['T2']\n"), std::string::npos) << output;
}

// docs/formats.md's snippet as written there, on this export.
TEST(Hdf5Export, TheSnippetInTheDocsRunsAsWritten) {
  int status = 0;
  run(std::string(kPython) + " -c 'import h5py, numpy' 2>/dev/null", status);
  if (status != 0) {
    GTEST_SKIP() << kPython
                 << " cannot import h5py (install python3-h5py: scripts/install-deps.sh)";
  }
  const std::string docs = pairlab::testing::file_bytes(
      std::filesystem::path(PAIRLAB_TEST_SOURCE_DIR) / "docs" / "formats.md");
  const auto section = docs.find("## HDF5");
  ASSERT_NE(section, std::string::npos);
  const auto start = docs.find("```python\n", section);
  ASSERT_NE(start, std::string::npos);
  const auto end = docs.find("```", start + 10);
  std::string snippet = docs.substr(start + 10, end - start - 10);
  Fixture fx;
  export_hdf5(fx.study, fx.dir / "out-h5");
  std::ofstream(fx.dir / "snippet.py") << snippet;
  const std::string output =
      run("cd " + fx.dir.path().string() + " && " + kPython + " snippet.py 2>&1", status);
  ASSERT_EQ(status, 0) << output;
  // The train part of split "paper" is T1 and T3; T1's adjudicated contact frame is 9.
  EXPECT_EQ(output.rfind("T1 P01 (20, 25, 3) [", 0), 0u) << output;
  EXPECT_NE(output.find("] 9\nT3 P01 (5, 25, 3) ["), std::string::npos) << output;
  EXPECT_NE(output.find("] None\n"), std::string::npos) << output;
}

}  // namespace
}  // namespace pairlab::formats
