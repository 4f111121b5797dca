// ELAN .eaf export and import of annotations through a real study file.
#include "formats/eaf.h"

#include <gtest/gtest.h>

#include <fstream>

#include "formats/format_error.h"
#include "tests/dataset/fixtures.h"

namespace pairlab::formats {
namespace {

using pairlab::testing::TempDir;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

struct Eaf : ::testing::Test {
  TempDir dir;
  Study study = Study::create(dir / "s.study", StudyInfo{});
  Id take = 0;
  Annotation anna, bob;

  void SetUp() override {
    const auto [a, b] = pairlab::testing::add_two_participants(study);
    auto frames = pairlab::testing::sample_frames(30);
    // Device timestamps, not index / fps: times must come from the frames.
    for (auto& f : frames) f.time_s = f.index * 0.0334 + 0.001;
    take = study.add_take(pairlab::testing::sample_take("T1", a, b), frames);
    study.add_take(pairlab::testing::sample_take("T2 empty", a, b),
                   pairlab::testing::sample_frames(5));
    anna.take_id = take;
    anna.annotator = "anna";
    anna.contact_frame = 12;
    anna.hand_a = Hand::Right;
    anna.hand_b = Hand::Left;
    anna.trim_start = 3;
    anna.trim_end = 27;
    anna.flags = kFlagTrackingGlitch | kFlagOcclusion;
    anna.accepted = true;
    anna.note = "late hand <B> & \"quoted\"";
    bob.take_id = take;
    bob.annotator = "bob";
    bob.contact_frame = 29;
    bob.hand_a = Hand::Both;
    bob.trim_start = 5;
    bob.accepted = false;
    bob.adjudicated = true;
    study.add_annotation(anna);
    study.add_annotation(bob);
  }
  std::string document() const { return pairlab::testing::file_bytes(dir / "eaf" / "T1.eaf"); }
  void rewrite(const std::string& text) const { std::ofstream(dir / "eaf" / "T1.eaf") << text; }
};

void expect_same_fields(const Annotation& a, const Annotation& b) {
  EXPECT_EQ(a.contact_frame, b.contact_frame);
  EXPECT_EQ(a.hand_a, b.hand_a);
  EXPECT_EQ(a.hand_b, b.hand_b);
  EXPECT_EQ(a.trim_start, b.trim_start);
  EXPECT_EQ(a.trim_end, b.trim_end);
  EXPECT_EQ(a.flags, b.flags);
  EXPECT_EQ(a.accepted, b.accepted);
  EXPECT_EQ(a.adjudicated, b.adjudicated);
  EXPECT_EQ(a.note, b.note);
}

TEST_F(Eaf, ExportThenImportGivesEachAnnotatorANewVersionWithTheSameAnnotation) {
  const EafExportReport out = export_eaf(study, dir / "eaf", std::nullopt, {}, EafNotes::Carried);
  EXPECT_EQ(out.takes, 2);
  EXPECT_EQ(out.annotations, 2);
  const EafImportReport in = import_eaf(study, dir / "eaf");
  EXPECT_EQ(in.files, 2);
  EXPECT_EQ(in.annotations, 2);
  for (const Annotation* before : {&anna, &bob}) {
    const auto now = study.current_annotation(take, before->annotator);
    ASSERT_TRUE(now);
    EXPECT_EQ(now->version, 2);
    expect_same_fields(*before, *now);
  }
}

TEST_F(Eaf, TimesAreMillisecondsFromTheFramesTimestampsAndTheTakeIsTheMedia) {
  export_eaf(study, dir / "eaf");
  const std::string text = document();
  // Contact frame 12 starts at 12 x 33.4 + 1 = 401.8 ms and ends at frame 13's 435.2 ms.
  EXPECT_NE(text.find("TIME_VALUE=\"402\""), std::string::npos);
  EXPECT_NE(text.find("TIME_VALUE=\"435\""), std::string::npos);
  EXPECT_NE(text.find("RELATIVE_MEDIA_URL=\"./T1.mp4\""), std::string::npos);
  EXPECT_NE(text.find("TIER_ID=\"contact@anna\""), std::string::npos);
  EXPECT_NE(text.find("ANNOTATOR=\"bob\""), std::string::npos);
  // A take nobody annotated yet is a template: the tiers, empty.
  const std::string empty = pairlab::testing::file_bytes(dir / "eaf" / "T2_empty.eaf");
  EXPECT_NE(empty.find("TIER_ID=\"contact\""), std::string::npos);
}

TEST_F(Eaf, DocumentForATakeTheStudyLacksIsRefusedNamingFileAndLineAndNothingIsStored) {
  export_eaf(study, dir / "eaf");
  const std::string text = replaced(document(), ">T1</PROPERTY>", ">T9</PROPERTY>");
  rewrite(text);
  const auto before = study.annotation_history(take).size();
  try {
    import_eaf(study, dir / "eaf");
    FAIL() << "an unknown take was accepted";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.file(), "T1.eaf");
    EXPECT_EQ(e.line(), line_of(text, "pairlab:take"));
    EXPECT_NE(std::string(e.what()).find("no take 'T9'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(study.annotation_history(take).size(), before);
}

TEST_F(Eaf, UnreadableValueIsRefusedNamingItsLine) {
  export_eaf(study, dir / "eaf");
  const std::string text = replaced(document(), ">RL<", ">RX<");
  rewrite(text);
  try {
    import_eaf(study, dir / "eaf" / "T1.eaf");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_GT(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("'X' is not L, R, B or -"), std::string::npos) << e.what();
  }
  // A contact moved outside the trim is refused by the annotation rules, naming the tier.
  const std::string late =
      replaced(replaced(document(), ">RX<", ">RL<"), "TIME_VALUE=\"402\"", "TIME_VALUE=\"50\"");
  rewrite(late);
  try {
    import_eaf(study, dir / "eaf" / "T1.eaf");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_EQ(e.line(), line_of(late, "TIER_ID=\"contact@anna\""));
    EXPECT_NE(std::string(e.what()).find("contact frame 1 is outside the trim"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(study.current_annotation(take, "anna")->contact_frame, 12);
}

TEST_F(Eaf, DocumentWrittenInElanMatchesByMediaAndTakesTheAuthorAsAnnotator) {
  std::filesystem::create_directories(dir / "elan");
  std::ofstream(dir / "elan" / "mine.eaf") << R"(<?xml version="1.0" encoding="UTF-8"?>
<ANNOTATION_DOCUMENT AUTHOR="carol" DATE="2026-12-16T10:00:00+01:00" FORMAT="3.0" VERSION="3.0">
    <HEADER MEDIA_FILE="" TIME_UNITS="milliseconds">
        <MEDIA_DESCRIPTOR MEDIA_URL="file:///home/carol/videos/T1.mp4" MIME_TYPE="video/mp4"/>
    </HEADER>
    <TIME_ORDER>
        <TIME_SLOT TIME_SLOT_ID="ts1" TIME_VALUE="335"/>
        <TIME_SLOT TIME_SLOT_ID="ts2" TIME_VALUE="370"/>
        <TIME_SLOT TIME_SLOT_ID="ts3" TIME_VALUE="100"/>
        <TIME_SLOT TIME_SLOT_ID="ts4" TIME_VALUE="800"/>
    </TIME_ORDER>
    <TIER LINGUISTIC_TYPE_REF="default-lt" TIER_ID="contact">
        <ANNOTATION><ALIGNABLE_ANNOTATION ANNOTATION_ID="a1" TIME_SLOT_REF1="ts1" TIME_SLOT_REF2="ts2">
            <ANNOTATION_VALUE>contact</ANNOTATION_VALUE></ALIGNABLE_ANNOTATION></ANNOTATION>
    </TIER>
    <TIER LINGUISTIC_TYPE_REF="default-lt" TIER_ID="trim">
        <ANNOTATION><ALIGNABLE_ANNOTATION ANNOTATION_ID="a2" TIME_SLOT_REF1="ts3" TIME_SLOT_REF2="ts4">
            <ANNOTATION_VALUE>kept</ANNOTATION_VALUE></ALIGNABLE_ANNOTATION></ANNOTATION>
    </TIER>
    <TIER LINGUISTIC_TYPE_REF="default-lt" TIER_ID="gaze"/>
    <LINGUISTIC_TYPE GRAPHIC_REFERENCES="false" LINGUISTIC_TYPE_ID="default-lt" TIME_ALIGNABLE="true"/>
</ANNOTATION_DOCUMENT>
)";
  const EafImportReport in = import_eaf(study, dir / "elan");
  EXPECT_EQ(in.annotations, 1);
  EXPECT_EQ(in.tiers_ignored, 1);
  const auto carol = study.current_annotation(take, "carol");
  ASSERT_TRUE(carol);
  EXPECT_EQ(carol->contact_frame, 10);  // 335 ms: frame 10 starts at 335 ms
  EXPECT_EQ(carol->trim_start, 3);      // 100 ms: nearest frame start 101.2 ms
  EXPECT_EQ(carol->trim_end, 23);       // frames starting before 800 ms: up to 23 (769.2 ms)
}

TEST_F(Eaf, TheSimulatorsGroundTruthIsExportedButNotImportedBack) {
  Annotation truth = anna;
  truth.annotator = kSimulatorAnnotator;
  study.add_annotation(truth, true);
  export_eaf(study, dir / "eaf");
  const EafImportReport in = import_eaf(study, dir / "eaf");
  EXPECT_EQ(in.ground_truth_left_out, 1);
  EXPECT_EQ(study.current_annotation(take, kSimulatorAnnotator)->version, 1);
}

TEST_F(Eaf, NotesAreLeftOutUnlessAskedForAsInCsv) {
  export_eaf(study, dir / "eaf");
  EXPECT_EQ(document().find("late hand"), std::string::npos) << "a note was exported by default";
  EXPECT_NE(document().find("TIER_ID=\"note@anna\""), std::string::npos);  // the tier, empty
  // Read back, the document left out is not an erased note: the annotator keeps it.
  import_eaf(study, dir / "eaf");
  EXPECT_EQ(study.current_annotation(take, "anna")->version, 2);
  EXPECT_EQ(study.current_annotation(take, "anna")->note, anna.note);
  std::filesystem::remove_all(dir / "eaf");
  export_eaf(study, dir / "eaf", std::nullopt, {}, EafNotes::Carried);
  EXPECT_NE(document().find("late hand &lt;B&gt;"), std::string::npos) << document();
  // Carried and then emptied in ELAN, the note is erased as the annotator asked.
  rewrite(replaced(document(), "late hand &lt;B&gt; &amp; \"quoted\"", ""));
  import_eaf(study, dir / "eaf");
  EXPECT_EQ(study.current_annotation(take, "anna")->note, "");
}

// The class of issue 27 for ELAN: a time that is no time of the take, or not written by the
// number rule, is refused naming its line; nothing is stored.
TEST_F(Eaf, EveryImpossibleOrMisspeltTimeIsRefusedNamingItsLineAndNothingIsStored) {
  export_eaf(study, dir / "eaf");
  const std::string good = document();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"-1800", "before the take's start"},
      {"1e300", "is not a whole number"},
      {"-9223372036854775808", "before the take's start"},
      {"9223372036854775808", "is too large"},
      {"900000", "after the take's end (1003 ms)"},  // 15 minutes into a 1 s take
      {"0x708", "is hexadecimal"},
      {"0708", "leading zero"},
      {"+402", "has a '+'"},
      {"", "is empty"},
      {"nan", "is not a whole number"},
      {"402.5", "is not a whole number"},
  };
  const auto versions = study.annotation_history(take).size();
  for (const auto& [value, why] : cases) {
    const std::string text = replaced(good, "TIME_VALUE=\"402\"", "TIME_VALUE=\"" + value + "\"");
    rewrite(text);
    try {
      import_eaf(study, dir / "eaf");
      ADD_FAILURE() << "time '" << value << "' was accepted";
    } catch (const FormatError& e) {
      EXPECT_EQ(e.file(), "T1.eaf");
      EXPECT_EQ(e.line(), line_of(text, "TIME_VALUE=\"" + value + "\"")) << value;
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << value << ": " << e.what();
    }
  }
  EXPECT_EQ(study.annotation_history(take).size(), versions);
}

}  // namespace
}  // namespace pairlab::formats
