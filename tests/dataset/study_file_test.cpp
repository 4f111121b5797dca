// Opening files that are not (current) studies: refused with a clear message, left as they were.
#include "dataset/study_file.h"

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>

#include "dataset/study.h"
#include "fixtures.h"
#include "schema/migrations.h"

namespace pairlab {
namespace {

using testing::file_bytes;
using testing::TempDir;

std::string open_error(const std::filesystem::path& path) {
  try {
    Study::open(path);
  } catch (const StudyError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(StudyFileRefusal, TextFileIsRefusedAndLeftUntouched) {
  TempDir dir;
  const auto path = dir / "notes.txt";
  { std::ofstream(path) << "participant,height\nP01,1.70\n"; }
  const std::string before = file_bytes(path);
  const std::string error = open_error(path);
  EXPECT_TRUE(contains(error, "is not a PairLab study (not an SQLite database)")) << error;
  EXPECT_TRUE(contains(error, path.string())) << error;
  EXPECT_EQ(file_bytes(path), before);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

TEST(StudyFileRefusal, EmptyFileAndMissingFileAreRefused) {
  TempDir dir;
  const auto empty = dir / "empty.pairlab";
  { std::ofstream touch(empty); }
  EXPECT_TRUE(contains(open_error(empty), "is empty")) << open_error(empty);
  EXPECT_EQ(std::filesystem::file_size(empty), 0u);
  const auto missing = dir / "missing.pairlab";
  EXPECT_TRUE(contains(open_error(missing), "no study file at")) << open_error(missing);
  EXPECT_FALSE(std::filesystem::exists(missing));
}

TEST(StudyFileRefusal, ForeignSqliteDatabaseIsRefusedAndLeftUntouched) {
  TempDir dir;
  const auto path = dir / "other.db";
  {
    SQLite::Database db(path.string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    db.exec("CREATE TABLE participant (code TEXT); INSERT INTO participant VALUES ('x')");
  }
  const std::string before = file_bytes(path);
  const std::string error = open_error(path);
  EXPECT_TRUE(contains(error, "is an SQLite database but not a PairLab study")) << error;
  EXPECT_EQ(file_bytes(path), before);
}

TEST(StudyFileRefusal, StudyFromNewerPairLabIsRefusedAndLeftUntouched) {
  TempDir dir;
  const auto path = dir / "future.pairlab";
  { Study::create(path, {}); }
  auto future = schema::migrations();
  future.push_back({Study::schema_version() + 1, "9999_future",
                    "CREATE TABLE hologram (id INTEGER PRIMARY KEY);"});
  study_file::upgrade(path, future);
  const std::string before = file_bytes(path);
  const std::string error = open_error(path);
  EXPECT_TRUE(contains(error, "was written by a newer PairLab (study schema version " +
                                  std::to_string(Study::schema_version() + 1)))
      << error;
  EXPECT_EQ(file_bytes(path), before);
}

TEST(StudyFileRefusal, CreateRefusesAnExistingFile) {
  TempDir dir;
  const auto path = dir / "notes.txt";
  { std::ofstream(path) << "keep me"; }
  EXPECT_THROW(Study::create(path, {}), StudyError);
  EXPECT_EQ(file_bytes(path), "keep me");
}

TEST(StudyFileUpgrade, OlderStudyIsUpgradedOnOpenKeepingItsData) {
  // A file at version 0 (only the application id) is what an older build that knew no
  // migration wrote; opening applies every migration.
  TempDir dir;
  const auto path = dir / "old.pairlab";
  EXPECT_EQ(study_file::create(path, {}), 0);
  Study study = Study::open(path);
  EXPECT_EQ(study.info().schema_version, Study::schema_version());
  EXPECT_EQ(study.conditions().size(), 15u);
}

TEST(StudyFileUpgrade, UpgradeFromPreviousVersionKeepsRowsAndAppliesTheNewMigration) {
  // Build a file at version N with the real migrations, then upgrade it with a list that has
  // one more: the runner must apply only that one, in a transaction, keeping the rows.
  TempDir dir;
  const auto path = dir / "s.pairlab";
  {
    Study study = Study::create(path, {});
    testing::add_two_participants(study);
  }
  auto next = schema::migrations();
  next.push_back({Study::schema_version() + 1, "9999_nicknames",
                  "ALTER TABLE participant ADD COLUMN nickname TEXT NOT NULL DEFAULT 'n';"});
  EXPECT_EQ(study_file::check(path, Study::schema_version() + 1), Study::schema_version());
  EXPECT_EQ(study_file::upgrade(path, next), Study::schema_version() + 1);
  SQLite::Database db(path.string());
  EXPECT_EQ(db.execAndGet("SELECT count(*) FROM participant WHERE nickname = 'n'").getInt(), 2);
  EXPECT_EQ(db.execAndGet("PRAGMA user_version").getInt(), Study::schema_version() + 1);
}

TEST(StudyFileUpgrade, FailingMigrationLeavesTheStudyAtItsVersion) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  {
    Study study = Study::create(path, {});
    testing::add_two_participants(study);
  }
  auto broken = schema::migrations();
  broken.push_back({Study::schema_version() + 1, "9999_broken",
                    "CREATE TABLE fine (id INTEGER); ALTER TABLE nowhere ADD COLUMN x;"});
  EXPECT_THROW(study_file::upgrade(path, broken), StudyError);
  Study study = Study::open(path);
  EXPECT_EQ(study.info().schema_version, Study::schema_version());
  EXPECT_EQ(study.participants().size(), 2u);
  SQLite::Database db(path.string());
  EXPECT_EQ(db.execAndGet("SELECT count(*) FROM sqlite_master WHERE name = 'fine'").getInt(), 0);
}

TEST(StudyFileFormat, FileCarriesTheApplicationIdAndWal) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  { Study::create(path, {}); }
  SQLite::Database db(path.string());
  EXPECT_EQ(db.execAndGet("PRAGMA application_id").getInt(), study_file::kApplicationId);
  EXPECT_EQ(db.execAndGet("PRAGMA journal_mode").getString(), "wal");
}

TEST(StudyFileFormat, AnnotationsAndFramesRefuseChangesEvenThroughRawSql) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  {
    Study study = Study::create(path, {});
    auto [a, b] = testing::add_two_participants(study);
    const Id take_id = study.add_take(testing::sample_take("t1", a, b), testing::sample_frames(3));
    Annotation note;
    note.take_id = take_id;
    note.annotator = "ana";
    note.contact_frame = 1;
    study.add_annotation(note);
  }
  SQLite::Database db(path.string(), SQLite::OPEN_READWRITE);
  EXPECT_THROW(db.exec("UPDATE annotation SET contact_frame = 2"), SQLite::Exception);
  EXPECT_THROW(db.exec("DELETE FROM annotation"), SQLite::Exception);
  EXPECT_THROW(db.exec("UPDATE frame SET time_s = 0"), SQLite::Exception);
  EXPECT_THROW(db.exec("DELETE FROM frame"), SQLite::Exception);
  EXPECT_THROW(
      db.exec("INSERT INTO participant (code, height_m, handedness) VALUES ('P9', 1.7, 'X')"),
      SQLite::Exception);
  EXPECT_EQ(db.execAndGet("SELECT count(*) FROM annotation").getInt(), 1);
}

}  // namespace
}  // namespace pairlab

namespace pairlab {
namespace {

TEST(StudyFileFormat, DamagedFrameBlobIsReportedWithTakeAndFrame) {
  testing::TempDir dir;
  const auto path = dir / "s.pairlab";
  Id take_id = 0;
  {
    Study study = Study::create(path, {});
    auto [a, b] = testing::add_two_participants(study);
    take_id = study.begin_take(testing::sample_take("t1", a, b));
    study.append_frames(take_id, testing::sample_frames(3));
  }
  {
    SQLite::Database db(path.string(), SQLite::OPEN_READWRITE);
    db.exec("INSERT INTO frame (take_id, idx, time_s, blob) VALUES (" + std::to_string(take_id) +
            ", 3, 0.1, x'01190300')");
  }
  Study study = Study::open(path);
  try {
    study.frames(take_id);
    FAIL();
  } catch (const StudyError& e) {
    EXPECT_STREQ(e.what(), ("frame 3 of take " + std::to_string(take_id) +
                            ": frame blob has 4 bytes, expected 654")
                               .c_str());
  }
}

}  // namespace
}  // namespace pairlab
