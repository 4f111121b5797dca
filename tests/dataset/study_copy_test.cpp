// pairlab copy: a study from one engine to the other and back is the same study, row for row;
// an interrupted copy is finished by running it again; another study is never overwritten.
#include "dataset/study_copy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <set>

#include "backend.h"
#include "dataset/csv.h"
#include "dataset/storage_postgresql.h"
#include "dataset/storage_sqlite.h"
#include "fixtures.h"

namespace pairlab {
namespace {

using testing::TempDir;

// A bit of everything a study holds, with awkward values (doubles, empty and NULL fields).
void fill(Study& study, const std::string& prefix) {
  const auto [a, b] = testing::add_two_participants(study);
  const Id pairing = study.add_pairing(a, b);
  PlanCell cell;
  cell.pairing_id = pairing;
  cell.condition_id = 4;
  cell.repetition = 1;
  const Id cell_id = study.add_plan_cell(cell);
  Take planned = testing::sample_take(prefix + "planned", 0, 0);
  planned.plan_cell_id = cell_id;
  const Id take = study.add_take(planned, testing::sample_frames(12));
  const Id other =
      study.add_take(testing::sample_take(prefix + "free", a, b), testing::sample_frames(7));
  Annotation annotation;
  annotation.take_id = take;
  annotation.annotator = "ana";
  annotation.contact_frame = 5;
  annotation.hand_a = Hand::Right;
  annotation.accepted = true;
  annotation.confidence = 0.1 + 0.2;
  annotation.note = "quote \" and, comma";
  study.add_annotation(annotation);
  annotation.contact_frame = 6;
  annotation.accepted.reset();
  study.add_annotation(annotation);
  CleaningStep step;
  step.take_id = take;
  step.operation = "smooth";
  step.parameters = R"({"window": 5})";
  step.annotator = "ana";
  study.add_cleaning_step(step);
  Split split;
  split.name = prefix + "split";
  split.seed = 42;
  split.test_fraction = 1.0 / 3.0;
  split.train = {take};
  split.test = {other};
  TrainingRun run;
  run.split_id = study.add_split(split);
  run.method = "proposed";
  run.hyperparameters = R"({"epochs": 3})";
  run.status = RunStatus::Complete;
  run.seconds = 12.25;
  const Id run_id = study.add_run(run);
  const Id model = study.add_model(run_id, "m", {0, 1, 2, 255, 0});
  Take live = testing::sample_take(prefix + "live", a, b);
  live.source = TakeSource::Live;
  live.live_partner_model = model;
  study.add_take(live, testing::sample_frames(4));
  study.add_metrics({{run_id, std::nullopt, "rmse_cm", "", 3.14159265358979},
                     {run_id, take, "rmse_cm", "y0=true", 1e-300}});
  PendingRun queued;
  queued.split_id = run.split_id;
  queued.method = "vogt";
  queued.seed = 3;
  study.add_pending_runs({queued, queued});
  TrainingRun claimed = study.claim_pending_run().value();
  claimed.status = RunStatus::Complete;
  study.update_run(claimed);
  study.set_setting(prefix + "seed", "7");
  KeptDraft draft;
  draft.annotation = annotation;
  draft.annotation.annotator = "bo";
  study.keep_draft(draft);
}

// The names of the tables a new study of this run's engine holds, read as a tool that
// bypasses PairLab would (the engine's own catalogue, not PairLab's list).
std::set<std::string> tables_of_a_new_study(const std::filesystem::path& path) {
  const std::filesystem::path at = testing::study_at(path);
  { Study::create(at, {}); }
  const StudyLocation where(at);
  const auto db = where.is_server() ? storage::open_postgresql(where.uri(), false)
                                    : storage::open_sqlite(where.file(), false);
  auto& q = db->prepare(db->dialect() == storage::Dialect::SQLite
                            ? "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT "
                              "LIKE 'sqlite!_%' ESCAPE '!'"
                            : "SELECT table_name FROM information_schema.tables WHERE "
                              "table_schema = current_schema() AND table_type = 'BASE TABLE'");
  std::set<std::string> names;
  while (q.step()) names.insert(q.column_text(0));
  q.reset();
  return names;
}

TEST(StudyCopy, EveryTableOfANewStudyIsCopiedOrLeftOutForAReason) {
  TempDir dir;
  const std::set<std::string> tables = tables_of_a_new_study(dir / "s.pairlab");
  ASSERT_GT(tables.size(), 10u);
  std::set<std::string> accounted;
  for (const std::string& name : copied_tables()) {
    EXPECT_TRUE(accounted.insert(name).second) << name << " is copied twice";
    EXPECT_TRUE(tables.count(name)) << name << " is copied but no study has it";
  }
  for (const TableLeftOut& table : tables_left_out()) {
    EXPECT_TRUE(accounted.insert(table.name).second) << table.name << " is copied and left out";
    EXPECT_GT(std::string(table.reason).size(), 20u) << table.name << " is left out for no reason";
  }
  for (const std::string& name : tables) {
    EXPECT_TRUE(accounted.count(name))
        << "the schema's table " << name
        << " is neither copied nor left out: add it to kTables (dataset/study_copy.cpp) after "
           "the tables it refers to, or to tables_left_out() with the reason";
  }
}

// A row goes over after the rows it refers to, or the destination's foreign keys refuse it.
TEST(StudyCopy, EveryTableIsCopiedAfterTheTablesItRefersTo) {
  if (testing::on_server()) GTEST_SKIP() << "SQLite's catalogue names the references";
  TempDir dir;
  const auto path = dir / "s.pairlab";
  { Study::create(path, {}); }
  const auto db = storage::open_sqlite(path, false);
  auto& q = db->prepare("SELECT DISTINCT \"table\" FROM pragma_foreign_key_list(?)");
  std::set<std::string> before;
  for (const TableLeftOut& table : tables_left_out()) before.insert(table.name);
  for (const std::string& name : copied_tables()) {
    q.bind(1, name);
    while (q.step()) {
      const std::string parent = q.column_text(0);
      EXPECT_TRUE(before.count(parent) || parent == name)
          << name << " refers to " << parent << ", which is copied after it";
    }
    q.reset();
    before.insert(name);
  }
}

TEST(StudyCopy, AStudyCopiedToTheOtherEngineAndBackHasTheSameRowsAndExportsTheSame) {
  TempDir dir;
  const std::filesystem::path source = dir / "source.pairlab";
  {
    Study study = Study::create(source, {});
    fill(study, "");
  }
  // On the server run the middle study is on the server: file -> server -> file.
  const std::filesystem::path middle = testing::study_at(dir / "middle.pairlab");
  const std::filesystem::path back = dir / "back.pairlab";
  copy_study(source, middle);
  copy_study(middle, back);
  const auto rows = study_rows(source);
  EXPECT_GT(rows.size(), 40u);
  EXPECT_EQ(std::count_if(rows.begin(), rows.end(),
                          [](const std::string& r) { return r.rfind("live_partner:", 0) == 0; }),
            1)
      << "the live take's model is copied";
  EXPECT_EQ(std::count_if(rows.begin(), rows.end(),
                          [](const std::string& r) { return r.rfind("pending_run:", 0) == 0; }),
            2)
      << "the pending runs are copied, with their claims";
  EXPECT_EQ(study_rows(middle), rows);
  EXPECT_EQ(study_rows(back), rows);
  export_csv(Study::open(source, StudyAccess::ReadOnly), dir / "csv-source");
  export_csv(Study::open(back, StudyAccess::ReadOnly), dir / "csv-back");
  for (const char* file : {"takes.csv", "frames.csv", "annotations.csv", "participants.csv"}) {
    EXPECT_EQ(testing::file_bytes(dir / "csv-back" / file),
              testing::file_bytes(dir / "csv-source" / file))
        << file;
  }
  // The copy is a working study: new rows get new ids after the copied ones.
  Study copy = Study::open(middle);
  Participant p;
  p.code = "P03";
  p.height_m = 1.7;
  EXPECT_EQ(copy.add_participant(p), 3);
}

TEST(StudyCopy, AnInterruptedCopyIsFinishedByRunningItAgain) {
  TempDir dir;
  const std::filesystem::path source = dir / "source.pairlab";
  {
    Study study = Study::create(source, {});
    fill(study, "");
  }
  const std::filesystem::path copy = testing::study_at(dir / "copy.pairlab");
  EXPECT_THROW(copy_study(source, copy,
                          [](const std::string& table) {
                            if (table == "annotation") throw StudyError("interrupted");
                          }),
               StudyError);
  if (testing::on_server()) {
    EXPECT_TRUE(Study::open(copy).setting(kUnfinishedCopy)) << "marked unfinished";
  } else {
    // A new file is built aside: nothing at its name until the copy is whole.
    EXPECT_FALSE(std::filesystem::exists(copy));
  }
  const StudyCopyReport report = copy_study(source, copy);
  if (testing::on_server()) {
    EXPECT_GT(report.rows_kept, 0) << "what the first run copied was kept";
  }
  EXPECT_EQ(report.rows_compared, static_cast<long long>(study_rows(source).size()));
  EXPECT_EQ(study_rows(copy), study_rows(source));
  // Later work on the source is brought over by copying again.
  {
    Study study = Study::open(source);
    const auto takes = study.takes();
    study.set_take_status(takes.front().id, TakeStatus::Interrupted);
    Annotation later;
    later.take_id = takes.back().id;
    later.annotator = "cy";
    study.add_annotation(later);
  }
  copy_study(source, copy);
  EXPECT_EQ(study_rows(copy), study_rows(source));
}

TEST(StudyCopy, ADestinationHoldingAnotherStudyIsRefusedAndKeptAsItWas) {
  TempDir dir;
  const std::filesystem::path source = dir / "source.pairlab";
  {
    Study study = Study::create(source, {});
    fill(study, "");
  }
  const std::filesystem::path other = testing::study_at(dir / "other.pairlab");
  {
    StudyInfo info;
    info.name = "someone else's";
    Study study = Study::create(other, info);
    fill(study, "theirs-");
  }
  const auto before = study_rows(other);
  try {
    copy_study(source, other);
    ADD_FAILURE() << "copied over another study";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("holds another study"), std::string::npos) << e.what();
  }
  EXPECT_EQ(study_rows(other), before);
}

}  // namespace
}  // namespace pairlab
