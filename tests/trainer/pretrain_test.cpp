// Pretraining clips (trainer/pretrain.h): simulated performers like a study's.
#include "trainer/pretrain.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>

#include "tests/support/simulated_study.h"

namespace pairlab::trainer {
namespace {

namespace fs = std::filesystem;

TEST(Pretraining, ThePopulationIsTheStudysHeightsAndHandCombinations) {
  const fs::path path = fs::temp_directory_path() /
                        ("pairlab_pretrain_like-" + std::to_string(::getpid()) + ".pairlab");
  fs::remove(path);
  PretrainPopulation population;
  std::set<std::string> study_hands;
  {
    Study study = Study::create(path, StudyInfo{});
    test_support::add_simulated_takes(study, 6, 3);
    population = population_like(study);
    for (const Take& t : study.takes()) study_hands.insert(t.hands->code());
    ASSERT_EQ(population.heights_m.size(), study.participants().size());
    for (std::size_t k = 0; k < population.heights_m.size(); ++k)
      EXPECT_EQ(population.heights_m[k], study.participants()[k].height_m);
  }
  for (const char* end : {"", "-wal", "-shm"}) fs::remove(path.string() + end);
  EXPECT_EQ(population.layout, "kinect_v2");
  std::set<std::string> hands;
  for (const auto& h : population.hands) hands.insert(h.code());
  EXPECT_EQ(hands, study_hands);
  // Every simulated take uses one of them.
  for (const Clip& c : pretraining_clips(population, 12, 5))
    EXPECT_TRUE(study_hands.count(c.hands.code())) << c.hands.code();
}

TEST(Pretraining, TheSameSeedGivesTheSameClipsAndAnotherSeedOthers) {
  PretrainPopulation population;
  population.heights_m = {1.62, 1.80};
  const auto a = pretraining_clips(population, 4, 7), b = pretraining_clips(population, 4, 7),
             c = pretraining_clips(population, 4, 8);
  ASSERT_EQ(a.size(), 4u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].frames(), b[k].frames());
    for (int f = 0; f < a[k].frames(); ++f)
      ASSERT_TRUE(a[k].target[f].position.isApprox(b[k].target[f].position, 0.0f));
  }
  bool differs = false;
  for (std::size_t k = 0; k < a.size(); ++k)
    differs = differs || a[k].frames() != c[k].frames() ||
              !a[k].target[0].position.isApprox(c[k].target[0].position, 0.0f);
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace pairlab::trainer
