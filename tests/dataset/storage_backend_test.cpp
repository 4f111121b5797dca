// The storage seam: where a study is, the two engines' schemas, and the rules each engine
// keeps by itself, even for a program that bypasses PairLab's API.
#include <gtest/gtest.h>

#include <memory>

#include "backend.h"
#include "dataset/storage_postgresql.h"
#include "dataset/storage_sqlite.h"
#include "fixtures.h"
#include "schema/migrations.h"

namespace pairlab {
namespace {

using testing::TempDir;

TEST(StudyLocationText, FilePathsAndServerUrisAreToldApart) {
  EXPECT_FALSE(StudyLocation::parse("lab/study.pairlab").is_server());
  EXPECT_EQ(StudyLocation::parse("lab/study.pairlab").file(), "lab/study.pairlab");
  const auto server = StudyLocation::parse("postgresql://ana@lab-server:5433/pairlab");
  EXPECT_TRUE(server.is_server());
  EXPECT_EQ(server.text(), "postgresql://ana@lab-server:5433/pairlab");
  EXPECT_TRUE(StudyLocation::parse("postgres:///pairlab?service=lab").is_server());
  // A path that spells a URI is the server study, as Study::open reads it.
  EXPECT_FALSE(StudyLocation(std::filesystem::path("postgresql:")).is_server());
  EXPECT_TRUE(StudyLocation(std::filesystem::path("postgresql://lab/x")).is_server());
}

TEST(StudyLocationText, APasswordInTheLocationIsRefusedWithWhereItBelongs) {
  for (const char* text : {"postgresql://ana:secret@lab-server/pairlab",
                           "postgresql://lab-server/pairlab?user=ana&password=secret",
                           "postgres://lab-server/pairlab?sslmode=require&PASSWORD=x"}) {
    try {
      StudyLocation::parse(text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const StudyError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("~/.pgpass"), std::string::npos) << message;
      EXPECT_EQ(message.find("secret"), std::string::npos)
          << "the password was echoed: " << message;
    }
  }
  // A user name alone, or an '@' in an option, is no password.
  EXPECT_NO_THROW(StudyLocation::parse("postgresql://ana@lab-server/pairlab"));
  EXPECT_NO_THROW(StudyLocation::parse("postgresql://lab-server/pairlab?application_name=a:b"));
}

TEST(StudySchemaTwins, EveryMigrationHasItsPostgresqlTwinWithTheSameNumberAndName) {
  const auto& sqlite = schema::migrations();
  const auto& postgresql = schema::postgresql_migrations();
  ASSERT_EQ(sqlite.size(), postgresql.size())
      << "schema/ and schema/postgresql/ must hold the same migrations (add the twin of the "
         "newest one in schema/postgresql/)";
  for (std::size_t i = 0; i < sqlite.size(); ++i) {
    EXPECT_EQ(sqlite[i].version, postgresql[i].version);
    EXPECT_EQ(sqlite[i].name, postgresql[i].name);
  }
}

TEST(PostgresqlPlaceholders, QuestionMarksBecomeNumberedParametersOutsideQuotes) {
  int count = 0;
  EXPECT_EQ(storage::postgresql_placeholders("SELECT ? WHERE a = ? AND b = '?'", &count),
            "SELECT $1 WHERE a = $2 AND b = '?'");
  EXPECT_EQ(count, 2);
  EXPECT_EQ(storage::postgresql_placeholders("WHERE t = ?1 AND u = ?1 AND \"w?\" = ?", &count),
            "WHERE t = $1 AND u = $1 AND \"w?\" = $2");
  EXPECT_EQ(count, 2);
}

// A raw connection of the run's engine to the study at `path`: what a tool that bypasses
// PairLab would have.
std::unique_ptr<storage::Connection> raw_connection(const std::filesystem::path& path) {
  const StudyLocation where = testing::study_at(path);
  if (where.is_server()) return storage::open_postgresql(where.uri(), true);
  return storage::open_sqlite(where.file(), true);
}

void expect_refused(storage::Connection& db, const std::string& sql, const std::string& why) {
  try {
    db.exec(sql);
    ADD_FAILURE() << sql << " was accepted";
  } catch (const storage::Error& e) {
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << sql << ": " << e.what();
  }
}

TEST(EngineRules, RecordedDataAnnotationsAndSplitsCannotBeChangedEvenBypassingPairLab) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  {
    Study study = Study::create(testing::study_at(path), {});
    const auto [a, b] = testing::add_two_participants(study);
    const Id take = study.add_take(testing::sample_take("t1", a, b), testing::sample_frames(5));
    const Id other = study.add_take(testing::sample_take("t2", a, b), testing::sample_frames(5));
    Annotation annotation;
    annotation.take_id = take;
    annotation.annotator = "ana";
    annotation.contact_frame = 2;
    study.add_annotation(annotation);
    Split split;
    split.name = "s";
    split.train = {take};
    split.test = {other};
    study.add_split(split);
  }
  auto db = raw_connection(path);
  expect_refused(*db, "UPDATE annotation SET note = 'changed'", "append-only");
  expect_refused(*db, "DELETE FROM annotation", "append-only");
  expect_refused(*db, "UPDATE split_member SET role = 'test'", "splits never change");
  expect_refused(*db, "UPDATE frame SET time_s = 0", "recorded frames never change");
  expect_refused(*db, "DELETE FROM take", "only generated takes may be deleted");
  expect_refused(*db, "DELETE FROM condition WHERE id = 1", "the condition grid is fixed");
  db.reset();
  Study study = Study::open(testing::study_at(path));
  EXPECT_EQ(study.annotation_history(study.find_take("t1")->id).size(), 1u);
  EXPECT_EQ(study.frames(study.find_take("t1")->id).size(), 5u);
  EXPECT_EQ(study.find_split("s")->train.size(), 1u);
}

// `pairlab live --record` keeps which model played B; nothing may rewrite that afterwards.
TEST(EngineRules, ALiveTakeNamesItsModelForGoodAndOnlyLiveTakesDo) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  Id model = 0;
  {
    Study study = Study::create(testing::study_at(path), {});
    const auto [a, b] = testing::add_two_participants(study);
    const Id real = study.add_take(testing::sample_take("t1", a, b), testing::sample_frames(3));
    const Id other = study.add_take(testing::sample_take("t2", a, b), testing::sample_frames(3));
    Split split;
    split.name = "s";
    split.train = {real};
    split.test = {other};
    TrainingRun run;
    run.split_id = study.add_split(split);
    run.method = "proposed";
    run.status = RunStatus::Complete;
    model = study.add_model(study.add_run(run), "final", {1, 2, 3});

    Take live = testing::sample_take("live-1", a, b);
    live.source = TakeSource::Live;
    live.live_partner_model = model;
    const Id live_id = study.add_take(live, testing::sample_frames(3));
    EXPECT_EQ(study.take(live_id).live_partner_model, std::optional<Id>(model));
    EXPECT_TRUE(study.take(live_id).has_generated_partner());
    EXPECT_FALSE(study.take(real).live_partner_model);

    Take virtual_take = testing::sample_take("virtual-1", a, b);
    virtual_take.live_partner_model = model;
    EXPECT_THROW(study.add_take(virtual_take, testing::sample_frames(3)), StudyError);
    Take unknown_model = testing::sample_take("live-2", a, b);
    unknown_model.source = TakeSource::Live;
    unknown_model.live_partner_model = model + 100;
    EXPECT_THROW(study.add_take(unknown_model, testing::sample_frames(3)), StudyError);
    EXPECT_FALSE(study.find_take("virtual-1"));
    EXPECT_FALSE(study.find_take("live-2"));
  }
  auto db = raw_connection(path);
  expect_refused(*db, "UPDATE live_partner SET model_id = model_id", "never changes");
  expect_refused(*db, "DELETE FROM live_partner", "never changes");
  expect_refused(*db,
                 "INSERT INTO live_partner (take_id, model_id) SELECT id, " +
                     std::to_string(model) + " FROM take WHERE key = 't1'",
                 "only live takes have a live partner");
}

TEST(EngineRules, AStudyIsCreatedOnceAndAnythingElseIsRefused) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  { Study::create(testing::study_at(path), {}); }
  EXPECT_THROW(Study::create(testing::study_at(path), {}), StudyError);
  EXPECT_THROW(Study::open(testing::study_at(dir / "never-made.pairlab")), StudyError);
  EXPECT_EQ(Study::open(testing::study_at(path)).info().schema_version, Study::schema_version());
}

}  // namespace
}  // namespace pairlab
