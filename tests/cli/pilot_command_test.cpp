// A lab's pilot as a user runs it: `pairlab simulate --pilot`, `pairlab pretrain`, and
// `pairlab train --init-from` (docs/trainer.md, "Pretraining and fine-tuning").
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"
#include "tests/support/simulated_study.h"
#include "trainer/method.h"

namespace pairlab {
namespace {

using test_support::run_pairlab;

TEST(PilotCommands, SimulatePilotMakesAFewPairsOneHandCombinationAndADozenRepetitions) {
  testing::ScratchDir dir("pairlab-simulate-pilot");
  const std::string path = dir / "pilot.pairlab";
  // The virtual Kinect plays the simulator's own choreography only.
  auto r = run_pairlab("simulate " + path + " --pilot");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--direct"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(path));

  r = run_pairlab("simulate " + path + " --pilot --direct --pilot-pairs 2 --pilot-hands RL");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Study study = Study::open(path, StudyAccess::ReadOnly);
  EXPECT_EQ(study.participants().size(), 4u);
  const auto takes = study.takes();
  ASSERT_EQ(takes.size(), 24u);
  std::set<std::pair<Id, Id>> pairs;
  for (const Take& t : takes) {
    ASSERT_TRUE(t.hands);
    EXPECT_EQ(t.hands->code(), "RL");
    pairs.insert({t.participant_a, t.participant_b});
  }
  EXPECT_EQ(pairs.size(), 2u);
  EXPECT_EQ(study.setting("simulator.choreography").value_or(""), "pilot");
  // A pilot is made once; filling it again keeps its plan and choreography.
  r = run_pairlab("simulate " + path + " --pilot --direct");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("exists"), std::string::npos) << r.output;
  // A pilot option without --pilot is a usage error.
  r = run_pairlab("simulate " + (dir / "other.pairlab") + " --pilot-pairs 2 --direct");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST(PilotCommands, FineTuningFromAPretrainedBaseIsRefusedForAnotherMethodAndRecordedOtherwise) {
  testing::ScratchDir dir("pairlab-pretrain-fine-tune");
  const std::string path = dir / "lab.pairlab";
  {
    Study study = Study::create(path, StudyInfo{});
    test_support::add_simulated_takes(study, 12, 5);
  }
  const std::string base = dir / "base.plm";
  auto r = run_pairlab("pretrain " + base + " --like " + path +
                       " --method vogt --takes 6 --epochs 1 --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("vogt base model of layout kinect_v2"), std::string::npos) << r.output;
  // Not overwritten by accident.
  r = run_pairlab("pretrain " + base + " --like " + path + " --takes 6 --epochs 1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--replace"), std::string::npos) << r.output;

  r = run_pairlab("train " + path + " --split main --labels simulator --epochs 1 --init-from " +
                  base);  // the default method is the proposed one
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("pairlab: --init-from base.plm: a vogt model cannot start a proposed "
                          "run on split 'main' of lab.pairlab"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(testing::lines(r.output), 1) << r.output;  // the refusal, nothing before it
  EXPECT_TRUE(Study::open(path, StudyAccess::ReadOnly).runs().empty());

  // The bone-length term is the relative methods': asked of the conventional one, the command
  // line is wrong (HyperFlags.EveryFlagTheMethodDoesNotReadIsRefusedNamingTheMethodsThatDo).
  r = run_pairlab("train " + path + " --split main --labels simulator --method vogt --w-bone 0.1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--w-bone: not used by vogt"), std::string::npos) << r.output;
  // And the contact terms (trainer/contact_loss.h).
  r = run_pairlab("train " + path +
                  " --split main --labels simulator --method lstm-abs --w-contact-near 0.05");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--w-contact-near: not used by lstm-abs; only lstm-rel, proposed and "
                          "no-residual use it"),
            std::string::npos)
      << r.output;
  // So are kept bones; the refusal writes no run.
  r = run_pairlab("train " + path +
                  " --split main --labels simulator --method vogt --keep-bones on --epochs 1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--keep-bones: not used by vogt"), std::string::npos) << r.output;
  EXPECT_TRUE(Study::open(path, StudyAccess::ReadOnly).runs().empty());

  r = run_pairlab("train " + path +
                  " --split main --labels simulator --method vogt --epochs 1 --init-from " + base);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("base model: base.plm (sha256:"), std::string::npos) << r.output;
  r = run_pairlab("report " + path + " --split main");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("from base.plm (sha256:"), std::string::npos) << r.output;
  r = run_pairlab("eval " + path + " --run 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("base model base.plm (sha256:"), std::string::npos) << r.output;
}

// A study of 12 simulated takes in `dir`, its path.
std::string lab_of_twelve_takes(const testing::ScratchDir& dir) {
  const std::string path = dir / "lab.pairlab";
  Study study = Study::create(path, StudyInfo{});
  test_support::add_simulated_takes(study, 12, 5);
  return path;
}

TEST(PilotCommands, TrainKeepsTheStartPosesBonesByDefaultAndKeepBonesOffTurnsItOff) {
  testing::ScratchDir dir("pairlab-keep-bones");
  const std::string path = lab_of_twelve_takes(dir);
  const std::string train = "train " + path + " --split main --labels simulator --epochs 1 ";
  ASSERT_EQ(run_pairlab(train + "--seed 1").exit_code, 0);
  ASSERT_EQ(run_pairlab(train + "--seed 2 --keep-bones off").exit_code, 0);
  ASSERT_EQ(run_pairlab(train + "--seed 3 --method vogt").exit_code, 0);
  const auto runs = Study::open(path, StudyAccess::ReadOnly).runs();
  ASSERT_EQ(runs.size(), 3u);
  const auto keeps = [](const TrainingRun& run) {
    return run.hyperparameters.find("\"keep_bones\":true") != std::string::npos;
  };
  EXPECT_TRUE(keeps(runs[0])) << runs[0].hyperparameters;
  EXPECT_FALSE(keeps(runs[1])) << runs[1].hyperparameters;
  EXPECT_FALSE(keeps(runs[2])) << runs[2].hyperparameters;  // absolute positions: nothing to keep
}

// A flag given is meant at any size of study: the study-size rule decides only the fields left
// to it (augmentation, clip repetition, the contact terms), and the run stores what it used and
// what was given.
TEST(PilotCommands, AFlagGivenHoldsAtAnyStudySizeAndTheRunStoresWhatItUsed) {
  testing::ScratchDir dir("pairlab-given-flags");
  const std::string path = lab_of_twelve_takes(dir);
  const std::string train = "train " + path + " --split main --labels simulator --epochs 1 ";
  // --small-data-takes 2: this study's training takes count as many (a large study).
  const std::string large = "--small-data-takes 2 ";
  for (const std::string& flags :
       {large + "--seed 1", large + "--seed 2 --augment on --w-contact 0.3",
        std::string("--seed 3 --augment off --w-contact 0"), std::string("--seed 4")}) {
    const auto r = run_pairlab(train + flags);
    ASSERT_EQ(r.exit_code, 0) << flags << "\n" << r.output;
  }
  const auto runs = Study::open(path, StudyAccess::ReadOnly).runs();
  ASSERT_EQ(runs.size(), 4u);
  std::vector<nlohmann::json> used;
  for (const auto& run : runs) used.push_back(nlohmann::json::parse(run.hyperparameters));
  const auto defaults = trainer::default_hyperparameters(trainer::method_from_code("proposed"));
  const auto given = [](const nlohmann::json& j) {
    return j.value("given", std::vector<std::string>{});
  };
  // Large, nothing asked: the large study's values.
  EXPECT_EQ(used[0]["augment"], false) << used[0];
  EXPECT_EQ(used[0]["epoch_clips"], 0) << used[0];
  EXPECT_EQ(given(used[0]), (std::vector<std::string>{"epochs", "seed", "small_data_takes"}));
  // Large, augmentation and the timing term asked for: kept; clip repetition left: off.
  EXPECT_EQ(used[1]["augment"], true) << used[1];
  EXPECT_EQ(used[1]["w_contact"], 0.3) << used[1];
  EXPECT_EQ(used[1]["epoch_clips"], 0) << used[1];
  EXPECT_EQ(given(used[1]), (std::vector<std::string>{"augment", "epochs", "seed",
                                                      "small_data_takes", "w_contact"}));
  // Small, switched off by hand: off, the rest the small study's.
  EXPECT_EQ(used[2]["augment"], false) << used[2];
  EXPECT_FALSE(used[2].contains("w_contact")) << used[2];  // 0, the value stored only when set
  EXPECT_EQ(used[2]["epoch_clips"], defaults.epoch_clips) << used[2];
  // Small, nothing asked: the defaults as they are.
  EXPECT_EQ(used[3]["augment"], defaults.augment) << used[3];
  EXPECT_EQ(used[3].value("w_contact", 0.0), defaults.w_contact) << used[3];
  EXPECT_EQ(given(used[3]), (std::vector<std::string>{"epochs", "seed"}));
}

// `--hyper JSON` is typed as flags are: its keys hold at any study size, and the fields it does
// not name keep the method's defaults (kept bones, the small-study rule), not the bare struct's.
TEST(PilotCommands, TheKeysOfHyperJsonAreGivenAndTheRestKeepTheMethodsDefaults) {
  testing::ScratchDir dir("pairlab-given-json");
  const std::string path = lab_of_twelve_takes(dir);
  const auto r = run_pairlab("train " + path +
                             " --split main --labels simulator --epochs 1 --hyper "
                             "'{\"small_data_takes\": 2, \"augment\": true, \"w_contact\": 0.3}'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto runs = Study::open(path, StudyAccess::ReadOnly).runs();
  ASSERT_EQ(runs.size(), 1u);
  const auto used = nlohmann::json::parse(runs[0].hyperparameters);
  // A large study for the rule, yet augmentation and the timing term as the JSON asked.
  EXPECT_EQ(used["augment"], true) << used;
  EXPECT_EQ(used["w_contact"], 0.3) << used;
  EXPECT_EQ(used["epoch_clips"], 0) << used;
  EXPECT_EQ(used.value("given", std::vector<std::string>{}),
            (std::vector<std::string>{"augment", "epochs", "small_data_takes", "w_contact"}));
  const auto defaults = trainer::default_hyperparameters(trainer::method_from_code("proposed"));
  EXPECT_EQ(used["keep_bones"], defaults.keep_bones) << used;
  EXPECT_EQ(used["validate_by_participant"], defaults.validate_by_participant) << used;
  // Not an object: refused, naming --hyper, and no run.
  const auto bad = run_pairlab("train " + path + " --split main --hyper '[1]'");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--hyper"), std::string::npos) << bad.output;
  EXPECT_EQ(Study::open(path, StudyAccess::ReadOnly).runs().size(), 1u);
}

}  // namespace
}  // namespace pairlab
