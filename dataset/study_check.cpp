// `pairlab check`: SQLite's view of the file, then PairLab's invariants, all read in one
// snapshot so a recorder writing meanwhile cannot make an intact study look damaged.
#include <SQLiteCpp/SQLiteCpp.h>

#include <stdexcept>

#include "dataset/frame_blob.h"
#include "dataset/layout.h"
#include "dataset/study.h"
#include "dataset/study_file.h"
#include "dataset/study_integrity.h"

namespace pairlab {
namespace {

std::vector<std::string> pragma_lines(SQLite::Database& db, const std::string& pragma) {
  std::vector<std::string> lines;
  SQLite::Statement q(db, pragma);
  while (q.executeStep()) {
    const std::string line = q.getColumn(0).getString();
    if (line != "ok") lines.push_back(line);
  }
  return lines;
}

std::string take_name(long long id, const std::string& key) {
  return "take " + std::to_string(id) + " (" + key + ")";
}

void check_frames(SQLite::Database& db, StudyCheck& out) {
  SQLite::Statement takes(db,
                          "SELECT t.id, t.key, t.frame_count, t.status, t.source, t.layout, "
                          "count(f.idx), ifnull(min(f.idx), -1), ifnull(max(f.idx), -1) "
                          "FROM take t LEFT JOIN frame f ON f.take_id = t.id GROUP BY t.id "
                          "ORDER BY t.id");
  while (takes.executeStep()) {
    const long long id = takes.getColumn(0).getInt64();
    const std::string name = take_name(id, takes.getColumn(1).getString());
    const long long kept = takes.getColumn(2).getInt64();
    const std::string status = takes.getColumn(3).getString();
    const std::string source = takes.getColumn(4).getString();
    const long long stored = takes.getColumn(6).getInt64();
    const long long first = takes.getColumn(7).getInt64();
    const long long last = takes.getColumn(8).getInt64();
    ++out.takes;
    out.frames += stored;
    if (kept != stored) {
      out.invariants.push_back(name + ": frame_count says " + std::to_string(kept) + ", " +
                               std::to_string(stored) + " frames are stored");
    }
    if (stored > 0 && (first != 0 || last != stored - 1)) {
      out.invariants.push_back(name + ": frames are not contiguous (" + std::to_string(stored) +
                               " frames numbered " + std::to_string(first) + " to " +
                               std::to_string(last) + ")");
    }
    if (status == "complete" && source != "generated" && stored == 0) {
      out.invariants.push_back(name + ": complete but has no frames");
    }
  }
  // Every blob decodes for its take's layout: a flipped byte in a frame is damage too.
  SQLite::Statement frames(db,
                           "SELECT f.take_id, f.idx, f.blob, t.layout FROM frame f "
                           "JOIN take t ON t.id = f.take_id ORDER BY f.take_id, f.idx");
  Pose a, b;
  while (frames.executeStep()) {
    const auto blob = frames.getColumn(2);
    const std::string what = "frame " + std::to_string(frames.getColumn(1).getInt64()) +
                             " of take " + std::to_string(frames.getColumn(0).getInt64());
    try {
      const int joints = layout_by_name(frames.getColumn(3).getString()).joint_count();
      decode_frame_blob(blob.getBlob(), static_cast<std::size_t>(blob.getBytes()), joints, what, a,
                        b);
    } catch (const std::invalid_argument& e) {
      out.invariants.push_back(e.what());
    }
  }
}

void check_annotations(SQLite::Database& db, StudyCheck& out) {
  SQLite::Statement q(db,
                      "SELECT take_id, annotator, count(*), min(version), max(version) "
                      "FROM annotation GROUP BY take_id, annotator ORDER BY take_id, annotator");
  while (q.executeStep()) {
    const long long count = q.getColumn(2).getInt64();
    out.annotations += static_cast<int>(count);
    if (q.getColumn(3).getInt64() != 1 || q.getColumn(4).getInt64() != count) {
      out.invariants.push_back(
          "take " + std::to_string(q.getColumn(0).getInt64()) + ", annotator " +
          q.getColumn(1).getString() + ": " + std::to_string(count) + " versions numbered " +
          std::to_string(q.getColumn(3).getInt64()) + " to " +
          std::to_string(q.getColumn(4).getInt64()) + " (versions are 1, 2, 3, ... without gaps)");
    }
  }
}

void check_splits_and_plan(SQLite::Database& db, StudyCheck& out) {
  SQLite::Statement splits(db,
                           "SELECT s.name, sum(m.role = 'train'), sum(m.role = 'test') "
                           "FROM split s LEFT JOIN split_member m ON m.split_id = s.id "
                           "GROUP BY s.id ORDER BY s.id");
  while (splits.executeStep()) {
    const long long train = splits.getColumn(1).getInt64();
    const long long test = splits.getColumn(2).getInt64();
    if (train == 0 || test == 0) {
      out.invariants.push_back("split '" + splits.getColumn(0).getString() +
                               "': " + std::to_string(train) + " training and " +
                               std::to_string(test) + " test takes (a split has both)");
    }
  }
  SQLite::Statement cells(db,
                          "SELECT c.id, c.status FROM plan_cell c WHERE c.status IN "
                          "('recorded', 'accepted') AND NOT EXISTS (SELECT 1 FROM take t WHERE "
                          "t.plan_cell_id = c.id AND t.status = 'complete') ORDER BY c.id");
  while (cells.executeStep()) {
    out.invariants.push_back("plan cell " + std::to_string(cells.getColumn(0).getInt64()) + " is " +
                             cells.getColumn(1).getString() + " but has no complete take");
  }
}

}  // namespace

StudyCheck check_study(const std::filesystem::path& path) {
  study_file::check(path, Study::schema_version());
  StudyCheck out;
  try {
    SQLite::Database db = study_file::connect(path, false);
    db.exec("BEGIN");  // one snapshot for every query below
    out.sqlite = pragma_lines(db, "PRAGMA integrity_check");
    SQLite::Statement fk(db, "PRAGMA foreign_key_check");
    while (fk.executeStep()) {
      out.sqlite.push_back("table " + fk.getColumn(0).getString() + " row " +
                           std::to_string(fk.getColumn(1).getInt64()) + " refers to a missing " +
                           fk.getColumn(2).getString() + " row");
    }
    // Invariants are read only from a file SQLite finds sound: on a damaged one they would
    // report the damage again, or stop at it.
    if (out.sqlite.empty()) {
      check_frames(db, out);
      check_annotations(db, out);
      check_splits_and_plan(db, out);
    }
    db.exec("COMMIT");
  } catch (const SQLite::Exception& e) {
    out.sqlite.push_back(e.what());
  }
  return out;
}

std::vector<std::string> study_integrity_problems(const std::filesystem::path& path) {
  try {
    SQLite::Database db = study_file::connect(path, false);
    return pragma_lines(db, "PRAGMA integrity_check");
  } catch (const SQLite::Exception& e) {
    throw StudyError("integrity check of " + path.string() + ": " + e.what());
  }
}

}  // namespace pairlab
