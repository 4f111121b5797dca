// The annotate and clean commands as a user runs them: the real pairlab program on a real
// study file, including two processes writing at once.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "annotate/records.h"
#include "tests/annotate/study_fixture.h"
#include "tests/support/pairlab_process.h"

namespace pairlab::annotate {
namespace {

using CommandRun = test_support::ProgramRun;

CommandRun run(const std::string& arguments) {
  return test_support::run_pairlab(arguments);
}

class CliTest : public testing::StudyTest {
 protected:
  std::string study_arg() const { return "'" + study_path().string() + "'"; }
};

TEST_F(CliTest, AnnotateSetFromTheTerminalKeepsEveryVersion) {
  const Id take = add_take("T1");
  auto r = run("annotate set " + study_arg() +
               " T1 --annotator alice --contact 44 --hands RL --trim 5:80 --flag occlusion");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run("annotate set " + study_arg() + " T1 --annotator alice --contact 46 --accept");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("version 2"), std::string::npos) << r.output;
  const auto current = study().current_annotation(take, "alice");
  ASSERT_TRUE(current);
  EXPECT_EQ(current->contact_frame, 46);
  EXPECT_EQ(current->hand_b, Hand::Left);  // kept from version 1
  EXPECT_EQ(current->trim_end, 80);
  EXPECT_EQ(current->flags, kFlagOcclusion);
  EXPECT_EQ(current->accepted, true);
  r = run("annotate history " + study_arg() + " T1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("alice v2: contact_frame 44 -> 46; status - -> accepted"),
            std::string::npos)
      << r.output;
}

TEST_F(CliTest, BadInputFromANewUserIsRefusedAndWritesNothing) {
  const Id take = add_take("T1");
  testing::FistBump alone;
  alone.with_b = false;
  const Id solo = add_take("SOLO", alone);
  const std::string set = "annotate set " + study_arg() + " T1 --annotator alice ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {set + "--contact 500", "contact frame 500 is outside the take"},
      {set + "--hands RX", "unknown hand code 'X'"},
      {set + "--trim 60:20", "trim end 20 is before trim start 60"},
      {set + "--trim 10:200", "trim end 200 is outside the take"},
      {set + "--flag sticky", "unknown flag 'sticky'"},
      {"annotate set " + study_arg() + " T9 --annotator alice --contact 3", "no take 'T9'"},
      {"annotate set " + study_arg() + " T1 --annotator suggested --contact 3", "reserved"},
      {"clean " + study_arg() + " SOLO swap --annotator alice", "only one person"},
      {"clean " + study_arg() + " T1 trim 50:10 --annotator alice", "before start"},
      {"clean " + study_arg() + " T1 smooth --window 4 --annotator alice", "window"},
  };
  for (const auto& [arguments, words] : cases) {
    const CommandRun r = run(arguments);
    EXPECT_EQ(r.exit_code, 1) << arguments << "\n" << r.output;
    EXPECT_EQ(r.output.rfind("pairlab: ", 0), 0u) << r.output;
    EXPECT_NE(r.output.find(words), std::string::npos) << arguments << "\n" << r.output;
  }
  EXPECT_EQ(rows(take), 0u);
  EXPECT_EQ(rows(solo), 0u);
}

TEST_F(CliTest, SuggestThenCompareWithAnAnnotator) {
  for (int k = 0; k < 4; ++k) {
    testing::FistBump spec;
    spec.contact = 40 + k;
    spec.hand_a = k % 2 ? Hand::Left : Hand::Right;
    add_take("T" + std::to_string(k), spec);
  }
  auto r = run("annotate suggest " + study_arg());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4 takes, 4 new suggestions"), std::string::npos) << r.output;
  r = run("annotate suggest " + study_arg());
  EXPECT_NE(r.output.find("4 takes, 0 new suggestions"), std::string::npos) << r.output;
  // alice agrees on T0..T2 and moves T3's contact 6 frames and its hand of A.
  for (int k = 0; k < 4; ++k) {
    const std::string hands = k == 3 ? "RR" : (k % 2 ? "LR" : "RR");
    const int contact = 40 + k + (k == 3 ? 6 : 0);
    r = run("annotate set " + study_arg() + " T" + std::to_string(k) +
            " --annotator alice --contact " + std::to_string(contact) + " --hands " + hands);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  r = run("annotate agreement " + study_arg() + " --annotators suggested,alice");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("takes annotated by both: 4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("within +-2 frames 75.0%"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 takes to adjudicate"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("hand of A L vs R"), std::string::npos) << r.output;
  r = run("annotate adjudicate " + study_arg() + " T3 --from alice --by carol --accept");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto adjudicated = study().adjudicated_annotation(study().find_take("T3")->id);
  ASSERT_TRUE(adjudicated);
  EXPECT_EQ(adjudicated->contact_frame, 49);
  r = run("annotate agreement " + study_arg() + " --annotators suggested,nobody");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no annotations by 'nobody'"), std::string::npos) << r.output;
}

TEST_F(CliTest, CleanCommandsBuildARecipeAndUndoKeepsHistory) {
  const Id take = add_take("T1");
  for (const std::string op : {"swap", "trim 10:69", "fill-gaps --max-gap 4",
                               "smooth --filter one-euro --beta 0.3", "mirror --plane-x 0.1"}) {
    const CommandRun r = run("clean " + study_arg() + " T1 " + op + " --annotator alice");
    ASSERT_EQ(r.exit_code, 0) << op << "\n" << r.output;
  }
  EXPECT_EQ(study().cleaning_steps(take).size(), 5u);
  CommandRun r = run("clean " + study_arg() + " T1 undo 2 --annotator bob");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run("clean " + study_arg() + " T1 list");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4 steps in force, 90 of 90 frames after cleaning"), std::string::npos)
      << r.output;
  EXPECT_EQ(study().cleaning_history(take).size(), 6u);
}

TEST_F(CliTest, CleanEveryTakeAddsTheStepToEveryRecipeAtOnce) {
  const std::vector<Id> takes = {add_take("T1"), add_take("T2"), add_take("T3")};
  const CommandRun r =
      run("clean " + study_arg() + " --every-take fill-gaps --max-gap 30 --annotator alice");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("to the recipes of 3 takes"), std::string::npos) << r.output;
  for (Id take : takes) {
    const auto steps = study().cleaning_steps(take);
    ASSERT_EQ(steps.size(), 1u);
    EXPECT_EQ(steps[0].operation, "fill-gaps");
    EXPECT_EQ(steps[0].annotator, "alice");
  }
}

TEST_F(CliTest, CleanEveryTakeIsRefusedWholeWhenOneTakeCannotTakeTheStep) {
  const Id take = add_take("T1");
  testing::FistBump alone;
  alone.with_b = false;
  const Id solo = add_take("SOLO", alone);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--every-take swap --annotator alice", "take SOLO"},
      {"--every-take undo 1 --annotator alice", "works on one take's recipe"},
      {"--every-take list", "works on one take's recipe"},
      {"T1 --every-take swap --annotator alice", "not both"},
      {"swap --annotator alice", "name a take"},
  };
  for (const auto& [arguments, words] : cases) {
    const CommandRun r = run("clean " + study_arg() + " " + arguments);
    EXPECT_EQ(r.exit_code, 1) << arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(words), std::string::npos) << arguments << "\n" << r.output;
  }
  EXPECT_TRUE(study().cleaning_steps(take).empty()) << "the two-person take was not swapped alone";
  EXPECT_TRUE(study().cleaning_history(solo).empty());
}

// The studio and a terminal on one study: every save of both lands, none fails as locked.
TEST_F(CliTest, TwoProcessesAnnotatingAtOnceLoseNoEdit) {
  const Id take = add_take("T1");
  const int rounds = 15;
  auto loop = [&](const std::string& who, std::vector<CommandRun>* results) {
    for (int i = 0; i < rounds; ++i) {
      results->push_back(run("annotate set " + study_arg() + " T1 --annotator " + who +
                             " --contact " + std::to_string(i) + " --note round" +
                             std::to_string(i)));
    }
  };
  std::vector<CommandRun> first, second;
  std::thread one(loop, "terminal1", &first);
  std::thread two(loop, "terminal2", &second);
  // Meanwhile this process writes too, through its own connection.
  for (int i = 0; i < rounds; ++i) {
    Annotation a;
    a.take_id = take;
    a.annotator = "studio";
    a.contact_frame = 50 + i;
    save_annotation(study(), a);
  }
  one.join();
  two.join();
  for (const auto* results : {&first, &second}) {
    for (const CommandRun& r : *results) {
      EXPECT_EQ(r.exit_code, 0) << r.output;
      EXPECT_EQ(r.output.find("locked"), std::string::npos) << r.output;
    }
  }
  const auto history = study().annotation_history(take);
  ASSERT_EQ(history.size(), 3u * rounds);
  for (const std::string who : {"terminal1", "terminal2", "studio"}) {
    std::vector<int> contacts;
    for (const auto& a : history) {
      if (a.annotator == who) contacts.push_back(*a.contact_frame);
    }
    ASSERT_EQ(contacts.size(), static_cast<std::size_t>(rounds)) << who;
    for (int i = 0; i < rounds; ++i) {
      EXPECT_EQ(contacts[i], (who == "studio" ? 50 : 0) + i) << who;
    }
    EXPECT_EQ(study().current_annotation(take, who)->version, rounds) << who;
  }
}

}  // namespace
}  // namespace pairlab::annotate
