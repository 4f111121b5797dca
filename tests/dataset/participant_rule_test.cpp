// One participant rule for the store, the CSV import and the studio's dialog (dataset/names.h):
// a code that differs only in case, or a height outside 1.0-2.3 m, is refused by the store with
// one line, exactly as the dialog lists it.
#include <gtest/gtest.h>

#include "backend.h"
#include "dataset/names.h"
#include "dataset/study.h"
#include "fixtures.h"

namespace pairlab {
namespace {

using testing::TempDir;

Participant person(const std::string& code, double height = 1.7) {
  Participant p;
  p.code = code;
  p.height_m = height;
  return p;
}

TEST(ParticipantRule, StoreRefusesACodeThatDiffersOnlyInCase) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  study.add_participant(person("P07"));
  try {
    study.add_participant(person("p07"));
    FAIL() << "p07 accepted beside P07";
  } catch (const StudyError& e) {
    EXPECT_STREQ(e.what(), "participant code 'p07' is already used by P07 (codes ignore case)");
  }
  EXPECT_EQ(study.participants().size(), 1u);
  // The dialog's list says the same, first.
  const auto problems = participant_problems(person("p07"), study.participants());
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], "participant code 'p07' is already used by P07 (codes ignore case)");
}

TEST(ParticipantRule, EditingKeepsTheOwnCodeButNotAnothersInOtherCase) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  Participant p = person("P01");
  p.id = study.add_participant(p);
  study.add_participant(person("P02"));
  p.height_m = 1.8;
  study.update_participant(p);  // its own code
  EXPECT_DOUBLE_EQ(study.participant(p.id).height_m, 1.8);
  p.code = "p02";
  EXPECT_THROW(study.update_participant(p), StudyError);
  EXPECT_EQ(study.participant(p.id).code, "P01");
}

TEST(ParticipantRule, OneHeightRangeForTheStoreAndTheDialog) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  for (double bad : {0.99, 2.31, 0.6, 2.5}) {
    EXPECT_THROW(study.add_participant(person("P01", bad)), StudyError) << bad;
    EXPECT_EQ(participant_problems(person("P01", bad), {}).size(), 1u) << bad;
  }
  for (double good : {kMinBodyHeightM, kMaxBodyHeightM, 1.72}) {
    EXPECT_TRUE(participant_problems(person("P01", good), {}).empty()) << good;
  }
  study.add_participant(person("P01", kMinBodyHeightM));
  study.add_participant(person("P02", kMaxBodyHeightM));
  EXPECT_EQ(study.participants().size(), 2u);
}

}  // namespace
}  // namespace pairlab
