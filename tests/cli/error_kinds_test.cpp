// Each kind of failure (dataset/errors.h) through the real `pairlab`: its exit code and its
// words (docs/cli.md, "Exit codes"). The full disk is full_disk_export_test.cpp's; a lost server
// runs in the server run (ctest -R postgresql) with a cluster of the test's own.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"
#include "tests/cli/server_cluster.h"

namespace pairlab {
namespace {

using Clock = std::chrono::steady_clock;
using test_support::PairlabProcess;
using test_support::sleeping;
using testing::lines;
using testing::run_pairlab;
using testing::ScratchDir;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ErrorKinds, RefusedInputExitsOneAndAWrongCommandLineTwo) {
  ScratchDir dir("pairlab-error-kinds");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + study + " --takes 1 --direct").exit_code, 0);
  const auto refused = run_pairlab("info " + (dir / "none.pairlab"));
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_EQ(lines(refused.output), 1) << refused.output;
  // An export format or option the table does not have is the command line's fault.
  for (const char* wrong :
       {" --format fbx", " --format trc --units inch", " --format c3d --units m"}) {
    const auto run = run_pairlab("export " + study + " " + (dir / "out") + wrong);
    EXPECT_EQ(run.exit_code, 2) << wrong << ": " << run.output;
    EXPECT_EQ(lines(run.output), 1) << run.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

// A library's refusal of a flag's value is the command line's (exit 2, naming the flag);
// what it refuses of a file or of the study is the input's (exit 1). Neither writes anything.
TEST(ErrorKinds, ALibrarysRefusalOfAFlagIsTheCommandLinesAndOfAFileTheInputs) {
  ScratchDir dir("pairlab-error-kinds-flags");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + study + " --takes 1 --direct").exit_code, 0);
  const std::string before = testing::file_bytes(study);
  const std::string sweep = "sweep " + study + " --split main ";
  struct Refusal {
    std::string arguments;
    int exit_code;
    std::string words;
  };
  const std::string not_a_model = dir / "not-a-model.plm";
  std::ofstream(not_a_model) << "no model here\n";
  for (const Refusal& r : std::vector<Refusal>{
           {sweep + "--method nope --grid 'lr=1e-3'", 2, "--method: unknown method 'nope'"},
           {"train " + study + " --method nope", 2, "--method: unknown method 'nope'"},
           {"pretrain --cache --method nope", 2, "--method: unknown method 'nope'"},
           // Each value is fine alone; the point leaves no loss to train on (trainer/sweep.cpp).
           {sweep + "--method proposed --grid 'w_rel=0;w_abs=0'", 2, "--grid: "},
           // A key the method does not read, as its flag would be (app/cli/hyper_flags.h).
           {sweep + "--method vogt --grid 'w_abs=0,1'", 2, "--grid w_abs: not used by vogt"},
           {"train " + study + " --method vogt --hidden 8", 2, "--hidden: not used by vogt"},
           {sweep + "--method vogt --grid 'lr=1e-3' --labels truth", 1, "unknown labels 'truth'"},
           {"train " + study + " --split main --init-from " + not_a_model, 1,
            "--init-from " + not_a_model},
       }) {
    const auto run = run_pairlab(r.arguments);
    EXPECT_EQ(run.exit_code, r.exit_code) << r.arguments << ": " << run.output;
    EXPECT_EQ(lines(run.output), 1) << r.arguments << ": " << run.output;
    EXPECT_TRUE(contains(run.output, r.words)) << r.arguments << ": " << run.output;
  }
  EXPECT_EQ(testing::file_bytes(study), before);
}

// The virtual Kinect is software: options it refuses are the input's (exit 1, naming the key,
// or the configuration file and its line), not a device that failed.
TEST(ErrorKinds, AVirtualKinectOptionItRefusesIsRefusedInputNotAFailedDevice) {
  ScratchDir dir("pairlab-error-kinds-scenario");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + study + " --takes 1 --direct").exit_code, 0);
  const std::string before = testing::file_bytes(study);
  const std::string config = dir / "kinect.conf";
  std::ofstream(config) << "# the lab's\nspeed = fast\n";
  const std::string missing = dir / "no.conf";
  struct Refusal {
    std::vector<std::string> environment;
    std::string virtual_options;
    std::string words;
  };
  for (const Refusal& r : std::vector<Refusal>{
           {{}, "bogus=1", "bogus=1: unknown scenario key"},
           {{"PAIRLAB_VIRTUAL_KINECT_CONFIG=" + config}, "depth=off", config + ":2: speed=fast"},
           {{"PAIRLAB_VIRTUAL_KINECT_CONFIG=" + missing},
            "depth=off",
            missing + ": cannot read the virtual Kinect configuration"},
       }) {
    PairlabProcess record(
        {"record", study, "--cell", "3", "--duration", "1", "--virtual", r.virtual_options},
        PairlabProcess::Stream::Both, r.environment);
    ASSERT_TRUE(record.started());
    std::string line, output;
    while (record.read_line(line)) output += line + "\n";
    const int status = record.wait();
    ASSERT_TRUE(WIFEXITED(status)) << output;
    EXPECT_EQ(WEXITSTATUS(status), 1) << r.words << ": " << output;
    EXPECT_EQ(lines(output), 1) << output;
    EXPECT_TRUE(contains(output, r.words)) << output;
    EXPECT_FALSE(contains(output, "the device failed")) << output;
  }
  EXPECT_EQ(testing::file_bytes(study), before);
}

// A tracker that cannot be loaded is the device's failure (its driver), not the input's.
TEST(ErrorKinds, ADeviceWhoseTrackerCannotBeLoadedExitsFive) {
  ScratchDir dir("pairlab-error-kinds-device");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + study + " --takes 1 --direct").exit_code, 0);
  const std::string missing = dir / "no-nite-libNiTE2.so";
  PairlabProcess record(
      {"record", study, "--cell", "3", "--uri", "sensor://in-the-lab", "--duration", "1"},
      PairlabProcess::Stream::Both, {"PAIRLAB_NITE2_LIBRARY=" + missing});
  ASSERT_TRUE(record.started());
  std::string line, output;
  while (record.read_line(line)) output += line + "\n";
  const int status = record.wait();
  ASSERT_TRUE(WIFEXITED(status)) << output;
  EXPECT_EQ(WEXITSTATUS(status), 5) << output;
  EXPECT_EQ(lines(output), 1) << output;
  EXPECT_TRUE(contains(output, "(the device failed: ")) << output;
  EXPECT_EQ(Study::open(study, StudyAccess::ReadOnly).takes().size(), 1u);
}

// A sensor lost in the middle of `pairlab record` is the device's failure: the take is kept as
// interrupted with the frames it has, and the exit code says whose failure it was.
TEST(ErrorKinds, ADeviceLostWhileRecordingExitsFiveAndKeepsTheTakeInterrupted) {
  ScratchDir dir("pairlab-error-kinds-lost");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + study + " --takes 1 --direct").exit_code, 0);
  const auto run = run_pairlab("record " + study +
                               " --cell 3 --duration 30 --virtual 'disconnect_after=40&depth=off'");
  EXPECT_EQ(run.exit_code, 5) << run.output;
  EXPECT_TRUE(contains(run.output, "interrupted: device lost")) << run.output;
  EXPECT_TRUE(contains(run.output, "(the device failed: ")) << run.output;
  const Study s = Study::open(study, StudyAccess::ReadOnly);
  const auto takes = s.takes();
  ASSERT_EQ(takes.size(), 2u);
  EXPECT_EQ(takes.back().status, TakeStatus::Interrupted);
  EXPECT_GT(s.frame_count(takes.back().id), 0);
  EXPECT_LE(s.frame_count(takes.back().id), 40);
}

// A crash is PairLab's bug whatever the command: the one line names the version and asks for
// a report, and the process still ends by its signal (a core dump, a debugger see the crash).
// The crash is real to the program: SIGSEGV arrives while it waits for a study's lock.
TEST(ErrorKinds, ACrashSaysItIsABugNamingTheVersionAndAsksForAReport) {
  ScratchDir dir("pairlab-error-kinds-crash");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + study + " --takes 1 --direct").exit_code, 0);
  std::unique_ptr<PairlabProcess> waiter;
  {
    Study holder = Study::open(study);
    holder.transaction([&] {
      waiter = std::make_unique<PairlabProcess>(
          std::vector<std::string>{"participants", "add", study, "--code", "P77", "--height",
                                   "1.7"},
          PairlabProcess::Stream::Both);
      ASSERT_TRUE(waiter->started());
      const auto deadline = Clock::now() + std::chrono::seconds(60);
      bool seen_waiting = false;
      while (!(seen_waiting = sleeping(waiter->pid())) && Clock::now() < deadline) {
        std::this_thread::yield();
      }
      ASSERT_TRUE(seen_waiting);
      waiter->send(SIGSEGV);
    });
  }
  std::string line, output;
  while (waiter->read_line(line)) output += line + "\n";
  const int status = waiter->wait();
  ASSERT_TRUE(WIFSIGNALED(status)) << output;
  EXPECT_EQ(WTERMSIG(status), SIGSEGV);
  EXPECT_EQ(lines(output), 1) << output;
  // The version of the program that crashed, as `pairlab --version` says it.
  std::string version = run_pairlab("--version").output;
  while (!version.empty() && version.back() == '\n') version.pop_back();
  ASSERT_FALSE(version.empty());
  EXPECT_TRUE(contains(output, "pairlab: internal error in " + version + ": ")) << output;
  EXPECT_TRUE(contains(output, "please report it")) << output;
  EXPECT_FALSE(Study::open(study, StudyAccess::ReadOnly).find_participant("P77"));
}

// Runs as postgresql.ErrorKinds.* (the fixture tells whether the server programs exist).
TEST(ErrorKinds, ALostServerExitsFourNamingTheServerNotTheInput) {
  const char* server_run = std::getenv("PAIRLAB_TEST_POSTGRESQL");
  if (!server_run || !*server_run) GTEST_SKIP() << "runs in the server run (ctest -R postgresql)";
  testing::PrivateCluster server(PAIRLAB_TEST_SOURCE_DIR "/scripts/pg-cluster.sh");
  if (!server.unavailable().empty()) GTEST_SKIP() << server.unavailable();
  const auto& cluster = server.cluster();
  ::setenv("PGPASSFILE", cluster.pgpass.c_str(), 1);
  const std::string study = "'" + cluster.admin_study("lost") + "'";
  ASSERT_EQ(run_pairlab("init " + study).exit_code, 0);
  ASSERT_TRUE(server.stop());
  for (const std::string& command :
       {"info " + study, "participants add " + study + " --code P01 --height 1.7"}) {
    const auto run = run_pairlab(command);
    EXPECT_EQ(run.exit_code, 4) << command << ": " << run.output;
    EXPECT_EQ(lines(run.output), 1) << run.output;
    EXPECT_TRUE(contains(run.output, cluster.port)) << run.output;
    EXPECT_TRUE(contains(run.output, "the server failed")) << run.output;
  }
}

}  // namespace
}  // namespace pairlab
