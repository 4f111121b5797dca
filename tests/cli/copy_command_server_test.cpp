// `pairlab copy` between a file and a server, as a lab moves a study onto its server and
// back: real processes against the ctest fixture's cluster (postgresql.CopyCommandOnAServer.*).
// Lossless means the CSV export of each is the same, byte for byte; a copy killed halfway is
// finished by running the same command again.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <regex>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"
#include "tests/cli/server_cluster.h"

namespace pairlab {
namespace {

using test_support::PairlabProcess;
using testing::file_bytes;
using testing::run_pairlab;
using testing::ScratchDir;

// Every file of an export folder by name, with its bytes.
std::map<std::string, std::string> exported(const std::string& study, const std::string& folder) {
  const auto run = run_pairlab("export '" + study + "' " + folder + " --with-notes");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    files[entry.path().filename().string()] = file_bytes(entry.path());
  }
  return files;
}

class CopyCommandOnAServer : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string skip;
    cluster = testing::test_cluster(skip);
    if (!cluster) GTEST_SKIP() << skip;
    ::setenv("PGPASSFILE", cluster->pgpass.c_str(), 1);
    server = cluster->admin_study(schema);
  }
  void TearDown() override {
    if (cluster)
      testing::as_cluster_admin(*cluster, "DROP SCHEMA IF EXISTS " + schema + " CASCADE;");
  }

  ScratchDir dir{"pairlab-copy-server"};
  std::optional<testing::TestCluster> cluster;
  const std::string schema = "copy_" + std::to_string(::getpid());
  std::string server;
};

TEST_F(CopyCommandOnAServer, AFileCopiedToAServerAndBackExportsTheSame) {
  const std::string file = dir / "lab.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + file + " --takes 3 --direct").exit_code, 0);
  ASSERT_EQ(run_pairlab("annotate set " + file + " " +
                        Study::open(file, StudyAccess::ReadOnly).takes().front().key +
                        " --annotator ana --contact 12")
                .exit_code,
            0);
  const auto up = run_pairlab("copy " + file + " '" + server + "'");
  ASSERT_EQ(up.exit_code, 0) << up.output;
  EXPECT_NE(up.output.find("rows compared equal"), std::string::npos) << up.output;
  const std::string back = dir / "back.pairlab";
  const auto down = run_pairlab("copy '" + server + "' " + back);
  ASSERT_EQ(down.exit_code, 0) << down.output;

  const auto original = exported(file, dir / "original");
  ASSERT_TRUE(original.count("frames.csv")) << "the export has no frames";
  ASSERT_FALSE(original.at("annotations.csv").empty());
  EXPECT_EQ(exported(server, dir / "on-server"), original);
  EXPECT_EQ(exported(back, dir / "back"), original);
}

TEST_F(CopyCommandOnAServer, ACopyKilledHalfwayIsFinishedByRunningItAgain) {
  const std::string file = dir / "big.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + file + " --takes 24 --direct").exit_code, 0);
  {
    PairlabProcess copy({"copy", file, server}, PairlabProcess::Stream::Both);
    std::string line;
    while (copy.read_line(line) && line != "copying frame") {
    }
    ASSERT_EQ(line, "copying frame") << "the copy ended before its frames";
    copy.send(SIGKILL);
    copy.wait();
  }
  {
    Study half = Study::open(server, StudyAccess::ReadOnly);
    EXPECT_TRUE(half.setting("pairlab-copy/incomplete"))
        << "the killed copy is not marked unfinished";
  }
  const auto again = run_pairlab("copy " + file + " '" + server + "'");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(again.output, m, std::regex(R"((\d+) already there)")))
      << again.output;
  EXPECT_GT(std::stoll(m[1]), 0) << "nothing the first run copied was kept: " << again.output;
  EXPECT_FALSE(Study::open(server, StudyAccess::ReadOnly).setting("pairlab-copy/incomplete"));
  EXPECT_EQ(exported(server, dir / "on-server"), exported(file, dir / "original"));
}

}  // namespace
}  // namespace pairlab
