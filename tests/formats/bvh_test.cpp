// BVH export checked by forward kinematics: a small BVH reader here, independent of the writer.
#include "formats/bvh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "dataset/layout.h"
#include "tests/dataset/fixtures.h"
#include "tests/formats/ntu_generator.h"

namespace pairlab::formats {
namespace {

using pairlab::testing::TempDir;

struct BvhJoint {
  std::string name;
  int parent = -1;
  Eigen::Vector3d offset;
  std::vector<std::string> channels;
};

struct BvhFile {
  std::vector<BvhJoint> joints;
  std::vector<std::vector<double>> motion;
  int frames = 0;
  double frame_time = 0;

  // World positions (centimetres) of every joint in frame f.
  std::vector<Eigen::Vector3d> positions(int f) const {
    std::vector<Eigen::Vector3d> pos(joints.size());
    std::vector<Eigen::Matrix3d> rot(joints.size());
    std::size_t at = 0;
    const auto& values = motion[static_cast<std::size_t>(f)];
    for (std::size_t j = 0; j < joints.size(); ++j) {
      Eigen::Vector3d translation = joints[j].offset;
      Eigen::Matrix3d local = Eigen::Matrix3d::Identity();
      for (const auto& ch : joints[j].channels) {
        const double v = values[at++];
        const double rad = v * M_PI / 180.0;
        if (ch == "Xposition") translation.x() = v;
        if (ch == "Yposition") translation.y() = v;
        if (ch == "Zposition") translation.z() = v;
        if (ch == "Xrotation") local = local * Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitX());
        if (ch == "Yrotation") local = local * Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitY());
        if (ch == "Zrotation") local = local * Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ());
      }
      const int p = joints[j].parent;
      if (p < 0) {
        pos[j] = translation;
        rot[j] = local;
      } else {
        pos[j] = pos[static_cast<std::size_t>(p)] + rot[static_cast<std::size_t>(p)] * translation;
        rot[j] = rot[static_cast<std::size_t>(p)] * local;
      }
    }
    return pos;
  }
};

BvhFile read_bvh(const std::string& text) {
  std::istringstream in(text);
  BvhFile file;
  std::vector<int> stack;
  std::string word;
  bool end_site = false;
  while (in >> word) {
    if (word == "ROOT" || word == "JOINT") {
      BvhJoint j;
      in >> j.name;
      j.parent = stack.empty() ? -1 : stack.back();
      file.joints.push_back(j);
    } else if (word == "End") {
      in >> word;  // Site
      end_site = true;
    } else if (word == "{") {
      if (!end_site) stack.push_back(static_cast<int>(file.joints.size()) - 1);
    } else if (word == "}") {
      if (end_site) {
        end_site = false;
      } else {
        stack.pop_back();
      }
    } else if (word == "OFFSET") {
      Eigen::Vector3d o;
      in >> o.x() >> o.y() >> o.z();
      if (!end_site) file.joints.back().offset = o;
    } else if (word == "CHANNELS") {
      int n = 0;
      in >> n;
      for (int k = 0; k < n; ++k) {
        in >> word;
        file.joints.back().channels.push_back(word);
      }
    } else if (word == "MOTION") {
      in >> word >> file.frames;              // Frames:
      in >> word >> word >> file.frame_time;  // Frame Time:
      std::size_t count = 0;
      for (const auto& j : file.joints) count += j.channels.size();
      for (int f = 0; f < file.frames; ++f) {
        std::vector<double> values(count);
        for (auto& v : values) in >> v;
        file.motion.push_back(values);
      }
    }
  }
  return file;
}

// A rigid skeleton (constant bone lengths, as BVH assumes) turning, bending and walking.
std::vector<Frame> moving_frames(int count, const Layout& layout, bool lose_hand = true) {
  std::vector<Frame> frames;
  for (int f = 0; f < count; ++f) {
    Frame frame;
    frame.index = f;
    frame.time_s = f / 30.0;
    for (int person = 0; person < 2; ++person) {
      Pose pose(layout.joint_count());
      // Each bone of the template, rotated per joint by an angle that changes with the frame.
      std::vector<Eigen::Matrix3f> turn(static_cast<std::size_t>(layout.joint_count()));
      for (int j : layout.order) {
        const float a = 0.02f * static_cast<float>(f) * static_cast<float>(1 + j % 4);
        const Eigen::Matrix3f local =
            (Eigen::AngleAxisf(a, Eigen::Vector3f::UnitY()) *
             Eigen::AngleAxisf(0.5f * a, Eigen::Vector3f(1, 0, 1).normalized()))
                .toRotationMatrix();
        const int p = layout.parent[j];
        const auto& t = pairlab::testing::ntu_template_pose()[static_cast<std::size_t>(j)];
        if (p < 0) {
          turn[static_cast<std::size_t>(j)] = local;
          pose.position.col(j) = Eigen::Vector3f(0.5f - person + 0.01f * f, t[1], 3.0f);
        } else {
          const auto& tp = pairlab::testing::ntu_template_pose()[static_cast<std::size_t>(p)];
          const Eigen::Vector3f bone(t[0] - tp[0], t[1] - tp[1], t[2] - tp[2]);
          turn[static_cast<std::size_t>(j)] = turn[static_cast<std::size_t>(p)] * local;
          pose.position.col(j) = pose.position.col(p) + turn[static_cast<std::size_t>(p)] * bone;
        }
        pose.state[j] = JointState::Tracked;
      }
      // Now and then a hand is lost: the joints above it must still be right.
      if (lose_hand && f % 6 == 4) pose.state[layout.index_of("HandLeft")] = JointState::NotTracked;
      (person == 0 ? frame.a : frame.b) = pose;
    }
    frames.push_back(frame);
  }
  return frames;
}

TEST(Bvh, ForwardKinematicsGivesTheTrackedJointsWithinOneCentimetre) {
  const Layout& layout = kinect_v2_layout();
  const auto frames = moving_frames(60, layout);
  for (bool a : {true, false}) {
    const BvhFile bvh = read_bvh(bvh_text(layout, frames, a, 30.0));
    ASSERT_EQ(bvh.joints.size(), static_cast<std::size_t>(layout.joint_count()));
    ASSERT_EQ(bvh.frames, 60);
    EXPECT_NEAR(bvh.frame_time, 1.0 / 30.0, 1e-6);
    double worst_cm = 0;
    int checked = 0;
    for (int f = 0; f < bvh.frames; ++f) {
      const auto pos = bvh.positions(f);
      const Pose& pose = a ? frames[f].a : frames[f].b;
      for (std::size_t k = 0; k < bvh.joints.size(); ++k) {
        const int j = layout.index_of(bvh.joints[k].name);
        ASSERT_GE(j, 0) << bvh.joints[k].name;
        // Tracked, and so is every joint above it: the positions determine its place.
        bool chain_known = true;
        for (int up = j; up >= 0; up = layout.parent[up])
          chain_known = chain_known && pose.known(up);
        if (!chain_known) continue;
        const Eigen::Vector3d expected = pose.position.col(j).cast<double>() * 100.0;
        worst_cm = std::max(worst_cm, (pos[k] - expected).norm());
        ++checked;
      }
    }
    EXPECT_LT(worst_cm, 1.0) << "person " << (a ? "A" : "B");
    EXPECT_GT(checked, 60 * 22);
  }
}

TEST(Bvh, OffsetsAreTheMedianBoneLengths) {
  const Layout& layout = kinect_v2_layout();
  auto frames = moving_frames(9, layout);
  // Two frames with a stretched forearm: the median ignores them.
  for (int f : {2, 5}) {
    Pose& p = frames[static_cast<std::size_t>(f)].a;
    const int wrist = layout.index_of("WristLeft"), elbow = layout.index_of("ElbowLeft");
    p.position.col(wrist) += (p.position.col(wrist) - p.position.col(elbow)) * 0.5f;
  }
  const BvhFile bvh = read_bvh(bvh_text(layout, frames, true, 30.0));
  const auto& t = pairlab::testing::ntu_template_pose();
  for (const auto& joint : bvh.joints) {
    if (joint.parent < 0) continue;
    const int j = layout.index_of(joint.name), p = layout.parent[j];
    const Eigen::Vector3f bone(t[j][0] - t[p][0], t[j][1] - t[p][1], t[j][2] - t[p][2]);
    EXPECT_NEAR(joint.offset.norm(), bone.norm() * 100.0, 1e-3) << joint.name;
  }
}

TEST(Bvh, ExportWritesAFilePerPresentPersonIntoANewFolder) {
  TempDir dir;
  Study study = Study::create(dir / "a.study", StudyInfo{});
  const auto [a, b] = pairlab::testing::add_two_participants(study);
  auto frames = moving_frames(10, kinect_v2_layout());
  study.add_take(pairlab::testing::sample_take("T1", a, b), frames);
  for (auto& f : frames) f.b = Pose(25);
  study.add_take(pairlab::testing::sample_take("T2", a, b), frames);
  const BvhExportReport report = export_bvh(study, dir / "bvh");
  EXPECT_EQ(report.takes, 2);
  EXPECT_EQ(report.files, 3);
  EXPECT_EQ(report.persons_absent, 1);
  EXPECT_TRUE(std::filesystem::exists(dir / "bvh" / "T1_A.bvh"));
  EXPECT_TRUE(std::filesystem::exists(dir / "bvh" / "T1_B.bvh"));
  EXPECT_FALSE(std::filesystem::exists(dir / "bvh" / "T2_B.bvh"));
}

}  // namespace
}  // namespace pairlab::formats
