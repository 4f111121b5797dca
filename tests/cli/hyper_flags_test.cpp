// The hyper-parameter flags of train, crossval and pretrain come from the one schema
// (trainer/method_schema.h): every field has its flag with its range, and a flag the chosen
// method does not read (MethodType::reads) is refused before anything is stored.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"
#include "tests/support/simulated_study.h"
#include "trainer/method_schema.h"
#include "trainer/method_type.h"

namespace pairlab {
namespace {

using test_support::run_pairlab;

TEST(HyperFlags, EveryHyperParameterHasItsFlagInTrainsHelp) {
  const auto help = run_pairlab("train --help");
  ASSERT_EQ(help.exit_code, 0) << help.output;
  for (const trainer::HyperField& f : trainer::hyper_schema()) {
    EXPECT_NE(help.output.find(f.flag()), std::string::npos) << f.flag() << "\n" << help.output;
  }
  EXPECT_NE(help.output.find("--lr"), std::string::npos);  // the old spelling still works
  const auto crossval = run_pairlab("crossval --help");
  EXPECT_NE(crossval.output.find("--vogt-window"), std::string::npos) << crossval.output;
  const auto pretrain = run_pairlab("pretrain --help");
  EXPECT_NE(pretrain.output.find("--weight-decay"), std::string::npos) << pretrain.output;
}

TEST(HyperFlags, GivenFlagsAreStoredAsGivenAndAnotherMethodsFlagIsRefused) {
  testing::ScratchDir dir("pairlab-hyper-flags");
  const std::string study = dir / "study.pairlab";
  {
    Study s = Study::create(study, StudyInfo{});
    test_support::add_simulated_takes(s, 8, 3);
  }
  const std::string before = testing::file_bytes(study);
  // Vogt's window is vogt's: proposed would store it and never use it.
  const auto refused =
      run_pairlab("train " + study + " --labels simulator --split main --epochs 1 --vogt-window 5");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("--vogt-window: not used by proposed; only vogt uses it"),
            std::string::npos)
      << refused.output;
  // Out of the schema's range: refused by the flag itself, naming it.
  const auto out_of_range = run_pairlab("train " + study + " --split main --aug-mirror 2");
  EXPECT_EQ(out_of_range.exit_code, 2) << out_of_range.output;
  EXPECT_NE(out_of_range.output.find("--aug-mirror"), std::string::npos) << out_of_range.output;
  EXPECT_EQ(testing::file_bytes(study), before);

  const auto trained =
      run_pairlab("train " + study +
                  " --labels simulator --split main --method vogt --epochs 1 --vogt-hidden 8 "
                  "--vogt-window 4 --vogt-pca-output 7 --weight-decay 0.01 --multi-answer off");
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  const Study s = Study::open(study);
  ASSERT_EQ(s.runs().size(), 1u);
  const auto stored = nlohmann::json::parse(s.runs().front().hyperparameters);
  EXPECT_EQ(stored["vogt_window"], 4);
  EXPECT_EQ(stored["vogt_pca_output"], 7);
  EXPECT_EQ(stored["weight_decay"], 0.01);
  EXPECT_EQ(stored["multi_answer"], false);
  EXPECT_EQ(stored["epochs"], 1);
}

// A value the flag takes, as a user would type it.
std::string a_value_of(const trainer::HyperField& field) {
  if (field.kind == trainer::FieldKind::Flag) return "on";
  const double v = field.low_open ? (field.low + field.high) / 2 : field.low;
  const std::string whole = std::to_string(static_cast<long long>(v));
  return static_cast<double>(static_cast<long long>(v)) == v ? whole : std::to_string(v);
}

// The refusal follows the method's type, whatever the field: a field a new method does not
// read, or a new field the LSTMs do not, is refused without a line of the CLI's. Refused before
// the study is opened, so the study named need not exist, and is not made. Every field some
// method does not read meets the program once, given to one of those methods in turn, and every
// method meets it at least once (the whole cross product would be about 40 process starts).
TEST(HyperFlags, EveryFlagTheMethodDoesNotReadIsRefusedNamingTheMethodsThatDo) {
  testing::ScratchDir dir("pairlab-hyper-unread");
  const std::string study = dir / "never.pairlab";
  const auto methods = trainer::all_methods();
  auto expect_refused = [&](trainer::Method method, const trainer::HyperField& field) {
    const std::string code = trainer::method_code(method);
    const auto r = run_pairlab("train " + study + " --method " + code + " " + field.flag() + " " +
                               a_value_of(field));
    EXPECT_EQ(r.exit_code, 2) << code << " " << field.flag() << ": " << r.output;
    EXPECT_EQ(testing::lines(r.output), 1) << r.output;
    const std::string said = field.flag() + ": not used by " + code + "; only ";
    const auto at = r.output.find(said);
    ASSERT_NE(at, std::string::npos) << r.output;
    std::string who = " " + r.output.substr(at + said.size());  // "a, b and c use it"
    std::replace(who.begin(), who.end(), ',', ' ');
    for (const trainer::Method other : methods) {
      const std::string other_code = " " + trainer::method_code(other) + " ";
      EXPECT_EQ(other.type().reads(field), who.find(other_code) != std::string::npos)
          << other_code << "in " << r.output;
    }
  };
  std::set<std::string> refused_fields, methods_met;
  std::size_t turn = 0;
  for (const trainer::HyperField& field : trainer::hyper_schema()) {
    std::vector<trainer::Method> not_reading;
    for (const trainer::Method m : methods) {
      if (!m.type().reads(field)) not_reading.push_back(m);
    }
    if (not_reading.empty()) continue;
    const trainer::Method method = not_reading[turn++ % not_reading.size()];
    expect_refused(method, field);
    refused_fields.insert(field.name);
    methods_met.insert(trainer::method_code(method));
  }
  for (const trainer::Method method : methods) {
    if (methods_met.count(trainer::method_code(method))) continue;
    for (const trainer::HyperField& field : trainer::hyper_schema()) {
      if (method.type().reads(field)) continue;
      expect_refused(method, field);
      methods_met.insert(trainer::method_code(method));
      break;
    }
  }
  // vogt and mean-pose read neither the LSTM's size nor any loss weight, lstm-abs no relative
  // term, every method but vogt none of vogt's own.
  EXPECT_GE(refused_fields.size(), 12u);
  EXPECT_EQ(methods_met.size(), methods.size());
  const auto bone = run_pairlab("train " + study + " --method vogt --w-bone 0.1");
  EXPECT_NE(bone.output.find("--w-bone: not used by vogt; only lstm-rel, proposed and "
                             "no-residual use it"),
            std::string::npos)
      << bone.output;
  // crossval refuses a flag none of its methods reads, and takes one that one of them does.
  const auto none = run_pairlab("crossval " + study + " --methods lstm-abs,vogt --w-bone 0.1");
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("--w-bone: not used by lstm-abs or vogt;"), std::string::npos)
      << none.output;
  const auto one = run_pairlab("crossval " + study + " --methods proposed,vogt --vogt-window 4");
  EXPECT_EQ(one.output.find("not used by"), std::string::npos) << one.output;
  // A grid key is refused as its flag would be.
  const auto grid =
      run_pairlab("sweep " + study + " --split main --method mean-pose --grid 'hidden=8,16'");
  EXPECT_EQ(grid.exit_code, 2) << grid.output;
  EXPECT_NE(grid.output.find("--grid hidden: not used by mean-pose; only lstm-abs, lstm-rel, "
                             "proposed and no-residual use it"),
            std::string::npos)
      << grid.output;
  EXPECT_FALSE(std::filesystem::exists(study));
}

}  // namespace
}  // namespace pairlab
