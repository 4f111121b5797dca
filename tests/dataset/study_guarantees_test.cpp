// What the study file guarantees a user across processes: nothing another process
// acknowledged is lost because this one opened the file again; read-only studies are read
// without leaving files; damage is found before anything is written; dead writers' takes and
// runs read as interrupted everywhere.
#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>
#include <pwd.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <functional>

#include "backend.h"
#include "dataset/study.h"
#include "dataset/study_file.h"
#include "dataset/study_integrity.h"
#include "fixtures.h"
#include "schema/migrations.h"

namespace pairlab {
namespace {

using testing::file_bytes;
using testing::TempDir;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Runs `work` in a forked child and returns its exit code (0 when it returned true). Only for
// children that need no other process's view of SQLite's locks: a forked child inherits this
// process's lock bookkeeping, so the cross-process tests run real programs (tests/cli).
int in_child(const std::function<bool()>& work) {
  const pid_t child = ::fork();
  if (child == 0) {
    bool ok = false;
    try {
      ok = work();
    } catch (...) {
      ok = false;
    }
    ::_exit(ok ? 0 : 1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs `work` in a child that cannot write `folder` or what is in it: as root (where
// permissions do not bind) the child becomes `nobody`; otherwise the folder is made read-only.
int as_reader_without_write_access(const std::filesystem::path& folder,
                                   const std::function<bool()>& work) {
  if (::geteuid() == 0) {
    ::chmod(folder.c_str(), 0755);
    for (auto& entry : std::filesystem::directory_iterator(folder)) {
      ::chmod(entry.path().c_str(), 0644);
    }
    return in_child([&] {
      const passwd* nobody = ::getpwnam("nobody");
      if (!nobody || ::setgid(nobody->pw_gid) != 0 || ::setuid(nobody->pw_uid) != 0) return false;
      return work();
    });
  }
  ::chmod(folder.c_str(), 0555);
  const int code = in_child(work);
  ::chmod(folder.c_str(), 0755);
  return code;
}

Participant participant(const std::string& code) {
  Participant p;
  p.code = code;
  p.height_m = 1.7;
  return p;
}

TEST(ReadOnlyStudy, IsReadFromAReadOnlyFolderWithoutLeavingFiles) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  {
    Study study = Study::create(path, {});
    study.add_participant(participant("P01"));
  }
  ASSERT_FALSE(std::filesystem::exists(path.string() + "-wal"));
  ASSERT_FALSE(std::filesystem::exists(path.string() + "-shm"));
  std::string write_error;
  const int code = as_reader_without_write_access(dir.path(), [&] {
    Study study = Study::open(path, StudyAccess::ReadOnly);
    if (study.participants().size() != 1) return false;
    try {
      study.add_participant(participant("P02"));
      return false;
    } catch (const StudyError& e) {
      if (!contains(e.what(), "opened for reading only")) return false;
    }
    try {
      Study::open(path);  // for writing
      return false;
    } catch (const StudyError& e) {
      return contains(e.what(), "read-only");
    }
  });
  EXPECT_EQ(code, 0);
  EXPECT_FALSE(std::filesystem::exists(path.string() + "-shm")) << "a reader left a -shm behind";
  EXPECT_FALSE(std::filesystem::exists(path.string() + "-wal"));
  Study study = Study::open(path);  // writable again for its owner
  study.add_participant(participant("P02"));
  EXPECT_EQ(study.participants().size(), 2u);
}

TEST(ReadOnlyStudy, WriteProtectedStudyIsReadWithoutLeavingAShmThatWouldBlockWritersLater) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  {
    Study study = Study::create(path, {});
    study.add_participant(participant("P01"));
  }
  ASSERT_EQ(::chmod(path.c_str(), 0444), 0);
  {
    Study reader = Study::open(path, StudyAccess::ReadOnly);
    EXPECT_EQ(reader.participants().size(), 1u);
    EXPECT_FALSE(std::filesystem::exists(path.string() + "-shm"));
  }
  EXPECT_FALSE(std::filesystem::exists(path.string() + "-shm"));
  ASSERT_EQ(::chmod(path.c_str(), 0644), 0);
  Study writer = Study::open(path);
  writer.add_participant(participant("P02"));
  EXPECT_EQ(Study::open(path, StudyAccess::ReadOnly).participants().size(), 2u);
}

TEST(ReadOnlyStudy, ReaderSeesWhatAWriterCommittedMeanwhile) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  Study writer = Study::create(testing::study_at(path), {});
  Study reader = Study::open(testing::study_at(path), StudyAccess::ReadOnly);
  writer.add_participant(participant("P01"));
  EXPECT_EQ(reader.participants().size(), 1u);
}

// Overwrites page `page` (1-based) of a closed study with bytes that are no b-tree page.
void damage_page(const std::filesystem::path& path, int page) {
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  file.seekp(static_cast<std::streamoff>(page - 1) * 4096);
  std::string junk(4096, '\0');
  for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<char>((i * 131 + 7) % 251);
  file.write(junk.data(), static_cast<std::streamsize>(junk.size()));
}

TEST(DamagedStudy, IsRefusedForWritingUnchangedAndCheckLocatesTheDamage) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  {
    Study study = Study::create(path, {});
    auto [a, b] = testing::add_two_participants(study);
    for (int i = 0; i < 6; ++i) {
      study.add_take(testing::sample_take("t" + std::to_string(i), a, b),
                     testing::sample_frames(40));
    }
  }
  ASSERT_TRUE(check_study(path).ok());
  const auto pages = static_cast<int>(std::filesystem::file_size(path) / 4096);
  ASSERT_GT(pages, 20);
  damage_page(path, pages / 2);
  const std::string before = file_bytes(path);
  ASSERT_EQ(in_child([&] {
              try {
                Study::open(path);
                return false;
              } catch (const StudyError& e) {
                return contains(e.what(), "is damaged") && contains(e.what(), "pairlab check");
              }
            }),
            0);
  EXPECT_EQ(file_bytes(path), before) << "a damaged study was written to";
  const StudyCheck check = check_study(path);
  EXPECT_FALSE(check.ok());
  EXPECT_FALSE(check.sqlite.empty());
}

TEST(DamagedStudy, CheckNamesTheTakeWhoseFramesBrokeAnInvariant) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  {
    Study study = Study::create(path, {});
    auto [a, b] = testing::add_two_participants(study);
    study.add_take(testing::sample_take("good", a, b), testing::sample_frames(10));
    study.add_take(testing::sample_take("holed", a, b), testing::sample_frames(10));
    study.add_take(testing::sample_take("miscounted", a, b), testing::sample_frames(10));
  }
  {
    // What a tool that bypasses PairLab could do.
    SQLite::Database db(path.string(), SQLite::OPEN_READWRITE);
    db.exec("DROP TRIGGER frame_delete_only_generated");
    db.exec("DELETE FROM frame WHERE take_id = 2 AND idx = 4");
    db.exec("UPDATE take SET frame_count = 9 WHERE id = 2");
    db.exec("UPDATE take SET frame_count = 12 WHERE id = 3");
  }
  const StudyCheck check = check_study(path);
  EXPECT_TRUE(check.sqlite.empty());
  ASSERT_EQ(check.invariants.size(), 2u);
  EXPECT_TRUE(contains(check.invariants[0], "take 2 (holed): frames are not contiguous"))
      << check.invariants[0];
  EXPECT_TRUE(contains(check.invariants[1], "take 3 (miscounted): frame_count says 12, 10"))
      << check.invariants[1];
}

TEST(DeadWriters, RunOfAKilledTrainerReadsInterruptedInEveryReader) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  Id split_id = 0;
  {
    Study study = Study::create(testing::study_at(path), {});
    auto [a, b] = testing::add_two_participants(study);
    const Id t1 = study.add_take(testing::sample_take("t1", a, b), testing::sample_frames(5));
    const Id t2 = study.add_take(testing::sample_take("t2", a, b), testing::sample_frames(5));
    Split split;
    split.name = "s";
    split.seed = 1;
    split.train = {t1};
    split.test = {t2};
    split_id = study.add_split(split);
  }
  TrainingRun run;
  run.split_id = split_id;
  run.method = "proposed";
  run.status = RunStatus::Running;
  Study trainer = Study::open(testing::study_at(path));
  const Id live = trainer.add_run(run);
  ASSERT_EQ(in_child([&] {
              Study study = Study::open(testing::study_at(path));
              study.add_run(run);
              ::_exit(0);  // killed mid-run: no update, no close
              return true;
            }),
            0);
  Study reader = Study::open(testing::study_at(path), StudyAccess::ReadOnly);
  const auto runs = reader.runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].id, live);
  EXPECT_EQ(runs[0].status, RunStatus::Running);
  EXPECT_EQ(runs[1].status, RunStatus::Interrupted);
  EXPECT_EQ(run_status_code(runs[1].status), "interrupted");
}

TEST(DeadWriters, TakeOfAKilledRecorderReadsInterruptedAndIsFoundByThatStatus) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  Id a = 0, b = 0;
  {
    Study study = Study::create(testing::study_at(path), {});
    std::tie(a, b) = testing::add_two_participants(study);
  }
  ASSERT_EQ(in_child([&] {
              Study study = Study::open(testing::study_at(path));
              const Id id = study.begin_take(testing::sample_take("killed", a, b));
              study.append_frames(id, testing::sample_frames(7));
              ::_exit(0);
              return true;
            }),
            0);
  Study reader = Study::open(testing::study_at(path), StudyAccess::ReadOnly);
  TakeFilter interrupted;
  interrupted.status = TakeStatus::Interrupted;
  const auto found = reader.takes(interrupted);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].key, "killed");
  EXPECT_EQ(found[0].frame_count, 7);
  TakeFilter recording;
  recording.status = TakeStatus::Recording;
  EXPECT_TRUE(reader.takes(recording).empty());
}

TEST(StudyUpgrade, VersionOneStudyKeepsItsRunsAndModelsAndAnOldRunningRunReadsInterrupted) {
  TempDir dir;
  const auto path = dir / "v1.pairlab";
  const std::vector<schema::Migration> v1 = {schema::migrations().front()};
  study_file::create(path, v1);
  {
    SQLite::Database db(path.string(), SQLite::OPEN_READWRITE);
    db.exec(
        "INSERT INTO study VALUES (1, 'old', 1.0, 3.0, '2026-12-01T00:00:00Z');"
        "INSERT INTO split VALUES (1, 's', 'stratified', 1, 0.25, '2026-12-01T00:00:00Z');"
        "INSERT INTO training_run (id, split_id, method, seed, status, started_at) VALUES "
        "(1, 1, 'proposed', 1, 'complete', 'x'), (2, 1, 'vogt', 1, 'running', 'y');"
        "INSERT INTO model VALUES (1, 1, 'm', x'00', 'z');");
  }
  Study study = Study::open(path);
  EXPECT_EQ(study.info().schema_version, Study::schema_version());
  ASSERT_EQ(study.runs().size(), 2u);
  EXPECT_EQ(study.run(1).status, RunStatus::Complete);
  EXPECT_EQ(study.run(2).status, RunStatus::Interrupted);
  EXPECT_EQ(study.model_of_run(1), Id{1});
  const StudyCheck check = check_study(path);  // foreign keys still point at the runs
  EXPECT_TRUE(check.sqlite.empty()) << check.sqlite.front();
}

TEST(StudyBuild, NewStudyAppearsWholeAndNeverReplacesOneMadeMeanwhile) {
  TempDir dir;
  const auto path = dir / "new.pairlab";
  EXPECT_THROW(Study::build(path, {},
                            [&](Study& study) {
                              study.add_participant(participant("P01"));
                              throw StudyError("the folder had a bad row");
                            }),
               StudyError);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 0)
      << "a failed build left files behind";

  std::string error;
  try {
    Study::build(path, {}, [&](Study& study) {
      study.add_participant(participant("P01"));
      Study other = Study::create(path, {});  // another process, say, was quicker
      other.add_participant(participant("OTHER"));
    });
  } catch (const StudyError& e) {
    error = e.what();
  }
  EXPECT_TRUE(contains(error, "appeared while the new study was being made")) << error;
  Study kept = Study::open(path);
  ASSERT_EQ(kept.participants().size(), 1u);
  EXPECT_EQ(kept.participants()[0].code, "OTHER");
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
  }
}

TEST(StudyBackup, CopyOfAStudyInUseHasEveryCommittedTakeAndNeverOverwrites) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  const auto copy = dir / "copy.pairlab";
  Study study = Study::create(path, {});
  auto [a, b] = testing::add_two_participants(study);
  study.add_take(testing::sample_take("t1", a, b), testing::sample_frames(30));
  const Id open_take = study.begin_take(testing::sample_take("t2", a, b));
  study.append_frames(open_take, testing::sample_frames(12));  // in the -wal, still recording
  study_file::backup(path, copy);
  study.append_frames(open_take, testing::sample_frames(5, 25, 12));
  Study copied = Study::open(copy, StudyAccess::ReadOnly);
  ASSERT_EQ(copied.takes().size(), 2u);
  EXPECT_EQ(copied.frame_count(open_take), 12);
  EXPECT_TRUE(check_study(copy).ok());
  const std::string before = file_bytes(copy);
  EXPECT_THROW(study_file::backup(path, copy), StudyError);
  EXPECT_EQ(file_bytes(copy), before);
}

}  // namespace
}  // namespace pairlab
