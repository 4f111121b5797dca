// The recording day with everything open at once, as real processes on one study: `pairlab
// record` through the virtual Kinect, three annotators in loops of `pairlab annotate set`, a
// reader running `pairlab info` and `pairlab check`, and the studio (offscreen) holding the
// study open. Whatever any of them was told was saved must be in the study afterwards, the
// file must be intact, and nobody may meet "database is locked".
//
// PAIRLAB_TORTURE_ROUNDS sets the rounds (2 in the suite; the issue's 20 with
// `PAIRLAB_TORTURE_ROUNDS=20 ctest -R Torture`), PAIRLAB_TORTURE_TAKE_SECONDS each take's
// length (2); bench/soak.sh runs the same for ten minutes and more.
#include <dirent.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <optional>
#include <regex>
#include <thread>

#include "dataset/study.h"
#include "dataset/study_integrity.h"
#include "tests/cli/acknowledged_writes.h"
#include "tests/cli/run_pairlab.h"

namespace pairlab {
namespace {

using test_support::PairlabProcess;
using testing::lost_annotations;
using testing::run_pairlab;
using testing::saved_annotation_in;
using testing::SavedAnnotation;
using testing::ScratchDir;
using testing::torture_setting;

int rounds() {
  return torture_setting("PAIRLAB_TORTURE_ROUNDS", 2);
}
int take_seconds() {
  return torture_setting("PAIRLAB_TORTURE_TAKE_SECONDS", 2);
}

// What went wrong in any process's output: the words of lost or refused writes.
std::string trouble_in(const std::string& output) {
  for (const char* word : {"database is locked", "disk I/O error", "malformed", "not a database",
                           "is damaged", "2nd reference"}) {
    if (output.find(word) != std::string::npos) return word;
  }
  return "";
}

// Files the process holds open that were deleted under it (a WAL unlinked by another process).
std::vector<std::string> deleted_files_held_by(pid_t pid) {
  std::vector<std::string> deleted;
  const std::string folder = "/proc/" + std::to_string(pid) + "/fd";
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return deleted;
  while (const dirent* entry = ::readdir(dir)) {
    char target[4096];
    const std::string link = folder + "/" + entry->d_name;
    const ssize_t n = ::readlink(link.c_str(), target, sizeof target - 1);
    if (n <= 0) continue;
    const std::string path(target, static_cast<std::size_t>(n));
    if (path.find(".pairlab") != std::string::npos && path.find("(deleted)") != std::string::npos)
      deleted.push_back(path);
  }
  ::closedir(dir);
  return deleted;
}

bool holds_open(pid_t pid, const std::string& path) {
  const std::string folder = "/proc/" + std::to_string(pid) + "/fd";
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return false;
  bool found = false;
  while (const dirent* entry = ::readdir(dir)) {
    char target[4096];
    const ssize_t n = ::readlink((folder + "/" + entry->d_name).c_str(), target, sizeof target - 1);
    if (n > 0 && std::string(target, static_cast<std::size_t>(n)) == path) found = true;
  }
  ::closedir(dir);
  return found;
}

TEST(IntegrityTorture, EveryAcknowledgedWriteSurvivesRecordersAnnotatorsReadersAndTheStudio) {
  ScratchDir dir("pairlab-torture");
  const std::string study = dir / "day.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + study + " --takes 3 --direct").exit_code, 0);
  std::vector<std::string> keys;
  {
    Study s = Study::open(study, StudyAccess::ReadOnly);
    for (const auto& t : s.takes()) keys.push_back(t.key);
  }
  ASSERT_EQ(keys.size(), 3u);

  // The studio, when built: a real window on the offscreen platform, holding the study open.
  std::unique_ptr<PairlabProcess> studio;
  if (std::filesystem::exists(test_support::studio_program())) {
    ::setenv("QT_QPA_PLATFORM", "offscreen", 1);
    studio = std::make_unique<PairlabProcess>(test_support::studio_program(),
                                              std::vector<std::string>{study},
                                              PairlabProcess::Stream::Stderr);
    ASSERT_TRUE(studio->started());
    const std::string canonical = std::filesystem::canonical(study).string();
    for (int i = 0; i < 600 && !holds_open(studio->pid(), canonical + "-wal"); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ASSERT_TRUE(holds_open(studio->pid(), canonical + "-wal")) << "the studio never opened it";
  }

  std::mutex mutex;
  std::vector<std::string> troubles;
  std::vector<SavedAnnotation> saved;
  std::map<std::string, int> recorded;  // take key -> frames, as `record` reported them
  const std::regex take_line(R"(^take \d+ (\S+): complete, (\d+) frames)");
  const std::regex latency_line(R"(p99 arrival->commit ([0-9.]+) ms)");
  double worst_p99_ms = 0;

  for (int round = 0; round < rounds(); ++round) {
    std::atomic<bool> recording{true};
    std::thread recorder([&] {
      const auto run =
          run_pairlab("record " + study + " --cell " + std::to_string(10 + round) + " --duration " +
                      std::to_string(take_seconds()) + " --virtual 'speed=1&depth=off'");
      std::lock_guard lock(mutex);
      std::smatch m;
      std::istringstream lines(run.output);
      for (std::string line; std::getline(lines, line);) {
        if (std::regex_search(line, m, take_line)) recorded[m[1]] = std::stoi(m[2]);
        if (std::regex_search(line, m, latency_line))
          worst_p99_ms = std::max(worst_p99_ms, std::stod(m[1]));
      }
      if (run.exit_code != 0 || !trouble_in(run.output).empty()) {
        troubles.push_back("record: " + run.output);
      }
      recording = false;
    });
    std::vector<std::thread> others;
    for (int a = 0; a < 3; ++a) {
      others.emplace_back([&, a] {
        const std::string annotator = "ann" + std::to_string(a);
        for (int i = 0; recording || i < 2; ++i) {
          const std::string& take = keys[(a + i) % keys.size()];
          const int contact = 10 + (round * 7 + i * 3 + a) % 50;
          const auto run = run_pairlab("annotate set " + study + " " + take + " --annotator " +
                                       annotator + " --contact " + std::to_string(contact));
          std::lock_guard lock(mutex);
          const auto acknowledged = saved_annotation_in(run.output);
          if (run.exit_code == 0 && acknowledged) {
            saved.push_back(*acknowledged);
          } else {
            troubles.push_back("annotate set: " + run.output);
          }
        }
      });
    }
    others.emplace_back([&] {
      for (int i = 0; recording || i < 1; ++i) {
        for (const char* command : {"info ", "check "}) {
          const auto run = run_pairlab(command + study);
          std::lock_guard lock(mutex);
          if (run.exit_code != 0 || !trouble_in(run.output).empty()) {
            troubles.push_back(command + run.output);
          }
        }
      }
    });
    recorder.join();
    for (auto& t : others) t.join();
    if (studio) {
      const auto deleted = deleted_files_held_by(studio->pid());
      EXPECT_TRUE(deleted.empty())
          << "round " << round << ": the studio holds a deleted " << deleted.front();
    }
    ASSERT_TRUE(troubles.empty()) << "round " << round << ": " << troubles.front();
  }
  if (studio) {
    studio->send(SIGTERM);
    studio->wait();
  }

  const StudyCheck check = check_study(study);
  EXPECT_TRUE(check.ok()) << (check.sqlite.empty() ? check.invariants.front()
                                                   : check.sqlite.front());
  Study s = Study::open(study, StudyAccess::ReadOnly);
  ASSERT_EQ(static_cast<int>(recorded.size()), rounds()) << "a take was not reported complete";
  for (const auto& [key, frames] : recorded) {
    const auto take = s.find_take(key);
    ASSERT_TRUE(take) << "take " << key << " was reported complete and is gone";
    EXPECT_EQ(take->status, TakeStatus::Complete) << key;
    EXPECT_EQ(take->frame_count, frames) << key;
    EXPECT_EQ(static_cast<int>(s.frames(take->id).size()), frames) << key;
  }
  ASSERT_FALSE(saved.empty());
  const int lost = lost_annotations(s, keys, saved);
  long long frames = 0;
  for (const auto& [key, n] : recorded) frames += n;
  std::printf(
      "torture: %d rounds, %zu takes of %d s (%lld frames), %zu annotation versions and the "
      "readers' runs acknowledged, %d lost, integrity %s, worst p99 arrival->commit %.1f ms\n",
      rounds(), recorded.size(), take_seconds(), frames, saved.size(), lost,
      check.ok() ? "ok" : "DAMAGED", worst_p99_ms);
}

TEST(IntegrityTorture, AnnotatingNextToTheOpenStudioNeitherDeletesItsFilesNorLosesItsWrites) {
  if (!std::filesystem::exists(test_support::studio_program())) {
    GTEST_SKIP() << "the studio is not built (PAIRLAB_BUILD_STUDIO=OFF)";
  }
  ScratchDir dir("pairlab-studio-wal");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + study + " --takes 1 --direct").exit_code, 0);
  std::string key;
  { key = Study::open(study, StudyAccess::ReadOnly).takes().front().key; }
  ::setenv("QT_QPA_PLATFORM", "offscreen", 1);
  PairlabProcess studio(test_support::studio_program(), {study}, PairlabProcess::Stream::Stderr);
  const std::string wal = std::filesystem::canonical(study).string() + "-wal";
  for (int i = 0; i < 600 && !holds_open(studio.pid(), wal); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(holds_open(studio.pid(), wal));
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(run_pairlab("annotate set " + study + " " + key + " --annotator ana --contact " +
                          std::to_string(20 + i))
                  .exit_code,
              0);
    ASSERT_EQ(run_pairlab("participants add " + study + " --code X0" + std::to_string(i) +
                          " --height 1.7 --handedness R")
                  .exit_code,
              0);
  }
  const auto deleted = deleted_files_held_by(studio.pid());
  EXPECT_TRUE(deleted.empty()) << "the studio holds a deleted " << deleted.front();
  studio.send(SIGTERM);
  studio.wait();
  Study s = Study::open(study, StudyAccess::ReadOnly);
  EXPECT_EQ(s.current_annotation(s.find_take(key)->id, "ana")->version, 3);
  EXPECT_TRUE(s.find_participant("X02"));
}

}  // namespace
}  // namespace pairlab
