#include "dataset/split.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "backend.h"
#include "dataset/plan.h"
#include "fixtures.h"

namespace pairlab {
namespace {

// The default plan's 636 takes as the store would return them (participants 1..22).
std::vector<Take> paper_takes() {
  const Plan plan = make_plan({});
  const auto grid = condition_grid();
  std::vector<Take> takes;
  for (const auto& cell : plan.cells) {
    Take t;
    t.id = cell.position + 1;
    t.key = "t" + std::to_string(t.id);
    t.participant_a = plan.pairings[cell.pairing].a + 1;
    t.participant_b = plan.pairings[cell.pairing].b + 1;
    t.hands = grid[cell.condition].hands;
    t.height = grid[cell.condition].height;
    t.status = TakeStatus::Complete;
    takes.push_back(t);
  }
  return takes;
}

TEST(StratifiedSplit, PapersPlanGivesExactly477And159) {
  const Split split = make_split(paper_takes(), {});
  EXPECT_EQ(split.train.size(), 477u);
  EXPECT_EQ(split.test.size(), 159u);
  std::set<Id> all(split.train.begin(), split.train.end());
  all.insert(split.test.begin(), split.test.end());
  EXPECT_EQ(all.size(), 636u);
}

TEST(StratifiedSplit, EveryConditionGivesItsShareToTest) {
  const auto takes = paper_takes();
  const Split split = make_split(takes, {"", SplitKind::Stratified, 5, 0.25});
  std::map<std::string, int> total;
  std::map<std::string, int> test;
  std::set<Id> test_ids(split.test.begin(), split.test.end());
  for (const Take& t : takes) {
    ++total[split_stratum(t)];
    if (test_ids.count(t.id)) ++test[split_stratum(t)];
  }
  ASSERT_EQ(total.size(), 15u);
  for (const auto& [stratum, n] : total) {
    EXPECT_GE(test[stratum], n / 4) << stratum;
    EXPECT_LE(test[stratum], (n + 3) / 4) << stratum;
  }
}

TEST(StratifiedSplit, SameSeedSameSplitOtherSeedOtherSplit) {
  const auto takes = paper_takes();
  auto shuffled = takes;
  std::reverse(shuffled.begin(), shuffled.end());
  const Split first = make_split(takes, {"", SplitKind::Stratified, 42, 0.25});
  const Split again = make_split(shuffled, {"", SplitKind::Stratified, 42, 0.25});
  const Split other = make_split(takes, {"", SplitKind::Stratified, 43, 0.25});
  EXPECT_EQ(first.test, again.test);
  EXPECT_NE(first.test, other.test);
  EXPECT_EQ(other.test.size(), 159u);
}

// Two studies of the same takes whose ids differ (takes recorded at once get their ids in the
// order they finish; a study copied or imported numbers them anew) are split alike.
TEST(StratifiedSplit, TheSameTakesUnderOtherIdsGiveTheSameTestTakes) {
  const auto takes = paper_takes();
  auto renumbered = takes;
  for (Take& t : renumbered) t.id = 1000 + (t.id * 389) % 636;  // another order of the same keys
  for (const SplitKind kind : {SplitKind::Stratified, SplitKind::ParticipantDisjoint}) {
    const Split first = make_split(takes, {"", kind, 42, 0.25});
    const Split other = make_split(renumbered, {"", kind, 42, 0.25});
    std::map<Id, std::string> key_of, renumbered_key_of;
    for (const Take& t : takes) key_of[t.id] = t.key;
    for (const Take& t : renumbered) renumbered_key_of[t.id] = t.key;
    std::set<std::string> test_keys, other_test_keys;
    for (Id id : first.test) test_keys.insert(key_of.at(id));
    for (Id id : other.test) other_test_keys.insert(renumbered_key_of.at(id));
    EXPECT_EQ(test_keys, other_test_keys) << split_kind_code(kind);
  }
}

TEST(StratifiedSplit, OnlyCompleteRecordedTakesAreSplit) {
  auto takes = paper_takes();
  takes[0].status = TakeStatus::Interrupted;
  takes[1].source = TakeSource::Generated;
  takes[2].hands.reset();  // unknown condition: a stratum of its own
  const Split split = make_split(takes, {});
  EXPECT_EQ(split.train.size() + split.test.size(), 634u);
  for (Id id : {Id{1}, Id{2}}) {
    EXPECT_EQ(std::count(split.train.begin(), split.train.end(), id), 0);
    EXPECT_EQ(std::count(split.test.begin(), split.test.end(), id), 0);
  }
  EXPECT_EQ(split.test.size(), 159u);  // round(634 / 4)
}

TEST(ParticipantDisjointSplit, NoTestParticipantIsSeenInTraining) {
  const auto takes = paper_takes();
  for (unsigned seed : {0u, 1u, 2u, 3u}) {
    const Split split = make_split(takes, {"", SplitKind::ParticipantDisjoint, seed, 0.25});
    std::map<Id, const Take*> by_id;
    for (const Take& t : takes) by_id[t.id] = &t;
    std::set<Id> train_people;
    for (Id id : split.train) {
      train_people.insert(by_id[id]->participant_a);
      train_people.insert(by_id[id]->participant_b);
    }
    // Every test take has at least one person training never saw.
    for (Id id : split.test) {
      const Take& t = *by_id[id];
      EXPECT_TRUE(!train_people.count(t.participant_a) || !train_people.count(t.participant_b))
          << "seed " << seed << " take " << id;
    }
    EXPECT_EQ(split.train.size() + split.test.size(), 636u);
    EXPECT_NEAR(static_cast<double>(split.test.size()) / 636.0, 0.25, 0.06) << seed;
  }
}

TEST(ParticipantDisjointSplit, DeterministicForASeedAndSeedsDiffer) {
  const auto takes = paper_takes();
  const SplitOptions a{"", SplitKind::ParticipantDisjoint, 9, 0.25};
  SplitOptions b = a;
  b.seed = 10;
  EXPECT_EQ(make_split(takes, a).test, make_split(takes, a).test);
  EXPECT_NE(make_split(takes, a).test, make_split(takes, b).test);
}

TEST(StoredSplit, WriteSplitStoresMembersAndRefusesADuplicateName) {
  testing::TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  auto [a, b] = testing::add_two_participants(study);
  for (int i = 0; i < 8; ++i) {
    Take t = testing::sample_take("t" + std::to_string(i), a, b);
    t.height = i % 2 ? Height::Low : Height::High;
    study.add_take(t, testing::sample_frames(2));
  }
  study.begin_take(testing::sample_take("still-recording", a, b));
  const Split made = write_split(study, {"main", SplitKind::Stratified, 1, 0.25});
  const Split stored = *study.find_split("main");
  EXPECT_EQ(stored.id, made.id);
  EXPECT_EQ(stored.seed, 1u);
  EXPECT_EQ(stored.train, made.train);
  EXPECT_EQ(stored.test, made.test);
  EXPECT_EQ(stored.test.size(), 2u);
  EXPECT_EQ(stored.train.size(), 6u);
  EXPECT_THROW(write_split(study, {"main", SplitKind::Stratified, 2, 0.25}), StudyError);
  EXPECT_EQ(study.splits().size(), 1u);
}

// A split made by mistake (a split called "1") can go; one a training run was made on never
// does: the run would lose the takes it was trained and tested on.
TEST(StoredSplit, AnUnusedSplitIsDeletedAndAUsedOneIsKeptNamingItsRuns) {
  testing::TempDir dir;
  const auto path = dir / "s.pairlab";
  Study study = Study::create(testing::study_at(path), {});
  auto [a, b] = testing::add_two_participants(study);
  for (int i = 0; i < 8; ++i)
    study.add_take(testing::sample_take("t" + std::to_string(i), a, b), testing::sample_frames(2));
  const Split used = write_split(study, {"main", SplitKind::Stratified, 1, 0.25});
  write_split(study, {"1", SplitKind::Stratified, 2, 0.25});
  for (int k = 0; k < 2; ++k) {
    TrainingRun run;
    run.split_id = used.id;
    run.method = "vogt";
    run.status = RunStatus::Complete;
    study.add_run(run);
  }
  const auto takes = study.takes().size();

  study.delete_split("1");
  EXPECT_FALSE(study.find_split("1"));
  EXPECT_EQ(study.takes().size(), takes);  // its takes stay
  ASSERT_EQ(study.splits().size(), 1u);

  const std::string before = testing::study_state(path);
  try {
    study.delete_split("main");
    FAIL() << "a split with runs was deleted";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("split 'main' is kept: 2 training runs use it (#1, #2)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(study.delete_split("nope"), StudyError);
  EXPECT_EQ(testing::study_state(path), before);
  EXPECT_EQ(study.find_split("main")->train, used.train);
  EXPECT_EQ(study.runs().size(), 2u);
}

}  // namespace
}  // namespace pairlab
