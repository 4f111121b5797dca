// `pairlab check` on either engine: an intact study in use reads as intact, with what it holds
// counted. (Damage to the file itself is the file-only DamagedStudy suite.)
#include <gtest/gtest.h>

#include "backend.h"
#include "dataset/study.h"
#include "dataset/study_integrity.h"
#include "fixtures.h"

namespace pairlab {
namespace {

using testing::TempDir;

TEST(StudyCheckOfAStudy, AnIntactStudyIsOkAndItsTakesFramesAndAnnotationsAreCounted) {
  TempDir dir;
  const auto where = testing::study_at(dir / "s.pairlab");
  Study study = Study::create(where, {});
  auto [a, b] = testing::add_two_participants(study);
  const Id t1 = study.add_take(testing::sample_take("t1", a, b), testing::sample_frames(12));
  const Id t2 = study.add_take(testing::sample_take("t2", a, b), testing::sample_frames(5));
  for (const char* who : {"ana", "ben", "ana"}) {
    Annotation note;
    note.take_id = t1;
    note.annotator = who;
    note.contact_frame = 4;
    study.add_annotation(note);
  }
  Split split;
  split.name = "s";
  split.seed = 1;
  split.train = {t1};
  split.test = {t2};
  study.add_split(split);
  // A take being recorded meanwhile, without frames yet, is no damage.
  study.begin_take(testing::sample_take("t3", a, b));

  const StudyCheck check = check_study(where);
  EXPECT_TRUE(check.ok()) << (check.sqlite.empty() ? check.invariants.front()
                                                   : check.sqlite.front());
  EXPECT_EQ(check.takes, 3);
  EXPECT_EQ(check.frames, 17);
  EXPECT_EQ(check.annotations, 3);
}

TEST(StudyCheckOfAStudy, AMissingStudyIsRefusedByName) {
  TempDir dir;
  const auto where = testing::study_at(dir / "nothing.pairlab");
  try {
    check_study(where);
    FAIL() << "a missing study was checked";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find(StudyLocation(where).text()), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pairlab
