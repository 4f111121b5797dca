// A small study for recorder and session tests: two participants, one pairing and a few plan
// cells, in a fresh temporary folder removed afterwards.
#pragma once

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "dataset/study.h"

namespace pairlab::capture::testing {

struct StudyFixture {
  std::filesystem::path dir;
  std::filesystem::path path;
  Id a = 0;
  Id b = 0;
  Id pairing = 0;
  std::vector<Id> cells;

  explicit StudyFixture(int cell_count = 3) : StudyFixture(cell_count, {}) {}
  // `location`: a study somewhere else (a postgresql:// URI); empty: a file in the folder.
  StudyFixture(int cell_count, const std::filesystem::path& location) {
    std::random_device random;
    dir = std::filesystem::temp_directory_path() /
          ("pairlab-rec-" + std::to_string(random()) + std::to_string(random()));
    std::filesystem::create_directories(dir);
    path = location.empty() ? dir / "study.pairlab" : location;
    Study study = Study::create(path, StudyInfo{});
    a = study.add_participant({0, "P01", 1.75, Handedness::Right, "", ""});
    b = study.add_participant({0, "P02", 1.68, Handedness::Left, "", ""});
    pairing = study.add_pairing(a, b);
    const auto conditions = study.conditions();
    for (int i = 0; i < cell_count; ++i) {
      PlanCell cell;
      cell.pairing_id = pairing;
      cell.condition_id = conditions.at(static_cast<std::size_t>(i)).id;
      cell.repetition = 1;
      cell.position = i;
      cells.push_back(study.add_plan_cell(cell));
    }
  }
  ~StudyFixture() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }

  // A take of the first cell, ready for begin_take.
  Take take(const std::string& key, const std::string& layout = "kinect_v2") const {
    Take t;
    t.key = key;
    t.plan_cell_id = cells.front();
    t.participant_a = a;
    t.participant_b = b;
    t.layout = layout;
    t.source = TakeSource::Virtual;
    t.started_at = "2026-12-13T04:00:00Z";
    return t;
  }
};

}  // namespace pairlab::capture::testing
