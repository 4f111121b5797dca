// The named cases of issue 27 ("numbers read by library defaults" and "smaller"), each through
// the real program: what a hostile tester typed, refused on one line naming the flag and the
// value, the study byte for byte what it was; stored names printed so a terminal cannot misread
// them.
#include <gtest/gtest.h>
#include <pwd.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"
#include "tests/support/simulated_study.h"

namespace pairlab {
namespace {

using testing::file_bytes;
using testing::run_pairlab;
using testing::ScratchDir;

struct HostileStudy {
  explicit HostileStudy(const std::string& name) : dir(name) {
    Study s = Study::create(path, StudyInfo{});
    test_support::add_simulated_takes(s, 2, 3);
    key = s.takes().front().key;
    take_id = s.takes().front().id;
  }
  ScratchDir dir;
  std::string path = dir / "s.pairlab";
  std::string key;
  Id take_id = 0;
  // Only what people saved: the simulator's ground truth is left out.
  std::size_t annotations() const {
    std::size_t n = 0;
    for (const auto& a : Study::open(path).annotation_history(take_id)) {
      n += a.annotator != kSimulatorAnnotator;
    }
    return n;
  }
};

void expect_one_line(const testing::Run& r, int code, const std::vector<std::string>& words) {
  EXPECT_EQ(r.exit_code, code) << r.output;
  EXPECT_EQ(testing::lines(r.output), 1) << r.output;
  EXPECT_EQ(r.output.rfind("pairlab: ", 0), 0u) << r.output;
  for (const auto& w : words)
    EXPECT_NE(r.output.find(w), std::string::npos) << w << " in " << r.output;
}

TEST(HostileFlags, AnnotateSetContact010IsRefusedNotSavedAsContact8) {
  HostileStudy s("pairlab-hostile-contact");
  const std::string before = file_bytes(s.path);
  expect_one_line(
      run_pairlab("annotate set " + s.path + " " + s.key + " --annotator alice --contact 010"), 2,
      {"--contact", "'010'", "leading zero"});
  EXPECT_EQ(file_bytes(s.path), before);
  EXPECT_EQ(s.annotations(), 0u);
}

TEST(HostileFlags, LeadingZerosOnTheIssuesIntegerFlagsAreRefusedNotReadAsOctal) {
  HostileStudy s("pairlab-hostile-octal");
  const std::string before = file_bytes(s.path);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"record " + s.path + " --cell 010", "--cell"},
      {"split " + s.path + " --seed 010", "--seed"},
      {"simulate " + s.path + " --takes 010", "--takes"},
      {"train " + s.path + " --epochs 010", "--epochs"},
      {"crossval " + s.path + " --folds 010", "--folds"},
      {"clean " + s.path + " " + s.key + " --annotator a fill-gaps --max-gap 010", "--max-gap"},
      {"session " + s.path + " --pairing 010", "--pairing"},
      {"live " + s.path + " --model 1 --cell 010", "--cell"},
      {"live " + s.path + " --model 1 --hwm 010", "--hwm"},
      {"live " + s.path + " --model 1 --body 010", "--body"},
  };
  for (const auto& [command, flag] : cases) {
    expect_one_line(run_pairlab(command), 2, {flag, "'010'"});
  }
  EXPECT_EQ(file_bytes(s.path), before);
}

TEST(HostileFlags, HexNanAndEmptyValuesAreRefusedWhereTheyRanOrRecorded) {
  HostileStudy s("pairlab-hostile-hex");
  const std::string before = file_bytes(s.path);
  expect_one_line(run_pairlab("record " + s.path + " --cell 1 --duration 0x10"), 2,
                  {"--duration", "'0x10'", "hexadecimal"});
  // Ran for ever before.
  expect_one_line(run_pairlab("live " + s.path + " --model 1 --duration nan"), 2,
                  {"--duration", "'nan'"});
  for (const char* flag : {"--cell", "--hwm", "--body", "--wait-subscribers"}) {
    expect_one_line(run_pairlab("live " + s.path + " --model 1 " + flag + " ''"), 2, {flag, "''"});
    expect_one_line(run_pairlab("live " + s.path + " --model 1 " + flag + " -1"), 2,
                    {flag, "'-1'"});
  }
  EXPECT_EQ(file_bytes(s.path), before);
}

TEST(HostileFlags, ATakeIdThatIsNoWholeNumberNamesNoTake) {
  HostileStudy s("pairlab-hostile-take-id");
  const std::string before = file_bytes(s.path);
  // stoll read these as take 5 and take 1.
  expect_one_line(run_pairlab("generate " + s.path + " --model 1 --take 5abc"), 1,
                  {"no take '5abc'"});
  expect_one_line(run_pairlab("generate " + s.path + " --model 1 --take 1e30"), 1,
                  {"no take '1e30'"});
  expect_one_line(run_pairlab("annotate set " + s.path + " 01 --annotator alice --contact 3"), 1,
                  {"no take '01'", "leading zero"});
  EXPECT_EQ(file_bytes(s.path), before);
}

TEST(HostileFlags, NumbersInsideTextFlagsFollowTheSameRule) {
  HostileStudy s("pairlab-hostile-text-numbers");
  const std::string before = file_bytes(s.path);
  expect_one_line(
      run_pairlab("annotate set " + s.path + " " + s.key + " --annotator alice --trim 010:20"), 1,
      {"trim", "'010'"});
  expect_one_line(run_pairlab("clean " + s.path + " " + s.key + " trim 5:0x20 --annotator alice"),
                  1, {"'0x20'", "hexadecimal"});
  expect_one_line(run_pairlab("crossval " + s.path + " --train-sizes 9,010"), 2,
                  {"--train-sizes", "'010'"});
  EXPECT_EQ(file_bytes(s.path), before);
  EXPECT_EQ(s.annotations(), 0u);
}

TEST(HostileFlags, VirtualKinectOptionsFollowTheRuleAndRecordNothing) {
  ScratchDir dir("pairlab-hostile-virtual");
  const std::string path = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + path + " --takes 1").exit_code, 0);
  const std::size_t takes = Study::open(path, StudyAccess::ReadOnly).takes().size();
  for (const char* option : {"speed=0x1", "disconnect_after=010", "speed=nan"}) {
    const auto r = run_pairlab("record " + path + " --cell 2 --virtual " + option);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(option), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("not a"), std::string::npos) << r.output;
  }
  EXPECT_EQ(Study::open(path, StudyAccess::ReadOnly).takes().size(), takes);
}

TEST(HostileNames, StoredNamesAndNotesWithEscapesArePrintedEscaped) {
  ScratchDir dir("pairlab-hostile-names");
  const std::string path = dir / "s.pairlab";
  {
    StudyInfo info;
    info.name = "lab\x1b[2J\nfake line";
    Study s = Study::create(path, info);
    test_support::add_simulated_takes(s, 2, 3);
    Participant p = s.participants().front();
    p.note = "moved\x1b[31m\rlike this";
    s.update_participant(p);
  }
  const auto split = run_pairlab("split " + path + " --name $'main\\x1b[2J'");
  for (const auto& r : {run_pairlab("info " + path), run_pairlab("participants list " + path),
                        split, run_pairlab("split " + path + " --list")}) {
    EXPECT_EQ(r.output.find('\x1b'), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find('\r'), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("\nfake line"), std::string::npos) << r.output;
  }
  EXPECT_NE(run_pairlab("info " + path).output.find("lab\\x1b[2J\\x0afake line"),
            std::string::npos);
  EXPECT_NE(run_pairlab("participants list " + path).output.find("moved\\x1b[31m\\x0dlike"),
            std::string::npos);
}

TEST(HostileNames, TheAnnotatorNameSimulatorIsReservedWhateverItsCase) {
  HostileStudy s("pairlab-hostile-simulator");
  const std::string before = file_bytes(s.path);
  for (const char* name : {"Simulator", "SIMULATOR", "Suggested"}) {
    expect_one_line(run_pairlab("annotate set " + s.path + " " + s.key + " --annotator " + name +
                                " --contact 3"),
                    1, {"reserved"});
  }
  EXPECT_EQ(file_bytes(s.path), before);
}

TEST(HostileNames, ATakeKeyOutsideTheNamingRuleIsRefused) {
  ScratchDir dir("pairlab-hostile-take-key");
  Study s = Study::create(dir / "s.pairlab", StudyInfo{});
  test_support::add_simulated_takes(s, 1, 3);
  Take take = s.takes().front();
  // A '/' and spaces are fine (exports map them to '_'); a newline or 300 characters are not.
  for (const std::string& key :
       {std::string("a\nb"), std::string(300, 'k'), std::string(" T9"), std::string("T9\x1b[2J")}) {
    take.key = key;
    EXPECT_THROW(s.begin_take(take), StudyError) << key;
  }
  EXPECT_EQ(s.takes().size(), 1u);
  take.key = "T9 odd/key";
  EXPECT_NO_THROW(s.begin_take(take));
}

TEST(HostileCommands, AnUnknownCommandWithHelpIsAnErrorNotTheRootHelp) {
  expect_one_line(run_pairlab("NOSUCH --help"), 2, {"unknown command 'NOSUCH'"});
  expect_one_line(run_pairlab("annotate NOSUCH --help"), 2,
                  {"unknown command 'NOSUCH' of 'annotate'"});
  const auto help = run_pairlab("annotate --help");
  EXPECT_EQ(help.exit_code, 0) << help.output;
  EXPECT_NE(help.output.find("adjudicate"), std::string::npos);
}

// A study path that is a link to nothing: `info` and `init` say the same thing of it (before,
// info advised `pairlab init`, which then said the file already exists).
TEST(HostileCommands, ADanglingLinkGetsTheSameAdviceFromEveryCommand) {
  ScratchDir dir("pairlab-hostile-dangling");
  const std::string link = dir / "s.pairlab";
  const std::string gone = dir / "gone.pairlab";
  std::filesystem::create_symlink(gone, link);
  for (const std::string command : {"info", "init", "participants list", "check"}) {
    expect_one_line(
        run_pairlab(command + " " + link), 1,
        {"is a symbolic link to '" + gone + "', which does not exist", "remove the link"});
  }
  EXPECT_FALSE(std::filesystem::exists(gone));
  EXPECT_TRUE(std::filesystem::is_symlink(link));
}

TEST(HostileCommands, TrainWithASplitThatIsNotThereIsOneLine) {
  HostileStudy s("pairlab-hostile-train-split");
  expect_one_line(run_pairlab("train " + s.path + " --split nosuch"), 1,
                  {"no split named 'nosuch'"});
}

// A child that cannot write the study's folder: as root (where permissions do not bind) it runs
// as `nobody`; otherwise the folder is made read-only for the run.
testing::Run as_reader(const std::filesystem::path& folder, const std::vector<std::string>& args) {
  testing::Run r;
  const bool root = ::geteuid() == 0;
  ::chmod(folder.c_str(), root ? 0755 : 0555);
  const passwd* nobody = ::getpwnam("nobody");
  const uid_t uid = nobody ? nobody->pw_uid : 0;
  const gid_t gid = nobody ? nobody->pw_gid : 0;
  r = testing::run_pairlab_prepared(args, [root, nobody, uid, gid] {
    return !root || (nobody && ::setgid(gid) == 0 && ::setuid(uid) == 0);
  });
  ::chmod(folder.c_str(), 0755);
  return r;
}

TEST(HostileCommands, SplitListWorksOnReadOnlyMedia) {
  HostileStudy s("pairlab-hostile-split-list");
  ::chmod(s.path.c_str(), 0644);
  const std::string before = file_bytes(s.path);
  const auto r = as_reader(s.dir.path(), {"split", s.path, "--list"});
  ASSERT_NE(r.exit_code, 126) << "could not become nobody";
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("main "), std::string::npos) << r.output;
  EXPECT_EQ(file_bytes(s.path), before);
}

}  // namespace
}  // namespace pairlab
