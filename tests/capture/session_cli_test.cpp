// `pairlab session` in a terminal: keys as stdin lines drive the same protocol as the studio.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "dataset/study.h"
#include "session_fixture.h"
#include "session_keys.h"

namespace pairlab::capture {
namespace {

using test_support::PairlabProcess;
using testing::read_until;
using testing::start_take;
using testing::StudyFixture;

std::string run(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return "popen failed";
  std::string output;
  char chunk[512];
  while (fgets(chunk, sizeof chunk, pipe)) output += chunk;
  const int status = pclose(pipe);
  return output + "\nexit " + std::to_string(WEXITSTATUS(status));
}

TEST(SessionCli, OperatorRecordsAndAcceptsATakeWithKeysOnStdin) {
  StudyFixture fx(2);
  PairlabProcess child(
      {"session", fx.path.string(), "--pairing", std::to_string(fx.pairing), "--uri",
       "pairlab-virtual://kinect/0?seed=4&depth=off", "--countdown", "0.2", "--duration", "0.5"},
      PairlabProcess::Stream::Both, {}, /*input=*/true);
  ASSERT_TRUE(child.started());
  std::string output;
  ASSERT_TRUE(read_until(child, "[preparing]", output)) << output;
  // Start (repeated while pre-flight is not green yet), then accept once the review is shown.
  ASSERT_TRUE(start_take(child, output)) << output;
  ASSERT_TRUE(read_until(child, "[review]", output)) << output;
  child.write_line("a");
  ASSERT_TRUE(read_until(child, "accepted take", output)) << output;
  child.write_line("q");
  child.close_input();
  for (std::string line; child.read_line(line);) output += line + "\n";
  const int status = child.wait();
  ASSERT_TRUE(WIFEXITED(status)) << output;
  EXPECT_EQ(WEXITSTATUS(status), 0) << output;
  EXPECT_NE(output.find("A P01 on the sensor's left"), std::string::npos) << output;
  Study study = Study::open(fx.path);
  EXPECT_EQ(study.plan_cell(fx.cells[0]).status, CellStatus::Accepted);
  EXPECT_EQ(study.plan_cell(fx.cells[1]).status, CellStatus::Pending);
  ASSERT_EQ(study.takes_of_cell(fx.cells[0]).size(), 1u);
  EXPECT_EQ(study.takes_of_cell(fx.cells[0])[0].status, TakeStatus::Complete);
}

TEST(SessionCli, UnknownPairingFailsNamingIt) {
  const char* build = std::getenv("PAIRLAB_BUILD_DIR");
  const std::string binary = std::string(build ? build : ".") + "/app/cli/pairlab";
  StudyFixture fx(1);
  const std::string output =
      run("echo q | " + binary + " session " + fx.path.string() + " --pairing 77 2>&1");
  EXPECT_NE(output.find("pairing 77"), std::string::npos) << output;
  EXPECT_NE(output.find("exit 1"), std::string::npos) << output;
}

}  // namespace
}  // namespace pairlab::capture
