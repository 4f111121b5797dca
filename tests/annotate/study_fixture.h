// A fresh study file per test, with two participants and helpers to add fist-bump takes.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

#include "dataset/study.h"
#include "tests/annotate/fist_bump.h"

namespace pairlab::annotate::testing {

class StudyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ =
        std::filesystem::temp_directory_path() /
        ("pairlab_annotate_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    study_.emplace(Study::create(dir_ / "study.pairlab", StudyInfo{}));
    Participant a;
    a.code = "P01";
    Participant b;
    b.code = "P02";
    a_ = study().add_participant(a);
    b_ = study().add_participant(b);
  }
  void TearDown() override {
    study_.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  Study& study() { return *study_; }
  std::filesystem::path study_path() const { return dir_ / "study.pairlab"; }

  Id add_take(const std::string& key, const FistBump& spec = {}) {
    Take take;
    take.key = key;
    take.participant_a = a_;
    take.participant_b = b_;
    take.hands = HandCombination{spec.hand_a, spec.hand_b};
    take.source = TakeSource::Virtual;
    return study().add_take(take, make_fist_bump(spec));
  }

  // The number of annotation and cleaning rows: what a refused write must leave unchanged.
  std::size_t rows(Id take) {
    return study().annotation_history(take).size() + study().cleaning_history(take).size();
  }

  Id a_ = 0;
  Id b_ = 0;

 private:
  std::filesystem::path dir_;
  std::optional<Study> study_;
};

}  // namespace pairlab::annotate::testing
