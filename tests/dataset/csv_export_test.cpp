// What an export may touch: it replaces an earlier export only as a whole, never writes
// through a symbolic link, carries only the exported takes' participants and no notes unless
// asked, and escapes text a spreadsheet would run. Import refuses a take without frames.
#include <gtest/gtest.h>

#include "backend.h"
#include "dataset/csv.h"
#include "fixtures.h"

namespace pairlab {
namespace {

namespace fs = std::filesystem;
using testing::file_bytes;
using testing::TempDir;

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Three participants, two takes (P01-P02 and P02-P03), notes everywhere.
struct SmallStudy {
  explicit SmallStudy(const fs::path& path) : study(Study::create(testing::study_at(path), {})) {
    for (const char* code : {"P01", "P02", "P03"}) {
      Participant p;
      p.code = code;
      p.note = std::string("note about ") + code;
      ids.push_back(study.add_participant(p));
    }
    first = study.add_take(testing::sample_take("t1", ids[0], ids[1]), testing::sample_frames(4));
    second = study.add_take(testing::sample_take("t2", ids[1], ids[2]), testing::sample_frames(3));
    Annotation a;
    a.take_id = first;
    a.annotator = "ana";
    a.contact_frame = 2;
    a.note = "the annotator's remark";
    study.add_annotation(a);
  }
  Study study;
  std::vector<Id> ids;
  Id first = 0;
  Id second = 0;
};

std::vector<std::string> names_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(CsvExportFolder, ASecondExportReplacesTheFirstAsAWholeAndLeavesNothingBeside) {
  TempDir dir;
  SmallStudy s(dir / "s.pairlab");
  CsvExportOptions one;
  one.takes = std::vector<Id>{s.first};
  export_csv(s.study, dir / "out", one);
  EXPECT_EQ(names_in(dir / "out"), (std::vector<std::string>{"annotations.csv", "frames.csv",
                                                             "participants.csv", "takes.csv"}));
  CsvExportOptions no_extras;
  no_extras.annotations = false;
  const auto report = export_csv(s.study, dir / "out/", no_extras);  // both takes now
  EXPECT_EQ(report.takes, 2);
  EXPECT_EQ(names_in(dir / "out"),
            (std::vector<std::string>{"frames.csv", "participants.csv", "takes.csv"}));
  Study copy = Study::create(testing::study_at(dir / "copy.pairlab"), {});
  EXPECT_EQ(import_csv(copy, dir / "out").takes, 2);
  for (const auto& name : names_in(dir.path())) {
    EXPECT_NE(name.front(), '.') << "left beside the export: " << name;
  }
}

TEST(CsvExportFolder, ASymbolicLinkAsTheDestinationIsRefusedAndItsTargetUntouched) {
  TempDir dir;
  SmallStudy s(dir / "s.pairlab");
  fs::create_directories(dir / "elsewhere");
  write_text(dir / "elsewhere" / "takes.csv", "precious");
  fs::create_directory_symlink(dir / "elsewhere", dir / "out");
  try {
    export_csv(s.study, dir / "out");
    FAIL() << "exported through a link";
  } catch (const StudyError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "out").string() +
                                         " is a symbolic link; export writes only into a real "
                                         "folder (remove the link or choose another folder)");
  }
  EXPECT_EQ(file_bytes(dir / "elsewhere" / "takes.csv"), "precious");
  EXPECT_EQ(names_in(dir / "elsewhere"), std::vector<std::string>{"takes.csv"});
  EXPECT_TRUE(fs::is_symlink(dir / "out"));
}

TEST(CsvExportFolder, ALinkPlantedInAnEarlierExportIsNeverWrittenThrough) {
  TempDir dir;
  SmallStudy s(dir / "s.pairlab");
  export_csv(s.study, dir / "out");
  write_text(dir / "outside.txt", "not yours");
  fs::remove(dir / "out" / "frames.csv");
  fs::create_symlink(dir / "outside.txt", dir / "out" / "frames.csv");
  const std::string takes_before = file_bytes(dir / "out" / "takes.csv");
  try {
    export_csv(s.study, dir / "out");
    FAIL() << "exported into a folder holding a link";
  } catch (const StudyError& e) {
    EXPECT_NE(
        std::string(e.what()).find((dir / "out" / "frames.csv").string() + " is a symbolic link"),
        std::string::npos)
        << e.what();
  }
  EXPECT_EQ(file_bytes(dir / "outside.txt"), "not yours");
  EXPECT_EQ(file_bytes(dir / "out" / "takes.csv"), takes_before);
}

TEST(CsvExportFolder, AFolderHoldingOtherFilesIsRefusedAndKept) {
  TempDir dir;
  SmallStudy s(dir / "s.pairlab");
  fs::create_directories(dir / "home");
  write_text(dir / "home" / "thesis.tex", "years of work");
  try {
    export_csv(s.study, dir / "home");
    FAIL() << "exported over a folder of other files";
  } catch (const StudyError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "home").string() +
                                         " holds 'thesis.tex', which is not a file of a PairLab "
                                         "export; export into a new or empty folder");
  }
  EXPECT_EQ(names_in(dir / "home"), std::vector<std::string>{"thesis.tex"});
  EXPECT_EQ(file_bytes(dir / "home" / "thesis.tex"), "years of work");
}

TEST(CsvExportPrivacy, OneTakeCarriesOnlyItsParticipantsAndNoNotes) {
  TempDir dir;
  SmallStudy s(dir / "s.pairlab");
  CsvExportOptions one;
  one.takes = std::vector<Id>{s.first};
  EXPECT_EQ(export_csv(s.study, dir / "out", one).participants, 2);
  EXPECT_EQ(file_bytes(dir / "out" / "participants.csv"),
            "code,height_m,handedness,consent_date\nP01,1.7,R,\nP02,1.7,R,\n");
  const std::string annotations = file_bytes(dir / "out" / "annotations.csv");
  EXPECT_EQ(annotations.find("note"), std::string::npos) << annotations;
  EXPECT_EQ(annotations.find("remark"), std::string::npos) << annotations;

  one.notes = true;
  export_csv(s.study, dir / "with", one);
  EXPECT_EQ(file_bytes(dir / "with" / "participants.csv"),
            "code,height_m,handedness,consent_date,note\nP01,1.7,R,,note about P01\n"
            "P02,1.7,R,,note about P02\n");
  EXPECT_NE(file_bytes(dir / "with" / "annotations.csv").find("the annotator's remark"),
            std::string::npos);
}

TEST(CsvExportPrivacy, CellsASpreadsheetWouldEvaluateAreEscapedAndComeBackAsTheyWere) {
  TempDir dir;
  SmallStudy s(dir / "s.pairlab");
  const std::vector<std::string> notes = {"=HYPERLINK(\"http://x\",\"y\")",
                                          "+1",
                                          "-2",
                                          "@SUM(A1)",
                                          "\tTab",
                                          "\rCR",
                                          "'quoted",
                                          "plain = text"};
  for (std::size_t i = 0; i < notes.size(); ++i) {
    Annotation a;
    a.take_id = s.second;
    a.annotator = "n" + std::to_string(i);
    a.note = notes[i];
    s.study.add_annotation(a);
  }
  CsvExportOptions with_notes;
  with_notes.notes = true;
  with_notes.takes = std::vector<Id>{s.second};
  export_csv(s.study, dir / "out", with_notes);
  const std::string text = file_bytes(dir / "out" / "annotations.csv");
  EXPECT_NE(text.find(",\"'=HYPERLINK("), std::string::npos) << text;
  for (const char* evaluated : {",=", ",+", ",-", ",@", ",\t", ",\"=", ",\"\t", ",\"\r"}) {
    EXPECT_EQ(text.find(evaluated), std::string::npos) << "'" << evaluated << "' in " << text;
  }
  Study copy = Study::create(testing::study_at(dir / "copy.pairlab"), {});
  const Id take = import_csv(copy, dir / "out").take_ids.at(0);
  for (std::size_t i = 0; i < notes.size(); ++i) {
    EXPECT_EQ(copy.current_annotation(take, "n" + std::to_string(i))->note, notes[i]);
  }
}

TEST(CsvImportTakes, ATakeWithoutFrameRowsIsRefusedNamingItsLineAndNothingIsWritten) {
  TempDir dir;
  fs::create_directories(dir / "csv");
  write_text(dir / "csv" / "takes.csv",
             "take,participant_a,participant_b,fps,layout\n"
             "t1,P08,P09,30,kinect_v2\n"
             "t2,P08,P09,30,kinect_v2\n");
  write_text(dir / "csv" / "frames.csv",
             "take,frame,time_s,person\n"
             "t1,0,0,A\n");
  { Study::create(testing::study_at(dir / "s.pairlab"), {}); }
  const std::string before = testing::study_state(dir / "s.pairlab");
  {
    Study study = Study::open(testing::study_at(dir / "s.pairlab"));
    try {
      import_csv(study, dir / "csv");
      FAIL() << "a take without frames was imported";
    } catch (const CsvError& e) {
      EXPECT_EQ(std::string(e.what()),
                "takes.csv line 3, column take: take 't2' has no rows in frames.csv (a take "
                "needs at least one frame)");
    }
    EXPECT_TRUE(study.takes().empty());
    EXPECT_TRUE(study.participants().empty());
  }
  EXPECT_EQ(testing::study_state(dir / "s.pairlab"), before);
}

}  // namespace
}  // namespace pairlab
