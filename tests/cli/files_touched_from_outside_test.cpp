// What a study's files go through from outside PairLab (issue 27): a cleanup script deleting or
// truncating the -shm while the study is in use, a copy or a new study killed half-way, a copy
// taken while a station writes, a private study copied, damage that only `pairlab check` sees.
// Every case runs the real programs side by side, as a lab's PC would.
#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "acknowledged_writes.h"
#include "dataset/study.h"
#include "dataset/study_copy.h"
#include "run_pairlab.h"

namespace pairlab::testing {
namespace {

using test_support::PairlabProcess;
using test_support::sleeping;
using Clock = std::chrono::steady_clock;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

unsigned mode_of(const std::string& path) {
  struct stat file {};
  return ::stat(path.c_str(), &file) == 0 ? (file.st_mode & 0777) : 0;
}

// The files in `dir` whose names start with `prefix` (partials a command left).
std::vector<std::string> files_starting(const std::filesystem::path& dir,
                                        const std::string& prefix) {
  std::vector<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) == 0) found.push_back(name);
  }
  return found;
}

// A study of `takes` simulated takes (the paper's plan, so cells 10 and on are pending).
std::string simulated_study(const ScratchDir& dir, const std::string& name, int takes) {
  const std::string path = dir / name;
  const auto run =
      run_pairlab("simulate " + path + " --takes " + std::to_string(takes) + " --direct");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return path;
}

long long committed_in(const std::string& line) {
  return line.rfind("committed ", 0) == 0 ? std::stoll(line.substr(10)) : -1;
}

// `pairlab record` in real time, with `outside` done to the study's files once it has
// committed 40 frames: the recorder stops with exit 1 and `words`, and every frame it reported
// committed is in the study afterwards, which `pairlab check` calls intact.
void recorder_meets(const std::string& what, const std::function<void(const std::string&)>& outside,
                    const std::vector<std::string>& words) {
  ScratchDir dir("pairlab-outside-" + what);
  const std::string study = simulated_study(dir, "s.pairlab", 3);
  PairlabProcess recorder(
      {"record", study, "--cell", "10", "--duration", "20", "--virtual", "speed=1&depth=off"},
      PairlabProcess::Stream::Both);
  ASSERT_TRUE(recorder.started());
  std::string line, output;
  long long committed = 0;
  bool done = false;
  while (recorder.read_line(line)) {
    output += line + "\n";
    committed = std::max(committed, committed_in(line));
    if (!done && committed >= 40) {
      outside(study);
      done = true;
    }
  }
  const int status = recorder.wait();
  ASSERT_TRUE(done) << output;
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << "\n" << output;
  EXPECT_EQ(WEXITSTATUS(status), 1) << output;
  EXPECT_FALSE(contains(output, ": complete,")) << output;
  for (const auto& word : words) EXPECT_TRUE(contains(output, word)) << output;
  const auto check = run_pairlab("check " + study);
  EXPECT_EQ(check.exit_code, 0) << check.output;
  Study reopened = Study::open(study, StudyAccess::ReadOnly);
  long long stored = -1;
  for (const auto& t : reopened.takes()) {
    if (t.plan_cell_id == Id{10}) stored = reopened.frame_count(t.id);
  }
  EXPECT_GE(stored, committed) << "frames reported committed are gone";
}

TEST(FilesTouchedFromOutside, RecorderStopsWithAMessageWhenTheShmIsDeleted) {
  recorder_meets("deleted", [](const std::string& study) { ::unlink((study + "-shm").c_str()); },
                 {"-shm", "was deleted by another program", "this change was not saved"});
}

TEST(FilesTouchedFromOutside, RecorderStopsWithAMessageNotABusErrorWhenTheShmIsTruncated) {
  recorder_meets("truncated",
                 [](const std::string& study) { ::truncate((study + "-shm").c_str(), 0); },
                 {"-shm file was truncated", "pairlab check"});
}

// The connection of `pid` has the study's -shm mapped (its descriptor is open).
bool holds_shm(pid_t pid, const std::string& study) {
  const std::string shm = std::filesystem::canonical(study).string() + "-shm";
  std::error_code ec;
  for (const auto& fd :
       std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    std::error_code gone;
    if (std::filesystem::read_symlink(fd.path(), gone).string() == shm) return true;
  }
  return false;
}

TEST(FilesTouchedFromOutside, AnnotationWhoseShmWasDeletedIsNotSaidSavedAndNoneSavedIsLost) {
  ScratchDir dir("pairlab-outside-annotate");
  const std::string study = simulated_study(dir, "s.pairlab", 3);
  const std::string take = "P01-P02-RR-high-r1-t1";
  std::vector<SavedAnnotation> saved;
  auto annotate = [&](int contact) {
    const auto run = run_pairlab("annotate set " + study + " " + take +
                                 " --annotator ana --contact " + std::to_string(contact));
    if (auto a = saved_annotation_in(run.output)) saved.push_back(*a);
    return run;
  };
  for (int contact = 10; contact < 15; ++contact) ASSERT_EQ(annotate(contact).exit_code, 0);
  std::unique_ptr<PairlabProcess> annotator;
  {
    // This test holds the study's write lock, so the annotator waits with the -shm mapped
    // while a cleanup script deletes it. The holder's own commit is refused as well.
    Study holder = Study::open(study);
    EXPECT_THROW(holder.transaction([&] {
      annotator = std::make_unique<PairlabProcess>(
          std::vector<std::string>{"annotate", "set", study, take, "--annotator", "ana",
                                   "--contact", "50"},
          PairlabProcess::Stream::Both);
      ASSERT_TRUE(annotator->started());
      const auto deadline = Clock::now() + std::chrono::seconds(60);
      // Waiting for the lock with its writing connection open, through the -shm.
      auto waiting = [&] {
        return holds_shm(annotator->pid(), study) && sleeping(annotator->pid());
      };
      // Seen once is enough: between two of its busy-wait sleeps a second look would miss it.
      bool seen_waiting = false;
      while (!(seen_waiting = waiting()) && Clock::now() < deadline) std::this_thread::yield();
      ASSERT_TRUE(seen_waiting);
      ASSERT_EQ(::unlink((study + "-shm").c_str()), 0);
    }),
                 StudyError);
  }
  std::string line, output;
  while (annotator->read_line(line)) output += line + "\n";
  const int status = annotator->wait();
  ASSERT_TRUE(WIFEXITED(status)) << output;
  EXPECT_EQ(WEXITSTATUS(status), 1) << output;
  EXPECT_FALSE(saved_annotation_in(output)) << output;
  EXPECT_TRUE(contains(output, "-shm") && contains(output, "was deleted")) << output;
  // Programs started afterwards work on the study as usual.
  for (int contact = 20; contact < 25; ++contact) {
    const auto run = annotate(contact);
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  ASSERT_EQ(saved.size(), 10u);
  const auto check = run_pairlab("check " + study);
  EXPECT_EQ(check.exit_code, 0) << check.output;
  const Study reopened = Study::open(study, StudyAccess::ReadOnly);
  EXPECT_EQ(lost_annotations(reopened, {take}, saved), 0);
  for (const auto& version : reopened.annotation_history(reopened.find_take(take)->id)) {
    EXPECT_NE(version.contact_frame, 50) << "the refused version is in the study";
  }
}

TEST(FilesTouchedFromOutside, CopyOfAStudyInUseIsOneSnapshotAndFinishes) {
  ScratchDir dir("pairlab-outside-copy-in-use");
  const std::string source = simulated_study(dir, "s.pairlab", 20);
  // A station adds takes, one transaction each, all the while the copies run.
  PairlabProcess writer({"simulate", source, "--direct", "--threads", "1"},
                        PairlabProcess::Stream::Both);
  ASSERT_TRUE(writer.started());
  int copies = 0;
  for (; copies < 3; ++copies) {
    const std::string copy = dir / ("copy" + std::to_string(copies) + ".pairlab");
    const auto run = run_pairlab("copy " + source + " " + copy);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_TRUE(contains(run.output, "compared equal to one snapshot")) << run.output;
    const auto check = run_pairlab("check " + copy);
    EXPECT_EQ(check.exit_code, 0) << check.output;
    // One snapshot: every simulated take came with its truth annotation in one transaction,
    // so a copy has exactly as many of each.
    const Study copied = Study::open(copy, StudyAccess::ReadOnly);
    std::size_t versions = 0;
    for (const auto& take : copied.takes()) versions += copied.annotation_history(take.id).size();
    EXPECT_EQ(versions, copied.takes().size());
    EXPECT_GE(copied.takes().size(), 20u);
  }
  writer.send(SIGKILL);
  writer.wait();
}

TEST(FilesTouchedFromOutside, CopyKilledAtAnyMomentIsFinishedByRunningItAgain) {
  ScratchDir dir("pairlab-outside-copy-killed");
  const std::string source = simulated_study(dir, "s.pairlab", 60);
  const auto rows = study_rows(StudyLocation::parse(source));
  for (const int after_ms : {0, 5, 20, 60, 120, 200}) {
    const std::string copy = dir / ("copy" + std::to_string(after_ms) + ".pairlab");
    {
      PairlabProcess copier({"copy", source, copy}, PairlabProcess::Stream::Both);
      ASSERT_TRUE(copier.started());
      std::this_thread::sleep_for(std::chrono::milliseconds(after_ms));  // the moment is the point
      copier.send(SIGKILL);
      copier.wait();
    }
    // Nothing that looks like a study is at the name unless it is whole.
    if (std::filesystem::exists(copy)) {
      EXPECT_EQ(study_rows(StudyLocation::parse(copy)), rows) << "killed after " << after_ms;
    }
    const auto again = run_pairlab("copy " + source + " " + copy);
    ASSERT_EQ(again.exit_code, 0) << "killed after " << after_ms << " ms: " << again.output;
    EXPECT_EQ(study_rows(StudyLocation::parse(copy)), rows);
    EXPECT_TRUE(
        files_starting(dir.path(), "copy" + std::to_string(after_ms) + ".pairlab.partial").empty())
        << "a killed copy's partial stayed behind";
  }
}

TEST(FilesTouchedFromOutside, CopyOfADamagedStudySaysTheSourceIsDamaged) {
  ScratchDir dir("pairlab-outside-copy-damaged");
  const std::string source = simulated_study(dir, "s.pairlab", 20);
  {
    // Junk over a page in the middle of the file, as a failing disk leaves it.
    std::fstream file(source, std::ios::in | std::ios::out | std::ios::binary);
    const auto pages = static_cast<long long>(std::filesystem::file_size(source) / 4096);
    file.seekp((pages / 2) * 4096);
    const std::string junk(4096, '\x5a');
    file.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  const auto run = run_pairlab("copy " + source + " " + (dir / "copy.pairlab"));
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_TRUE(contains(run.output, "is damaged")) << run.output;
  EXPECT_TRUE(contains(run.output, "pairlab check " + source)) << run.output;
  EXPECT_FALSE(contains(run.output, "run the same copy again")) << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "copy.pairlab"));
}

TEST(FilesTouchedFromOutside, BackupAndCopyOfAPrivateStudyStayPrivate) {
  ScratchDir dir("pairlab-outside-private");
  const std::string source = simulated_study(dir, "s.pairlab", 3);
  ASSERT_EQ(::chmod(source.c_str(), 0600), 0);
  for (const std::string command : {"backup", "copy"}) {
    const std::string copy = dir / (command + ".pairlab");
    const auto run = run_pairlab(command + " " + source + " " + copy);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_EQ(mode_of(copy), 0600u) << command;
    // In use, its -wal and -shm are as private as the file.
    PairlabProcess recorder(
        {"record", copy, "--cell", "10", "--duration", "20", "--virtual", "speed=1&depth=off"},
        PairlabProcess::Stream::Stdout);
    std::string line;
    while (recorder.read_line(line) && committed_in(line) < 5) {
    }
    EXPECT_EQ(mode_of(copy + "-wal"), 0600u) << command;
    EXPECT_EQ(mode_of(copy + "-shm"), 0600u) << command;
    recorder.send(SIGKILL);
    recorder.wait();
  }
}

TEST(FilesTouchedFromOutside, KilledSimulateOfANewStudyLeavesNothingAtItsName) {
  ScratchDir dir("pairlab-outside-simulate");
  const std::string study = dir / "new.pairlab";
  {
    PairlabProcess simulate({"simulate", study, "--takes", "400"}, PairlabProcess::Stream::Both);
    ASSERT_TRUE(simulate.started());
    // Killed once it is recording takes into the study it builds.
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    auto recording = [&] {
      for (const auto& name : files_starting(dir.path(), "new.pairlab.partial")) {
        // The -wal may go between the listing and the size (a checkpoint, a new partial).
        std::error_code gone;
        if (name.size() > 4 && name.compare(name.size() - 4, 4, "-wal") == 0 &&
            std::filesystem::file_size(dir.path() / name, gone) > 1000000 && !gone) {
          return true;
        }
      }
      return false;
    };
    while (!recording() && Clock::now() < deadline) std::this_thread::yield();
    ASSERT_FALSE(files_starting(dir.path(), "new.pairlab.partial").empty());
    simulate.send(SIGKILL);
    simulate.wait();
  }
  EXPECT_FALSE(std::filesystem::exists(study)) << "a half-made study at its final name";
  const auto again = run_pairlab("simulate " + study + " --takes 2 --direct");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(files_starting(dir.path(), "new.pairlab.partial").empty())
      << "the killed simulate's partial stayed behind";
  EXPECT_EQ(run_pairlab("check " + study).exit_code, 0);
}

TEST(FilesTouchedFromOutside, NextImportIntoANewStudyRemovesPartialsOfKilledOnesOnly) {
  ScratchDir dir("pairlab-outside-partials");
  const std::string source = simulated_study(dir, "s.pairlab", 2);
  ASSERT_EQ(run_pairlab("export " + source + " " + (dir / "csv")).exit_code, 0);
  // What a killed import leaves (a process that is gone), and one of a live process (this one).
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const std::string dead = dir / ("new.pairlab.partial-" + std::to_string(gone) + "-0-1");
  const std::string live = dir / ("new.pairlab.partial-" + std::to_string(::getpid()) + "-0-1");
  for (const std::string& path : {dead, dead + "-wal", dead + "-shm", live}) {
    std::ofstream(path) << "participant data";
  }
  const auto run = run_pairlab("import " + (dir / "new.pairlab") + " " + (dir / "csv"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_FALSE(std::filesystem::exists(dead));
  EXPECT_FALSE(std::filesystem::exists(dead + "-wal"));
  EXPECT_FALSE(std::filesystem::exists(dead + "-shm"));
  EXPECT_TRUE(std::filesystem::exists(live)) << "a running command's study was removed";
}

TEST(FilesTouchedFromOutside, SimulateDirectFillsAStudyAfterAnInterruptedTake) {
  ScratchDir dir("pairlab-outside-direct");
  const std::string study = simulated_study(dir, "s.pairlab", 2);
  const auto interrupted =
      run_pairlab("simulate " + study + " --takes 1 --virtual disconnect_after=20");
  ASSERT_NE(interrupted.exit_code, 0) << interrupted.output;
  const auto direct = run_pairlab("simulate " + study + " --takes 3 --direct");
  ASSERT_EQ(direct.exit_code, 0) << direct.output;
  const Study filled = Study::open(study, StudyAccess::ReadOnly);
  int complete = 0, stopped = 0;
  for (const auto& take : filled.takes()) {
    complete += take.status == TakeStatus::Complete;
    stopped += take.status == TakeStatus::Interrupted;
  }
  EXPECT_EQ(complete, 5);
  EXPECT_EQ(stopped, 1);
  EXPECT_EQ(run_pairlab("check " + study).exit_code, 0);
}

TEST(FilesTouchedFromOutside, DamageOnlyCheckSeesIsRefusedByWritersInCheckWords) {
  ScratchDir dir("pairlab-outside-damage");
  const std::string study = simulated_study(dir, "s.pairlab", 3);
  {
    // Bytes over one frame that SQLite's own check cannot see (what a tool that bypasses
    // PairLab, or a bad sector inside a frame, leaves).
    SQLite::Database db(study, SQLite::OPEN_READWRITE);
    db.exec("DROP TRIGGER frame_is_immutable");
    db.exec(
        "UPDATE frame SET blob = zeroblob(200) || substr(blob, 201) WHERE take_id = 1 AND "
        "idx = 7");
  }
  const auto check = run_pairlab("check " + study);
  ASSERT_EQ(check.exit_code, 1) << check.output;
  const std::string first = check.output.substr(0, check.output.find('\n'));
  ASSERT_TRUE(contains(first, "frame 7 of take 1")) << check.output;
  const std::string problem = first.substr(first.find(": ") + 2);
  const auto before = study_rows(StudyLocation::parse(study));
  const auto annotate =
      run_pairlab("annotate set " + study + " P01-P02-RR-high-r1-t1 --annotator ana --contact 5");
  EXPECT_EQ(annotate.exit_code, 1) << annotate.output;
  EXPECT_TRUE(contains(annotate.output, "is damaged (" + problem)) << annotate.output;
  EXPECT_FALSE(saved_annotation_in(annotate.output)) << annotate.output;
  EXPECT_TRUE(study_rows(StudyLocation::parse(study)) == before)
      << "a writer wrote into a damaged study";
}

}  // namespace
}  // namespace pairlab::testing
