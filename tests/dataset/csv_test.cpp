// PairLab CSV v1: export then import gives the same study; bad folders are refused with file,
// line and column, and leave the study file exactly as it was.
#include "dataset/csv.h"

#include <gtest/gtest.h>

#include <sstream>

#include "backend.h"
#include "dataset/csv_text.h"
#include "fixtures.h"

namespace pairlab {
namespace {

using testing::file_bytes;
using testing::TempDir;

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

std::string join_commas(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + fields[i];
  return out;
}

// A study as a user would have it: several takes of two layouts, joints that are missing in
// some frames and one never tracked, a frame where B is out of view, annotations by two
// people (one revised) and the simulator, details with commas and quotes.
void fill_realistic_study(Study& study) {
  Participant p1;
  p1.code = "P01";
  p1.height_m = 1.6234;
  p1.consent_date = "2026-11-02";
  p1.note = "tall, \"fast\" reactions";
  Participant p2;
  p2.code = "P02";
  p2.height_m = 1.81;
  p2.handedness = Handedness::Left;
  Participant p3;
  p3.code = "P03";
  p3.handedness = Handedness::Mixed;
  const Id a = study.add_participant(p1);
  const Id b = study.add_participant(p2);
  const Id c = study.add_participant(p3);
  for (int i = 0; i < 4; ++i) {
    Take t = testing::sample_take("take-" + std::to_string(i), i % 2 ? b : a, i % 2 ? c : b);
    t.hands = HandCombination::all()[static_cast<std::size_t>(i)];
    t.height = i == 3 ? Height::Low : Height::Middle;
    t.fps = i == 2 ? 29.97 : 30.0;
    t.source_detail = "seed " + std::to_string(100 + i) + ", cell " + std::to_string(i);
    auto frames = testing::sample_frames(20 + 5 * i);
    for (auto& f : frames) {
      f.a.state[24] = JointState::NotTracked;                       // ThumbRight never tracked
      if (f.index % 5 == 1) f.b.state[7] = JointState::NotTracked;  // HandLeft lost sometimes
      f.time_s = f.index * (1.0 / 30.0) + 1e-9 * i;
    }
    frames[3].b = Pose(25);  // B out of view
    if (i == 1) {
      t.hands.reset();  // unknown condition
      t.height.reset();
      t.source = TakeSource::Live;
      t.source_detail = "";
    }
    const Id take_id = study.add_take(t, frames);
    Annotation ana;
    ana.take_id = take_id;
    ana.annotator = "ana";
    ana.contact_frame = 10;
    ana.hand_a = Hand::Right;
    ana.hand_b = Hand::Left;
    study.add_annotation(ana);
    ana.contact_frame = 11;  // revised: only this version is exported
    ana.trim_start = 2;
    ana.trim_end = 18;
    ana.accepted = i != 2;
    ana.note = "contact, \"clear\"";
    study.add_annotation(ana);
    Annotation ben;
    ben.take_id = take_id;
    ben.annotator = "ben";
    ben.contact_frame = 12;
    ben.hand_a = Hand::Both;
    study.add_annotation(ben);
    Annotation truth = ben;
    truth.annotator = kSimulatorAnnotator;
    truth.contact_frame = 11;
    study.add_annotation(truth, true);
  }
  Take nite = testing::sample_take("nite-take", c, a);
  nite.layout = "nite2";
  nite.source = TakeSource::Oni;
  nite.source_detail = "session1.oni";
  study.add_take(nite, testing::sample_frames(6, 15));
  // Not exported: a take still recording and a generated one.
  study.begin_take(testing::sample_take("unfinished", a, b));
  Take generated = testing::sample_take("generated", a, b);
  generated.source = TakeSource::Generated;
  generated.generated_from_take = study.find_take("take-0")->id;
  study.add_take(generated, testing::sample_frames(3));
}

void expect_same_annotation(const Annotation& x, const Annotation& y) {
  EXPECT_EQ(x.contact_frame, y.contact_frame);
  EXPECT_EQ(x.hand_a, y.hand_a);
  EXPECT_EQ(x.hand_b, y.hand_b);
  EXPECT_EQ(x.trim_start, y.trim_start);
  EXPECT_EQ(x.trim_end, y.trim_end);
  EXPECT_EQ(x.accepted, y.accepted);
  EXPECT_EQ(x.note, y.note);
}

TEST(CsvRoundTrip, ExportThenImportGivesTheSameTakesFramesAndAnnotations) {
  TempDir dir;
  Study original = Study::create(testing::study_at(dir / "original.pairlab"), {});
  fill_realistic_study(original);
  CsvExportOptions with_notes;
  with_notes.notes = true;
  const CsvExportReport exported = export_csv(original, dir / "csv", with_notes);
  EXPECT_EQ(exported.takes, 5);
  EXPECT_EQ(exported.annotations, 12);

  Study copy = Study::create(testing::study_at(dir / "copy.pairlab"), {});
  const CsvImportReport imported = import_csv(copy, dir / "csv");
  EXPECT_EQ(imported.takes, 5);
  EXPECT_EQ(imported.annotations, 12);
  EXPECT_EQ(imported.participants_created, 3);

  for (const auto& p : original.participants()) {
    const auto q = copy.find_participant(p.code);
    ASSERT_TRUE(q) << p.code;
    EXPECT_EQ(q->height_m, p.height_m);
    EXPECT_EQ(q->handedness, p.handedness);
    EXPECT_EQ(q->consent_date, p.consent_date);
    EXPECT_EQ(q->note, p.note);
  }
  TakeFilter complete;
  complete.status = TakeStatus::Complete;
  const auto takes = original.takes(complete);
  ASSERT_EQ(takes.size(), 5u);
  ASSERT_EQ(copy.takes().size(), 5u);
  for (const Take& t : takes) {
    const auto u = copy.find_take(t.key);
    ASSERT_TRUE(u) << t.key;
    EXPECT_EQ(copy.participant(u->participant_a).code, original.participant(t.participant_a).code);
    EXPECT_EQ(copy.participant(u->participant_b).code, original.participant(t.participant_b).code);
    EXPECT_EQ(u->hands, t.hands);
    EXPECT_EQ(u->height, t.height);
    EXPECT_EQ(u->fps, t.fps);
    EXPECT_EQ(u->layout, t.layout);
    EXPECT_EQ(u->source, t.source);
    EXPECT_EQ(u->source_detail, t.source_detail);
    EXPECT_EQ(u->status, TakeStatus::Complete);
    EXPECT_EQ(copy.frames(u->id), original.frames(t.id)) << t.key;  // bit-identical floats
    for (const std::string who : {"ana", "ben", kSimulatorAnnotator}) {
      const auto x = original.current_annotation(t.id, who);
      const auto y = copy.current_annotation(u->id, who);
      ASSERT_EQ(x.has_value(), y.has_value()) << t.key << " " << who;
      if (x) expect_same_annotation(*x, *y);
    }
  }
  // And a second export of the copy is byte for byte the first.
  export_csv(copy, dir / "csv2", with_notes);
  for (const char* file : {"takes.csv", "frames.csv", "annotations.csv", "participants.csv"}) {
    EXPECT_EQ(file_bytes(dir / "csv2" / file), file_bytes(dir / "csv" / file)) << file;
  }
}

TEST(CsvImport, AcceptsColumnsInAnyOrderUnknownColumnsAndMissingJoints) {
  TempDir dir;
  std::filesystem::create_directories(dir / "csv");
  write_text(dir / "csv" / "takes.csv",
             "\xEF\xBB\xBFlayout,fps,take,comment,participant_b,participant_a,height,hands\r\n"
             "kinect_v2,30,t1,\"first, good\",P09,P08,low,BB\r\n");
  write_text(dir / "csv" / "frames.csv",
             "HandLeft_state,person,HandLeft_x,take,HandLeft_z,frame,HandLeft_y,time_s,extra\n"
             "2,A,0.5,t1,2.5,0,1.25,0,x\n"
             "0,B,,t1,,0,,0,y\n"
             "1,A,0.51,t1,2.49,1,1.24,0.0333,z\n");
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  const auto report = import_csv(study, dir / "csv");
  EXPECT_EQ(report.participants_created, 2);
  const Take t = *study.find_take("t1");
  EXPECT_EQ(t.hands->code(), "BB");
  EXPECT_EQ(t.source, TakeSource::Import);
  const auto frames = study.frames(t.id);
  ASSERT_EQ(frames.size(), 2u);
  const int hand = kinect_v2_layout().index_of("HandLeft");
  EXPECT_EQ(frames[0].a.state[hand], JointState::Tracked);
  EXPECT_EQ(frames[0].a.position(1, hand), 1.25f);
  EXPECT_EQ(frames[1].a.state[hand], JointState::Inferred);
  EXPECT_EQ(frames[0].a.state[0], JointState::NotTracked);  // no SpineBase columns at all
  EXPECT_TRUE(frames[0].b.absent());
  EXPECT_TRUE(frames[1].b.absent());  // no row for B in frame 1
  EXPECT_NE(study.find_participant("P08")->note.find("created by CSV import"), std::string::npos);
}

// Each bad folder: one clear message and the study file byte for byte as before.
class BadCsv : public ::testing::Test {
 protected:
  void SetUp() override {
    {
      Study source = Study::create(testing::study_at(dir / "source.pairlab"), {});
      fill_realistic_study(source);
      CsvExportOptions with_notes;  // the quoted, multi-comma notes are part of what is tested
      with_notes.notes = true;
      export_csv(source, dir / "csv", with_notes);
    }
    {
      Study target = Study::create(testing::study_at(target_path), {});
      Participant p;
      p.code = "P01";
      p.height_m = 1.6234;
      p.consent_date = "2026-11-02";
      target.add_participant(p);
    }
    before = testing::study_state(target_path);
  }

  std::string import_error() {
    std::string message;
    {
      Study target = Study::open(testing::study_at(target_path));
      try {
        import_csv(target, dir / "csv");
      } catch (const StudyError& e) {
        message = e.what();
      }
      EXPECT_EQ(target.takes().size(), 0u);
      EXPECT_EQ(target.participants().size(), 1u);
    }
    EXPECT_EQ(testing::study_state(target_path), before) << "the study changed";
    return message;
  }

  void edit(const std::string& file, const std::function<void(std::vector<std::string>&)>& change) {
    auto lines = lines_of(file_bytes(dir / "csv" / file));
    change(lines);
    write_text(dir / "csv" / file, joined(lines));
  }

  // Replaces the field of `column` on (1-based) line `line`.
  void set_field(const std::string& file, int line, const std::string& column,
                 const std::string& value) {
    edit(file, [&](std::vector<std::string>& lines) {
      const auto header = split_commas(lines[0]);
      const auto at = std::find(header.begin(), header.end(), column) - header.begin();
      auto fields = split_commas(lines[static_cast<std::size_t>(line - 1)]);
      fields[static_cast<std::size_t>(at)] = value;
      lines[static_cast<std::size_t>(line - 1)] = join_commas(fields);
    });
  }

  TempDir dir;
  std::filesystem::path target_path = dir / "target.pairlab";
  std::string before;
};

TEST_F(BadCsv, GoodFolderImportsIntoTheSameTarget) {
  Study target = Study::open(testing::study_at(target_path));
  EXPECT_EQ(import_csv(target, dir / "csv").takes, 5);
}

TEST_F(BadCsv, MissingColumnIsNamed) {
  edit("takes.csv", [](std::vector<std::string>& lines) {
    for (auto& line : lines) {
      auto fields = split_commas(line);
      fields.erase(fields.begin() + 5);  // fps
      line = join_commas(fields);
    }
  });
  EXPECT_EQ(import_error(),
            "takes.csv line 1, column fps: required column 'fps' is missing from the header");
}

TEST_F(BadCsv, UnknownJointNameIsNamed) {
  edit("frames.csv", [](std::vector<std::string>& lines) {
    const auto at = lines[0].find("HandLeft_x");
    lines[0].replace(at, 10, "HandLeftt_x");
  });
  const std::string error = import_error();
  EXPECT_EQ(error.rfind("frames.csv line 1, column HandLeftt_x: unknown joint 'HandLeftt'", 0), 0u)
      << error;
}

TEST_F(BadCsv, NonNumericCoordinateIsNamedWithItsLine) {
  set_field("frames.csv", 17, "HandLeft_x", "abc");
  EXPECT_EQ(import_error(), "frames.csv line 17, column HandLeft_x: 'abc' is not a number");
}

TEST_F(BadCsv, ACoordinateBeyondFloatRangeIsSaidToBeTooLargeNotNotANumber) {
  set_field("frames.csv", 17, "HandLeft_x", "1e39");
  EXPECT_EQ(import_error(),
            "frames.csv line 17, column HandLeft_x: '1e39' is too large or too small for a "
            "32-bit float");
  set_field("frames.csv", 17, "HandLeft_x", "nan");  // not finite: not a number to PairLab
  EXPECT_EQ(import_error(), "frames.csv line 17, column HandLeft_x: 'nan' is not a number");
}

TEST_F(BadCsv, ATimeBeyondDoubleRangeIsSaidToBeTooLarge) {
  set_field("frames.csv", 17, "time_s", "1e400");
  EXPECT_EQ(import_error(),
            "frames.csv line 17, column time_s: '1e400' is too large or too small a number");
}

// The class of issue 27: numbers that are well formed or not, and values no sensor gives. Each
// is refused naming file, line and column, and the study stays as it was (import_error).
TEST_F(BadCsv, EveryImpossibleOrMisspeltNumberIsRefusedNamingFileLineAndColumn) {
  struct Edit {
    std::string file;
    int line;
    std::string column;
    std::string value;
  };
  struct Case {
    std::vector<Edit> edits;
    std::string place;  // the message's start
    std::string why;    // a part of the message after it
  };
  const std::vector<Case> cases = {
      {{{"takes.csv", 2, "fps", "1e-300"}}, "takes.csv line 2, column fps: ", "not a sensor's"},
      {{{"takes.csv", 2, "fps", "1e30"}}, "takes.csv line 2, column fps: ", "1 to 500"},
      {{{"takes.csv", 2, "fps", "0"}}, "takes.csv line 2, column fps: ", "frames per second"},
      {{{"takes.csv", 2, "fps", "-30"}}, "takes.csv line 2, column fps: ", "frames per second"},
      {{{"takes.csv", 2, "fps", "0x1E"}}, "takes.csv line 2, column fps: ", "hexadecimal"},
      {{{"takes.csv", 2, "fps", "030"}}, "takes.csv line 2, column fps: ", "leading zero"},
      {{{"takes.csv", 2, "fps", "inf"}}, "takes.csv line 2, column fps: ", "not a number"},
      {{{"frames.csv", 2, "time_s", "1e308"}, {"frames.csv", 3, "time_s", "1e308"}},
       "frames.csv line 2, column time_s: ",
       "time 1e+308 s is longer after the take's start than any take lasts"},
      {{{"frames.csv", 2, "time_s", "-1"}}, "frames.csv line 2, column time_s: ", "before the"},
      {{{"frames.csv", 2, "time_s", "0x10"}}, "frames.csv line 2, column time_s: ", "hexadecimal"},
      {{{"frames.csv", 4, "time_s", "5"}, {"frames.csv", 5, "time_s", "5"}},
       "frames.csv line 6, column time_s: ",
       "take 'take-0' frame 2: time 0.06666666666666667 s goes back from the frame before's 5 s"},
      {{{"frames.csv", 2, "HandLeft_x", "3.4e38"}},
       "frames.csv line 2, column HandLeft_x: ",
       "3.4e+38 m is not within 20 m of the sensor"},
      {{{"frames.csv", 2, "HandLeft_y", "540"}},
       "frames.csv line 2, column HandLeft_y: ",
       "540 m is not within 20 m"},
      {{{"frames.csv", 2, "HandLeft_z", "-20.5"}},
       "frames.csv line 2, column HandLeft_z: ",
       "-20.5 m"},
      {{{"frames.csv", 2, "HandLeft_x", "+0.5"}},
       "frames.csv line 2, column HandLeft_x: ",
       "has a '+'"},
      {{{"frames.csv", 2, "frame", "00"}}, "frames.csv line 2, column frame: ", "leading zero"},
      {{{"frames.csv", 2, "frame", "1e3"}},
       "frames.csv line 2, column frame: ",
       "is not a whole number"},
      {{{"frames.csv", 2, "host_time_us", "5abc"}},
       "frames.csv line 2, column host_time_us: ",
       "is not a whole number"},
      {{{"participants.csv", 2, "height_m", "1e300"}},
       "participants.csv line 2, column height_m: ",
       "is not a body height"},
      {{{"annotations.csv", 2, "contact_frame", "010"}},
       "annotations.csv line 2, column contact_frame: ",
       "leading zero"},
  };
  std::map<std::string, std::string> original;
  for (const char* file : {"takes.csv", "frames.csv", "participants.csv", "annotations.csv"}) {
    original[file] = file_bytes(dir / "csv" / file);
  }
  for (const Case& c : cases) {
    for (const auto& [file, text] : original) write_text(dir / "csv" / file, text);
    for (const Edit& e : c.edits) set_field(e.file, e.line, e.column, e.value);
    const std::string error = import_error();
    EXPECT_EQ(error.rfind(c.place, 0), 0u) << c.edits[0].value << ": " << error;
    EXPECT_NE(error.find(c.why), std::string::npos) << c.edits[0].value << ": " << error;
  }
}

TEST_F(BadCsv, DuplicateParticipantCodeIsNamed) {
  edit("participants.csv", [](std::vector<std::string>& lines) { lines.push_back(lines[2]); });
  EXPECT_EQ(import_error(),
            "participants.csv line 5, column code: participant code 'P02' appears twice (first "
            "on line 3)");
}

TEST_F(BadCsv, ParticipantThatDisagreesWithTheStudyIsRefused) {
  set_field("participants.csv", 2, "height_m", "1.9");
  const std::string error = import_error();
  EXPECT_EQ(error.rfind("participants.csv line 2, column code: participant 'P01' exists", 0), 0u)
      << error;
}

TEST_F(BadCsv, GapInFramesIsRefused) {
  edit("frames.csv", [](std::vector<std::string>& lines) {
    lines.erase(lines.begin() + 5, lines.begin() + 7);  // frame 2 of take-0, both persons
  });
  const std::string error = import_error();
  EXPECT_EQ(error.rfind("frames.csv, column frame: take 'take-0' has no frame 2", 0), 0u) << error;
}

TEST_F(BadCsv, FrameOfATakeNotInTakesCsvIsRefused) {
  set_field("frames.csv", 4, "take", "ghost");
  EXPECT_EQ(import_error(), "frames.csv line 4, column take: take 'ghost' is not in takes.csv");
}

TEST_F(BadCsv, BadStateShortRowAndUnclosedQuoteAreRefused) {
  set_field("frames.csv", 9, "Head_state", "3");
  EXPECT_EQ(
      import_error().rfind("frames.csv line 9, column Head_state: '3' is not a joint state", 0),
      0u);
  set_field("frames.csv", 9, "Head_state", "0");  // line 9 is frame 3 of B: out of view
  const std::string good_frames = file_bytes(dir / "csv" / "frames.csv");
  edit("frames.csv", [](std::vector<std::string>& lines) { lines[10] = "take-0,4"; });
  const std::string short_row = import_error();
  EXPECT_EQ(short_row.rfind("frames.csv line 11: the row has 2 fields", 0), 0u) << short_row;
  write_text(dir / "csv" / "frames.csv", good_frames);
  edit("annotations.csv", [](std::vector<std::string>& lines) { lines[1] += ",\"open"; });
  const std::string unclosed = import_error();
  EXPECT_NE(unclosed.find("quote opened on line 2"), std::string::npos) << unclosed;
}

TEST_F(BadCsv, ContactBeyondTheTakeAndTakeAlreadyInTheStudyAreRefused) {
  set_field("annotations.csv", 2, "contact_frame", "500");
  EXPECT_EQ(import_error().rfind("annotations.csv line 2, column contact_frame: frame 500", 0), 0u);
  set_field("annotations.csv", 2, "contact_frame", "5");
  {
    Study target = Study::open(testing::study_at(target_path));
    Participant p;
    p.code = "P77";
    const Id x = target.add_participant(p);
    target.add_take(testing::sample_take("take-2", x, target.find_participant("P01")->id), {});
  }
  Study target = Study::open(testing::study_at(target_path));
  try {
    import_csv(target, dir / "csv");
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_EQ(std::string(e.what()),
              "takes.csv line 4, column take: take 'take-2' already exists in the study");
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.column(), "take");
  }
  EXPECT_EQ(target.takes().size(), 1u);
}

TEST(CsvText, FloatsAndDoublesRoundTripExactly) {
  for (float v : {0.1f, 1.0f / 3.0f, -2.7182817f, 1e-7f, 123456.79f, 3.4028235e38f}) {
    TempDir dir;
    {
      CsvWriter out(dir / "f.csv");
      out.field(v);
      out.field(static_cast<double>(v) / 7.0);
      out.end_row();
      out.close();
    }
    CsvReader in(dir / "f.csv", "f.csv");
    std::vector<std::string> fields;
    ASSERT_TRUE(in.next(fields));
    EXPECT_EQ(*read_float_cell(fields[0], nullptr), v);
    EXPECT_EQ(*read_number_cell(fields[1], nullptr), static_cast<double>(v) / 7.0);
  }
  std::string why;
  EXPECT_FALSE(read_float_cell("nan", &why));
  EXPECT_EQ(why, "'nan' is not a number");
  EXPECT_FALSE(read_float_cell("1.5x", nullptr));
  EXPECT_FALSE(read_float_cell("", nullptr));
  EXPECT_FALSE(read_float_cell("1e39", &why));
  EXPECT_EQ(why, "'1e39' is too large or too small for a 32-bit float");
  EXPECT_EQ(read_float_cell(" 0.5 ", nullptr), 0.5f);  // a cell's spaces are not the number's
}

TEST(CsvText, QuotedFieldsMayHoldCommasQuotesAndLineBreaks) {
  TempDir dir;
  write_text(dir / "q.csv", "a,\"b,\"\"c\"\"\nd\",e\r\n\r\nx,,\"\"\n");
  CsvReader in(dir / "q.csv", "q.csv");
  std::vector<std::string> fields;
  ASSERT_TRUE(in.next(fields));
  EXPECT_EQ(fields, (std::vector<std::string>{"a", "b,\"c\"\nd", "e"}));
  ASSERT_TRUE(in.next(fields));
  EXPECT_EQ(in.line(), 4);
  EXPECT_EQ(fields, (std::vector<std::string>{"x", "", ""}));
  EXPECT_FALSE(in.next(fields));
}

}  // namespace
}  // namespace pairlab
