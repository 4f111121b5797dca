// `pairlab live` as a user runs it: a recorded live take whose B is what `pairlab generate`
// makes of its A, and bad input refused in one line without writing anything.
#include <gtest/gtest.h>

#include "tests/live/live_fixture.h"
#include "tests/support/pairlab_process.h"

namespace pairlab::live_test {
namespace {

Id add_cell(TrainedStudy& s) {
  PlanCell cell;
  cell.pairing_id = s.study.add_pairing(s.participant("P01").id, s.participant("P02").id);
  cell.condition_id = s.study.conditions().front().id;
  return s.study.add_plan_cell(cell);
}

std::vector<Take> live_takes(const Study& study) {
  std::vector<Take> out;
  for (const Take& t : study.takes())
    if (t.source == TakeSource::Live) out.push_back(t);
  return out;
}

TEST(LiveCommand, RecordsALiveTakeWhoseBIsGenerateOfItsA) {
  TrainedStudy s("pairlab_live_cli");
  const Id cell = add_cell(s);
  const auto run = test_support::run_pairlab(
      "live " + s.path.string() + " --model " + std::to_string(s.model_id) + " --cell " +
      std::to_string(cell) +
      " --record --duration 2 --virtual 'speed=4&depth=off&b=untracked' --publish "
      "'tcp://127.0.0.1:*'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("0 dropped"), std::string::npos) << run.output;

  const auto takes = live_takes(s.study);
  ASSERT_EQ(takes.size(), 1u) << run.output;
  const Take& take = takes.front();
  EXPECT_EQ(take.status, TakeStatus::Complete);
  EXPECT_TRUE(take.has_generated_partner());
  EXPECT_EQ(take.live_partner_model, std::optional<Id>(s.model_id)) << "the take names its model";
  EXPECT_NE(take.source_detail.find("model " + std::to_string(s.model_id)), std::string::npos)
      << take.source_detail;
  const auto frames = s.study.frames(take.id);
  ASSERT_GT(frames.size(), 10u) << run.output;

  // No partner was tracked: B started at the training mean, which is where `--y0 mean` puts
  // the mean pose for this take.
  const Id generated =
      trainer::generate_take(s.study, s.model_id, s.model, take.id, trainer::StartPose::MeanPose);
  const auto offline = s.study.frames(generated);
  ASSERT_EQ(offline.size(), frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f)
    ASSERT_LE(max_difference(frames[f].b, offline[f].b), 1e-4f) << "frame " << f;
}

TEST(LiveCommand, BadInputIsRefusedInOneLineAndWritesNothing) {
  TrainedStudy s("pairlab_live_cli_bad");
  const Id cell = add_cell(s);
  const std::string base =
      "live " + s.path.string() + " --model " + std::to_string(s.model_id) + " --duration 1 ";
  const auto bad_start =
      test_support::run_pairlab(base + "--cell " + std::to_string(cell) + " --start nowhere");
  EXPECT_EQ(bad_start.exit_code, 1);
  EXPECT_NE(bad_start.output.find("--start: start 'nowhere'"), std::string::npos)
      << bad_start.output;
  const auto no_cell = test_support::run_pairlab(base + "--record");
  EXPECT_EQ(no_cell.exit_code, 1);
  EXPECT_NE(no_cell.output.find("--record needs --cell"), std::string::npos) << no_cell.output;
  const auto no_model = test_support::run_pairlab("live " + s.path.string() + " --model 999");
  EXPECT_EQ(no_model.exit_code, 1);
  EXPECT_NE(no_model.output.find("999"), std::string::npos) << no_model.output;
  EXPECT_TRUE(live_takes(s.study).empty());
}

}  // namespace
}  // namespace pairlab::live_test
