// What an import assumes and an export leaves out is said, not silent: NTU RGB+D carries no
// body height or handedness, so participants it creates are named with the values assumed and
// participants the study has keep theirs; interrupted takes an export leaves out are counted,
// and written when asked for.
#include <gtest/gtest.h>

#include "formats/interchange.h"
#include "formats/ntu.h"
#include "tests/dataset/fixtures.h"

namespace pairlab::formats {
namespace {

using pairlab::testing::TempDir;

// P01 1.62 m right-handed, P02 1.85 m left-handed (fixtures.h), one take of them.
void one_take(Study& study) {
  const auto [a, b] = pairlab::testing::add_two_participants(study);
  study.add_take(pairlab::testing::sample_take("T1", a, b), pairlab::testing::sample_frames(6));
}

TEST(NtuParticipants, ARoundTripIntoANewStudyNamesTheHeightAndHandednessItAssumed) {
  TempDir dir;
  Study from = Study::create(dir / "a.study", StudyInfo{});
  one_take(from);
  export_ntu(from, dir / "ntu");
  Study to = Study::create(dir / "b.study", StudyInfo{});
  ImportRequest request;
  request.format = "ntu";
  request.path = dir / "ntu";
  const InterchangeResult result = import_into(to, request);
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_EQ(result.warnings[0],
            "NTU RGB+D files carry no body height or handedness: 2 participants created as "
            "1.70 m, right-handed (P01, P02); correct them with `pairlab participants edit` or on "
            "the Participants page");
  EXPECT_DOUBLE_EQ(to.find_participant("P02")->height_m, 1.70);  // what the warning says
}

TEST(NtuParticipants, ParticipantsTheImportingStudyKnowsKeepTheirHeightAndHandedness) {
  TempDir dir;
  Study from = Study::create(dir / "a.study", StudyInfo{});
  one_take(from);
  export_ntu(from, dir / "ntu");
  Study to = Study::create(dir / "b.study", StudyInfo{});
  Participant p02;
  p02.code = "P02";
  p02.height_m = 1.91;
  p02.handedness = Handedness::Left;
  to.add_participant(p02);
  ImportRequest request;
  request.format = "ntu";
  request.path = dir / "ntu";
  const InterchangeResult result = import_into(to, request);
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_NE(result.warnings[0].find("1 participant created as 1.70 m, right-handed (P01)"),
            std::string::npos)
      << result.warnings[0];
  const Participant kept = *to.find_participant("P02");
  EXPECT_DOUBLE_EQ(kept.height_m, 1.91);
  EXPECT_EQ(kept.handedness, Handedness::Left);
  const Take take = *to.find_take("T1");
  EXPECT_EQ(take.participant_b, kept.id);

  // Everyone known: nothing assumed, nothing to warn of.
  Study known = Study::create(dir / "c.study", StudyInfo{});
  pairlab::testing::add_two_participants(known);
  EXPECT_TRUE(import_into(known, request).warnings.empty());
  EXPECT_DOUBLE_EQ(known.find_participant("P02")->height_m, 1.85);
}

// Two complete takes and two interrupted ones (a recording the power cut).
struct LeftOut : ::testing::Test {
  TempDir dir;
  Study study = Study::create(dir / "s.study", StudyInfo{});
  void SetUp() override {
    const auto [a, b] = pairlab::testing::add_two_participants(study);
    study.add_take(pairlab::testing::sample_take("done1", a, b),
                   pairlab::testing::sample_frames(5));
    study.add_take(pairlab::testing::sample_take("done2", a, b),
                   pairlab::testing::sample_frames(5));
    for (const char* key : {"cut1", "cut2"}) {
      const Id id = study.begin_take(pairlab::testing::sample_take(key, a, b));
      study.append_frames(id, pairlab::testing::sample_frames(3));
      study.set_take_status(id, TakeStatus::Interrupted);
    }
  }
};

TEST_F(LeftOut, EveryFormatSaysHowManyInterruptedTakesItLeftOut) {
  for (const std::string format : {"csv", "ntu", "bvh", "c3d", "hdf5", "eaf"}) {
    ExportRequest request;
    request.format = format;
    request.folder = dir / ("out-" + format);
    const InterchangeResult result = export_from(study, request);
    EXPECT_EQ(result.interrupted_left_out, 2) << format;
    EXPECT_NE(result.details.find("; 2 interrupted takes left out"), std::string::npos)
        << format << ": " << result.details;
  }
}

TEST_F(LeftOut, InterruptedTakesAreWrittenWhenAskedFor) {
  ExportRequest request;
  request.format = "ntu";
  request.folder = dir / "out";
  request.include_interrupted = true;
  const InterchangeResult result = export_from(study, request);
  EXPECT_EQ(result.interrupted_left_out, 0);
  EXPECT_NE(result.summary.find("exported 4 takes, 16 frames"), std::string::npos)
      << result.summary;
  EXPECT_EQ(result.details, "; 2 of them interrupted");
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "cut1.skeleton"));

  // Takes named are written as named, and nothing is counted as left out.
  request.folder = dir / "named";
  request.include_interrupted = false;
  request.takes = std::vector<Id>{study.find_take("done1")->id};
  EXPECT_EQ(export_from(study, request).details, "");
}

}  // namespace
}  // namespace pairlab::formats
