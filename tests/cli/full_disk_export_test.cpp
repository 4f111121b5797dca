// Every export format against a full disk, through the real `pairlab`: exit 3 (the disk
// failed, docs/cli.md), one line naming the file that did not fit, nothing left beside the
// destination, no crash. The disk is made full without root or a small mount: the child runs with a
// file-size limit (RLIMIT_FSIZE, SIGXFSZ ignored), so its writes past the limit fail with EFBIG as
// they would with ENOSPC.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <thread>

#include "dataset/study.h"
#include "dataset/study_integrity.h"
#include "tests/cli/acknowledged_writes.h"
#include "tests/cli/run_pairlab.h"

namespace pairlab {
namespace {

namespace fs = std::filesystem;
using testing::lines;
using testing::run_pairlab;
using testing::ScratchDir;

// More than a study's -shm (32 KiB, which even a reader may extend), less than any file the
// exports below write.
constexpr rlim_t kFileLimit = 64 * 1024;

using LimitedRun = testing::Run;

// `pairlab arguments...` whose files may not grow beyond `limit` bytes.
LimitedRun run_with_file_limit(const std::vector<std::string>& arguments, rlim_t limit) {
  return testing::run_pairlab_prepared(arguments, [limit] {
    const rlimit rl{limit, limit};
    ::signal(SIGXFSZ, SIG_IGN);  // stays ignored across exec: writes fail with EFBIG
    return ::setrlimit(RLIMIT_FSIZE, &rl) == 0;
  });
}

// What is in `folder` besides a study's -wal and -shm (SQLite's, which any reader may leave).
std::vector<std::string> names_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename();
    const auto ends = [&](const char* end) {
      return name.size() > 4 && name.compare(name.size() - 4, 4, end) == 0;
    };
    if (!ends("-wal") && !ends("-shm")) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// Three simulated takes, and on each take 80 annotators' annotations so that every ELAN
// document is larger than the limit too.
void make_study(const std::string& study) {
  ASSERT_EQ(run_pairlab("simulate " + study + " --takes 3 --seed 5 --direct").exit_code, 0);
  Study s = Study::open(study);
  for (const Take& t : s.takes()) {
    for (int who = 0; who < 80; ++who) {
      Annotation a;
      a.take_id = t.id;
      a.annotator = "annotator" + std::to_string(who);
      a.contact_frame = 20 + who % 10;
      a.hand_a = Hand::Right;
      a.hand_b = Hand::Left;
      a.trim_start = 2;
      a.trim_end = t.frame_count - 3;
      a.flags = kFlagOcclusion;
      a.accepted = true;
      s.add_annotation(a);
    }
  }
}

TEST(FullDiskExport, EveryFormatExitsThreeTheDiskFailedNamingTheFileAndLeavesNothing) {
  ScratchDir dir("pairlab-full-disk");
  const std::string study = dir / "s.pairlab";
  make_study(study);
  const auto before = names_in(dir.path());
  const std::map<std::string, std::string> first_file = {
      {"csv", "frames.csv"},  {"ntu", ".skeleton"}, {"bvh", ".bvh"}, {"c3d", ".c3d"},
      {"hdf5", "pairlab.h5"}, {"eaf", ".eaf"},      {"trc", ".trc"}};
  for (const auto& [format, file] : first_file) {
    const std::string out = dir / ("out-" + format);
    const LimitedRun run =
        run_with_file_limit({"export", study, out, "--format", format}, kFileLimit);
    ASSERT_TRUE(WIFEXITED(run.wait_status))
        << format << " died of signal " << WTERMSIG(run.wait_status) << ": " << run.output;
    EXPECT_EQ(WEXITSTATUS(run.wait_status), 3) << format << ": " << run.output;
    EXPECT_EQ(lines(run.output), 1) << format << ": " << run.output;
    EXPECT_EQ(run.output.rfind(
                  "pairlab: export to " + out + " failed and changed nothing there: writing ", 0),
              0u)
        << format << ": " << run.output;
    EXPECT_NE(run.output.find(file), std::string::npos) << format << ": " << run.output;
    EXPECT_NE(run.output.find("File too large"), std::string::npos) << format << ": " << run.output;
    EXPECT_NE(run.output.find("(the disk failed: "), std::string::npos)
        << format << ": " << run.output;
    EXPECT_EQ(names_in(dir.path()), before) << format << " left something beside " << out;
  }
  // The same exports with room to write succeed: the limit, not the study, refused them.
  for (const auto& [format, file] : first_file) {
    const auto run =
        run_pairlab("export " + study + " " + (dir / ("ok-" + format)) + " --format " + format);
    EXPECT_EQ(run.exit_code, 0) << format << ": " << run.output;
  }
}

// The torture test's full-disk station: while a take is recorded and two annotators save,
// exports keep running into a full disk. Each fails alone; nothing anyone was told was saved
// is lost, the study stays intact, and no export leaves anything behind.
TEST(FullDiskTorture, ExportsIntoAFullDiskBesideARecorderAndAnnotatorsLoseNothing) {
  ScratchDir dir("pairlab-full-disk-torture");
  const std::string study = dir / "day.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + study + " --takes 2 --seed 9 --direct").exit_code, 0);
  std::vector<std::string> keys;
  {
    Study s = Study::open(study, StudyAccess::ReadOnly);
    for (const auto& t : s.takes()) keys.push_back(t.key);
  }
  std::mutex mutex;
  std::vector<std::string> troubles;
  std::vector<testing::SavedAnnotation> saved;
  std::atomic<bool> recording{true};
  std::string recorded;
  std::thread recorder([&] {
    const auto run =
        run_pairlab("record " + study + " --cell 10 --duration 2 --virtual 'speed=1&depth=off'");
    std::lock_guard lock(mutex);
    recorded = run.output;
    if (run.exit_code != 0) troubles.push_back("record: " + run.output);
    recording = false;
  });
  std::vector<std::thread> others;
  for (int a = 0; a < 2; ++a) {
    others.emplace_back([&, a] {
      for (int i = 0; recording || i < 2; ++i) {
        const auto run = run_pairlab("annotate set " + study + " " + keys[(a + i) % keys.size()] +
                                     " --annotator ann" + std::to_string(a) + " --contact " +
                                     std::to_string(10 + i % 40));
        std::lock_guard lock(mutex);
        const auto acknowledged = testing::saved_annotation_in(run.output);
        if (run.exit_code == 0 && acknowledged) {
          saved.push_back(*acknowledged);
        } else {
          troubles.push_back("annotate set: " + run.output);
        }
      }
    });
  }
  int exports = 0;
  others.emplace_back([&] {
    const char* formats[] = {"csv", "ntu", "hdf5", "bvh", "c3d"};
    for (int i = 0; recording || i < 5; ++i) {
      const std::string format = formats[i % 5];
      const std::string out = dir / ("out-" + std::to_string(i));
      const LimitedRun run =
          run_with_file_limit({"export", study, out, "--format", format}, kFileLimit);
      std::lock_guard lock(mutex);
      ++exports;
      if (!WIFEXITED(run.wait_status) || WEXITSTATUS(run.wait_status) != 3 ||
          run.output.find("failed and changed nothing there") == std::string::npos ||
          fs::exists(out)) {
        troubles.push_back("export --format " + format + ": " + run.output);
      }
    }
  });
  recorder.join();
  for (auto& t : others) t.join();
  ASSERT_TRUE(troubles.empty()) << troubles.front();
  EXPECT_NE(recorded.find("complete"), std::string::npos) << recorded;
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"day.pairlab"});
  const StudyCheck check = check_study(study);
  EXPECT_TRUE(check.ok()) << (check.sqlite.empty() ? check.invariants.front()
                                                   : check.sqlite.front());
  Study s = Study::open(study, StudyAccess::ReadOnly);
  EXPECT_EQ(testing::lost_annotations(s, keys, saved), 0);
  std::printf("full-disk torture: %d exports refused, %zu annotation versions saved\n", exports,
              saved.size());
}

}  // namespace
}  // namespace pairlab
