// C3D export read back by a reader written here from the C3D User Guide.
#include "formats/c3d.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>

#include "tests/dataset/fixtures.h"

namespace pairlab::formats {
namespace {

using pairlab::testing::TempDir;

struct C3dFile {
  std::vector<unsigned char> bytes;
  std::map<std::string, std::vector<unsigned char>> params;  // "GROUP:NAME" -> data
  std::map<std::string, std::vector<int>> dims;

  template <typename T>
  T at(std::size_t offset) const {
    T v;
    std::memcpy(&v, &bytes[offset], sizeof v);
    return v;
  }
  template <typename T>
  T param(const std::string& key) const {
    T v;
    std::memcpy(&v, params.at(key).data(), sizeof v);
    return v;
  }
  std::vector<std::string> strings(const std::string& key) const {
    const auto& d = dims.at(key);
    std::vector<std::string> out;
    const auto& data = params.at(key);
    for (int k = 0; k < d[1]; ++k) {
      std::string s(data.begin() + k * d[0], data.begin() + (k + 1) * d[0]);
      s.erase(s.find_last_not_of(' ') + 1);
      out.push_back(s);
    }
    return out;
  }
};

C3dFile read_c3d(const std::filesystem::path& path) {
  C3dFile f;
  const std::string raw = pairlab::testing::file_bytes(path);
  f.bytes.assign(raw.begin(), raw.end());
  const std::size_t start = (f.bytes[0] - 1u) * 512u;
  EXPECT_EQ(f.bytes[1], 0x50);
  EXPECT_EQ(f.bytes[start + 3], 84);  // Intel
  std::map<int, std::string> groups;
  std::size_t p = start + 4;
  while (true) {
    const int name_length = std::abs(static_cast<signed char>(f.bytes[p]));
    if (name_length == 0) break;
    const int id = static_cast<signed char>(f.bytes[p + 1]);
    const std::string name(f.bytes.begin() + static_cast<long>(p) + 2,
                           f.bytes.begin() + static_cast<long>(p) + 2 + name_length);
    const std::size_t offset_at = p + 2 + static_cast<std::size_t>(name_length);
    const auto next = f.at<std::int16_t>(offset_at);
    if (id < 0) {
      groups[-id] = name;
    } else {
      const int type = static_cast<signed char>(f.bytes[offset_at + 2]);
      const int ndims = f.bytes[offset_at + 3];
      std::vector<int> d;
      std::size_t count = 1;
      for (int k = 0; k < ndims; ++k) {
        d.push_back(f.bytes[offset_at + 4 + static_cast<std::size_t>(k)]);
        count *= static_cast<std::size_t>(d.back());
      }
      const std::size_t data_at = offset_at + 4 + static_cast<std::size_t>(ndims);
      const std::size_t size = count * static_cast<std::size_t>(std::abs(type));
      const std::string key = groups.at(id) + ":" + name;
      f.params[key].assign(f.bytes.begin() + static_cast<long>(data_at),
                           f.bytes.begin() + static_cast<long>(data_at + size));
      f.dims[key] = d;
    }
    if (next == 0) break;
    p = offset_at + static_cast<std::size_t>(next);
  }
  return f;
}

TEST(C3d, ReadBackGivesEveryJointOfBothPersonsLabelledInMillimetresWithResiduals) {
  TempDir dir;
  Study study = Study::create(dir / "a.study", StudyInfo{});
  const auto [a, b] = pairlab::testing::add_two_participants(study);
  auto frames = pairlab::testing::sample_frames(20);
  frames[4].b = Pose(25);  // B out of view
  Take take = pairlab::testing::sample_take("T1", a, b);
  take.fps = 29.97;
  study.add_take(take, frames);
  const C3dExportReport report = export_c3d(study, dir / "c3d");
  EXPECT_EQ(report.takes, 1);

  const C3dFile c3d = read_c3d(dir / "c3d" / "T1.c3d");
  EXPECT_EQ(c3d.at<std::int16_t>(2), 50);      // points
  EXPECT_EQ(c3d.at<std::uint16_t>(8), 20);     // last frame
  EXPECT_FLOAT_EQ(c3d.at<float>(12), -1.0f);   // float data
  EXPECT_FLOAT_EQ(c3d.at<float>(20), 29.97f);  // frame rate
  EXPECT_EQ(c3d.param<std::int16_t>("POINT:USED"), 50);
  EXPECT_FLOAT_EQ(c3d.param<float>("POINT:RATE"), 29.97f);
  EXPECT_EQ(c3d.strings("POINT:UNITS"), std::vector<std::string>{"mm"});
  const auto labels = c3d.strings("POINT:LABELS");
  ASSERT_EQ(labels.size(), 50u);
  EXPECT_EQ(labels[11], "A_HandRight");
  EXPECT_EQ(labels[25 + 7], "B_HandLeft");
  const auto data_start = c3d.param<std::int16_t>("POINT:DATA_START");
  EXPECT_EQ(data_start, c3d.at<std::int16_t>(16));
  const std::size_t data = (static_cast<std::size_t>(data_start) - 1) * 512;
  ASSERT_GE(c3d.bytes.size(), data + 20u * 50u * 16u);
  for (int f = 0; f < 20; ++f) {
    for (int point = 0; point < 50; ++point) {
      const Pose& pose = point < 25 ? frames[f].a : frames[f].b;
      const int j = point % 25;
      const std::size_t at = data + (static_cast<std::size_t>(f) * 50 + point) * 16;
      const float residual = c3d.at<float>(at + 12);
      if (!pose.known(j)) {
        ASSERT_EQ(residual, -1.0f) << "frame " << f << " " << labels[point];
        continue;
      }
      ASSERT_EQ(residual, pose.state[j] == JointState::Inferred ? 1.0f : 0.0f);
      for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(c3d.at<float>(at + 4 * c) / 1000.0f, pose.position(c, j), 1e-6f)
            << "frame " << f << " " << labels[point];
      }
    }
  }
}

}  // namespace
}  // namespace pairlab::formats
