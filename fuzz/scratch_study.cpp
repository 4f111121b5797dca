#include "fuzz/scratch_study.h"

#include <unistd.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <string>

namespace pairlab::fuzz {
namespace {

struct RollBack {};

using Folders = std::map<std::string, std::filesystem::path>;

// Kept alive past exit like the studies; the folders go when the fuzzer exits normally.
Folders& folders() {
  static Folders* map = [] {
    std::atexit([] {
      std::error_code ec;
      for (const auto& [name, folder] : folders()) std::filesystem::remove_all(folder, ec);
    });
    return new Folders();
  }();
  return *map;
}

}  // namespace

const std::filesystem::path& scratch_folder(const char* target) {
  auto [it, fresh] = folders().try_emplace(target);
  if (fresh) {
    it->second = std::filesystem::temp_directory_path() /
                 ("pairlab-fuzz-" + std::string(target) + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(it->second);
    std::filesystem::create_directories(it->second);
  }
  return it->second;
}

Study& scratch_study(const char* target) {
  // Never destroyed: closing a Study at exit would run after dataset/'s own statics are gone
  // (found by the first run: a use after free in release_connection_token at exit).
  static auto* studies = new std::map<std::string, std::unique_ptr<Study>>();
  auto& study = (*studies)[target];
  if (study) return *study;
  study = std::make_unique<Study>(
      Study::create(scratch_folder(target) / "scratch.pairlab", StudyInfo{}));
  Participant a, b;
  a.code = "P01";
  b.code = "P02";
  Take take;
  take.key = "T1";
  take.participant_a = study->add_participant(a);
  take.participant_b = study->add_participant(b);
  take.source = TakeSource::Import;
  std::vector<Frame> frames;
  for (int f = 0; f < 60; ++f) {
    Frame frame;
    frame.index = f;
    frame.time_s = f / 30.0;
    frame.a = Pose(25);
    frame.b = Pose(25);
    for (int j = 0; j < 25; ++j) {
      frame.a.position.col(j) << 0.5f, 0.04f * static_cast<float>(j), 2.5f;
      frame.b.position.col(j) << -0.5f, 0.04f * static_cast<float>(j), 2.5f;
      frame.a.state[static_cast<std::size_t>(j)] = JointState::Tracked;
      frame.b.state[static_cast<std::size_t>(j)] = JointState::Tracked;
    }
    frames.push_back(std::move(frame));
  }
  study->add_take(take, frames);
  return *study;
}

void import_and_roll_back(Study& study, const std::function<void()>& import) {
  try {
    study.transaction([&] {
      import();
      throw RollBack{};
    });
  } catch (const RollBack&) {
  } catch (const StudyError&) {
  }
}

}  // namespace pairlab::fuzz
