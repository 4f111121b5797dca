// `pairlab export` as a user meets it when things go wrong: a failed or killed export leaves
// the earlier export as it was and nothing that looks like a finished one; a link as the
// destination is refused; one take carries only its participants.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <map>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"

namespace pairlab {
namespace {

namespace fs = std::filesystem;
using testing::file_bytes;
using testing::run_pairlab;
using testing::ScratchDir;

std::map<std::string, std::string> folder_bytes(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(folder)) {
    files[e.path().filename().string()] = file_bytes(e.path());
  }
  return files;
}

// Everything in `dir` that is not one of `expected`.
std::vector<std::string> others_in(const fs::path& dir, const std::vector<std::string>& expected) {
  std::vector<std::string> others;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(expected.begin(), expected.end(), name) == expected.end()) {
      others.push_back(name);
    }
  }
  return others;
}

int lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

class ExportFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(run_pairlab("simulate " + study + " --takes 6 --seed 5").exit_code, 0);
    first_take = Study::open(study).takes().at(0).key;
    const auto first = run_pairlab("export " + study + " " + csv + " --take " + first_take);
    ASSERT_EQ(first.exit_code, 0) << first.output;
    before = folder_bytes(csv);
  }
  void expect_earlier_export_intact() {
    EXPECT_EQ(folder_bytes(csv), before) << "the earlier export changed";
  }
  // A killed export leaves its connection's -wal and -shm; SQLite deals with them.
  std::vector<std::string> expected() const {
    return {"s.pairlab", "s.pairlab-wal", "s.pairlab-shm", "csv"};
  }

  ScratchDir dir{"pairlab-cli-export"};
  std::string study = dir / "s.pairlab";
  std::string csv = dir / "csv";
  std::string first_take;
  std::map<std::string, std::string> before;
};

TEST_F(ExportFaults, AnExportThatCannotWriteLeavesTheEarlierExportAsItWas) {
  // A file-size limit makes the disk refuse frames.csv part way, as a full disk would.
  const std::string command = "sh -c \"trap '' XFSZ; ulimit -f 400; exec " +
                              testing::pairlab_program().string() + " export " + study + " " + csv +
                              "\" 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
    output.append(buffer, n);
  }
  const int status = ::pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status)) << output;
  EXPECT_EQ(WEXITSTATUS(status), 3) << output;  // the disk failed (docs/cli.md)
  EXPECT_EQ(lines(output), 1) << output;
  EXPECT_EQ(output.rfind("pairlab: export to " + csv + " failed and changed nothing there: ", 0),
            0u)
      << output;
  expect_earlier_export_intact();
  EXPECT_EQ(others_in(dir.path(), expected()), std::vector<std::string>{});
}

TEST_F(ExportFaults, AKilledExportLeavesTheEarlierExportAndNoFinishedLookingFolder) {
  const int watch = ::inotify_init1(IN_CLOEXEC);
  ASSERT_GE(watch, 0);
  ASSERT_GE(::inotify_add_watch(watch, dir.path().c_str(), IN_CREATE), 0);
  // The kill lands as soon as the export's work folder appears; a machine fast enough to
  // finish first gets another try (its export then replaced the first, so start over).
  bool killed = false;
  for (int attempt = 0; attempt < 5 && !killed; ++attempt) {
    test_support::PairlabProcess child({"export", study, csv},
                                       test_support::PairlabProcess::Stream::Both);
    ASSERT_TRUE(child.started());
    bool seen = false;
    while (!seen) {
      // Only a bound for an export that never makes its work folder (writes in place).
      pollfd ready{watch, POLLIN, 0};
      ASSERT_EQ(::poll(&ready, 1, 120000), 1) << "the export made no work folder beside " << csv;
      alignas(inotify_event) char events[4096];
      const ssize_t n = ::read(watch, events, sizeof events);
      ASSERT_GT(n, 0);
      for (char* at = events; at < events + n;) {
        const auto* event = reinterpret_cast<const inotify_event*>(at);
        if (event->len > 0 && std::string(event->name).rfind(".csv.incomplete-export-", 0) == 0) {
          seen = true;
        }
        at += sizeof(inotify_event) + event->len;
      }
    }
    child.send(SIGKILL);
    const int status = child.wait();
    killed = WIFSIGNALED(status);
    if (!killed) {
      ASSERT_EQ(run_pairlab("export " + study + " " + csv + " --take " + first_take).exit_code, 0);
      before = folder_bytes(csv);
    }
  }
  ::close(watch);
  ASSERT_TRUE(killed) << "every export finished before it could be killed";
  expect_earlier_export_intact();
  for (const auto& name : others_in(dir.path(), expected())) {
    EXPECT_EQ(name.rfind(".csv.incomplete-export-", 0), 0u) << name;
    // What the killed export wrote is not a folder import would take: takes.csv comes last.
    EXPECT_FALSE(fs::exists(dir.path() / name / "takes.csv")) << name;
  }
  // The next export finishes, replaces the earlier one, and clears what the killed one left.
  const auto next = run_pairlab("export " + study + " " + csv);
  ASSERT_EQ(next.exit_code, 0) << next.output;
  EXPECT_NE(folder_bytes(csv), before);
  EXPECT_EQ(others_in(dir.path(), expected()), std::vector<std::string>{});
}

TEST_F(ExportFaults, ALinkAsTheDestinationIsRefusedOnOneLine) {
  fs::create_directories(dir.path() / "elsewhere");
  fs::create_directory_symlink(dir.path() / "elsewhere", dir.path() / "link");
  const auto run = run_pairlab("export " + study + " " + (dir / "link"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.output, "pairlab: " + (dir / "link") +
                            " is a symbolic link; export writes only into a real folder (remove "
                            "the link or choose another folder)\n");
  EXPECT_TRUE(fs::is_empty(dir.path() / "elsewhere"));
}

TEST_F(ExportFaults, OneTakeCarriesOnlyItsTwoParticipantsAndNotesOnlyWhenAsked) {
  const std::string participants = before.at("participants.csv");
  EXPECT_EQ(lines(participants), 3) << participants;  // header and the take's two
  EXPECT_EQ(participants.rfind("code,height_m,handedness,consent_date\n", 0), 0u) << participants;
  const auto run = run_pairlab("export " + study + " " + (dir / "notes") + " --take " + first_take +
                               " --with-notes");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("2 participants with notes"), std::string::npos) << run.output;
  EXPECT_EQ(file_bytes(dir.path() / "notes" / "participants.csv")
                .rfind("code,height_m,handedness,consent_date,note\n", 0),
            0u);
}

}  // namespace
}  // namespace pairlab
