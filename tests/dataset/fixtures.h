// Shared helpers of the dataset tests: a fresh folder per test, sample skeletons, file hashes.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "dataset/layout.h"
#include "dataset/pose.h"
#include "dataset/study.h"

namespace pairlab::testing {

// A folder of its own, removed afterwards.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ =
        std::filesystem::temp_directory_path() /
        ("pairlab_dataset_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A pose whose coordinates depend on the frame and person, with awkward float values so
// text round trips are really tested.
inline Pose sample_pose(int joints, int frame, int person) {
  Pose pose(joints);
  for (int j = 0; j < joints; ++j) {
    pose.position.col(j) =
        Eigen::Vector3f(0.1f * j + 0.001f * frame + 1e-7f * person,
                        1.0f + 0.0317f * j - 0.3f * person, 3.0f - 0.0213f * j + 0.00011f * frame) /
        3.0f;
    pose.state[j] = JointState::Tracked;
  }
  if (frame % 7 == 3) pose.state[(frame + person) % joints] = JointState::Inferred;
  return pose;
}

inline std::vector<Frame> sample_frames(int count, int joints = 25, int first = 0) {
  std::vector<Frame> frames;
  for (int f = first; f < first + count; ++f) {
    Frame frame;
    frame.index = f;
    frame.time_s = f / 30.0;
    frame.host_time_us = 1000000 + f * 33333;
    frame.a = sample_pose(joints, f, 0);
    frame.b = sample_pose(joints, f, 1);
    frames.push_back(std::move(frame));
  }
  return frames;
}

// A study with two participants and their pairing; returns the participant ids.
inline std::pair<Id, Id> add_two_participants(Study& study) {
  Participant a;
  a.code = "P01";
  a.height_m = 1.62;
  Participant b;
  b.code = "P02";
  b.height_m = 1.85;
  b.handedness = Handedness::Left;
  return {study.add_participant(a), study.add_participant(b)};
}

inline Take sample_take(const std::string& key, Id a, Id b) {
  Take take;
  take.key = key;
  take.participant_a = a;
  take.participant_b = b;
  take.hands = HandCombination{Hand::Right, Hand::Left};
  take.height = Height::High;
  take.source = TakeSource::Virtual;
  take.source_detail = "seed 7";
  return take;
}

}  // namespace pairlab::testing
