// Participant codes and annotator names end up in CSV cells, file names and logs: the store
// refuses every character outside the safe alphabet, with a message that shows it on one line.
#include "dataset/names.h"

#include <gtest/gtest.h>

#include "backend.h"
#include "dataset/study.h"
#include "fixtures.h"

namespace pairlab {
namespace {

using testing::TempDir;

TEST(SafeNames, UnsafeParticipantCodesAreRefusedOnOneLineAndNothingIsStored) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  const std::string nul(
      "P\0"
      "07",
      4);
  for (const std::string& code :
       {std::string("P\n07"), nul, std::string("../P07"), std::string("=HYPERLINK(\"x\")"),
        std::string("+P07"), std::string("-P07"), std::string(".P07"), std::string("P 07"),
        std::string("P\xc3\xa9"), std::string(33, 'P'), std::string()}) {
    Participant p;
    p.code = code;
    try {
      study.add_participant(p);
      ADD_FAILURE() << "accepted code '" << code << "'";
    } catch (const StudyError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("participant code", 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_EQ(what.find('\0'), std::string::npos);
    }
  }
  EXPECT_TRUE(study.participants().empty());
  Participant ok;
  ok.code = "P_07-b.2";
  EXPECT_NO_THROW(study.add_participant(ok));
  ok.code = "P 08";  // an edit is held to the same rule
  EXPECT_THROW(study.update_participant(ok), StudyError);
}

TEST(SafeNames, ConsentDatesMustExistOnTheCalendar) {
  EXPECT_TRUE(is_calendar_date("2024-02-29"));
  EXPECT_TRUE(is_calendar_date("2026-12-31"));
  for (const char* date : {"2026-02-30", "2026-13-45", "2023-02-29", "2026-00-10", "2026-1-10",
                           "13.12.2026", "2026-12-3x"}) {
    EXPECT_FALSE(is_calendar_date(date)) << date;
  }
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  Participant p;
  p.code = "P07";
  p.consent_date = "2026-02-30";
  EXPECT_THROW(study.add_participant(p), StudyError);
  EXPECT_TRUE(study.participants().empty());
}

TEST(SafeNames, UnsafeAnnotatorNamesAreRefused) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  Participant a, b;
  a.code = "PA";
  b.code = "PB";
  a.id = study.add_participant(a);
  b.id = study.add_participant(b);
  Take take;
  take.key = "T1";
  take.participant_a = a.id;
  take.participant_b = b.id;
  take.status = TakeStatus::Complete;
  take.id = study.add_take(take, {});
  for (const std::string& name :
       {std::string("ana\nbob"), std::string("ana\0bob", 7), std::string("=cmd|x"),
        std::string("a/b"), std::string(65, 'a')}) {
    Annotation annotation;
    annotation.take_id = take.id;
    annotation.annotator = name;
    try {
      study.add_annotation(annotation);
      ADD_FAILURE() << "accepted annotator '" << name << "'";
    } catch (const StudyError& e) {
      EXPECT_NE(std::string(e.what()).find("annotator name"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(study.annotators().empty());
}

}  // namespace
}  // namespace pairlab
