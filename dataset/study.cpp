// The study: opening, transactions, the study row, participants, the condition grid, pairings,
// the plan and settings. Takes and frames are in study_takes.cpp, annotations and results in
// study_records.cpp.
#include "dataset/study.h"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <nlohmann/json.hpp>

#include "dataset/cell_take.h"
#include "dataset/names.h"
#include "dataset/recording_owner.h"
#include "dataset/storage_postgresql.h"
#include "dataset/storage_sqlite.h"
#include "dataset/study_failure.h"
#include "dataset/study_file.h"
#include "dataset/study_impl.h"
#include "schema/migrations.h"

namespace pairlab {

// ---- internals ------------------------------------------------------------------------

Study::Impl::Impl(const StudyLocation& where, std::unique_ptr<storage::Connection> connection,
                  bool can_write)
    : location(where),
      path(where.text()),
      writable(can_write),
      db(std::move(connection)),
      token(register_connection_token()) {}

Study::Impl::~Impl() {
  release_connection_token(token);
}

Query Study::Impl::query(const std::string& sql) {
  return Query(db->prepare(sql));
}

void Study::Impl::transaction(const std::function<void()>& work) {
  if (!writable) {
    throw StudyError("'" + path.string() + "' was opened for reading only; nothing was written");
  }
  const std::string savepoint = "pairlab_" + std::to_string(depth);
  const bool outer = depth == 0;
  try {
    if (outer) {
      db->begin_write();
    } else {
      db->exec("SAVEPOINT " + savepoint);
    }
  } catch (const storage::Error& e) {
    throw_study_error(e.kind(), "cannot start writing to '" + path.string() + "': " + e.what());
  }
  const auto undo = [&] {
    try {
      if (outer) {
        db->exec("ROLLBACK");
      } else {
        db->exec("ROLLBACK TO SAVEPOINT " + savepoint);
        db->exec("RELEASE SAVEPOINT " + savepoint);
      }
    } catch (...) {
      // The connection rolls back by itself when the failure was fatal to the transaction.
    }
  };
  ++depth;
  try {
    work();
  } catch (const storage::Error& e) {
    --depth;
    undo();
    throw_study_error(e.kind(), "writing to '" + path.string() + "' failed: " + e.what());
  } catch (...) {
    --depth;
    undo();
    throw;
  }
  --depth;
  try {
    db->exec(outer ? std::string("COMMIT") : "RELEASE SAVEPOINT " + savepoint);
  } catch (const storage::Error& e) {
    undo();
    throw_study_error(e.kind(), "saving to '" + path.string() + "' failed: " + e.what());
  }
}

std::string now_iso() {
  return utc_now_iso();
}

void bind_optional(storage::Statement& s, int index, const std::optional<long long>& value) {
  if (value) {
    s.bind(index, static_cast<int64_t>(*value));
  } else {
    s.bind(index);
  }
}

void bind_optional(storage::Statement& s, int index, const std::optional<int>& value) {
  if (value) {
    s.bind(index, *value);
  } else {
    s.bind(index);
  }
}

void bind_optional_text(storage::Statement& s, int index, const std::optional<std::string>& value) {
  if (value) {
    s.bind(index, *value);
  } else {
    s.bind(index);
  }
}

std::optional<long long> column_optional_id(storage::Statement& s, int index) {
  if (s.getColumn(index).isNull()) return std::nullopt;
  return s.getColumn(index).getInt64();
}

std::optional<int> column_optional_int(storage::Statement& s, int index) {
  if (s.getColumn(index).isNull()) return std::nullopt;
  return s.getColumn(index).getInt();
}

bool json_valid(const std::string& text) {
  return nlohmann::json::accept(text);
}

// ---- lifecycle ------------------------------------------------------------------------

Study::Study(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Study::Study(Study&&) noexcept = default;
Study& Study::operator=(Study&&) noexcept = default;
Study::~Study() = default;

int Study::schema_version() {
  return schema::migrations().back().version;
}

namespace {

void insert_study_row(Study::Impl& impl, const StudyInfo& info) {
  impl.transaction([&] {
    auto q = impl.query(
        "INSERT INTO study (id, name, sensor_height_m, sensor_distance_m, created_at) "
        "VALUES (1, ?, ?, ?, ?)");
    q->bind(1, info.name);
    q->bind(2, info.sensor_height_m);
    q->bind(3, info.sensor_distance_m);
    q->bind(4, info.created_at.empty() ? now_iso() : info.created_at);
    q->exec();
  });
}

std::unique_ptr<Study::Impl> create_on_server(const StudyLocation& location) {
  std::unique_ptr<storage::Connection> db;
  try {
    db = storage::open_postgresql(location.uri(), true);
    storage::create_postgresql_study(*db, schema::postgresql_migrations());
  } catch (const storage::Error& e) {
    throw_study_error(e.kind(), "cannot create a study at '" + location.text() + "': " + e.what());
  }
  return std::make_unique<Study::Impl>(location, std::move(db), true);
}

std::unique_ptr<Study::Impl> open_on_server(const StudyLocation& location, StudyAccess access) {
  const bool write = access == StudyAccess::ReadWrite;
  const std::string where = "'" + location.text() + "'";
  std::unique_ptr<storage::Connection> db;
  int version = -1;
  try {
    db = storage::open_postgresql(location.uri(), write);
    version = db->schema_version();
  } catch (const storage::Error& e) {
    throw_study_error(e.kind(), "cannot open the study at " + where + ": " + e.what());
  }
  if (version < 0) {
    throw StudyError("no PairLab study at " + where +
                     " (its schema has no pairlab_study table; create one with pairlab init)");
  }
  const int latest = Study::schema_version();
  if (version > latest) {
    throw StudyError(where + " was written by a newer PairLab (study schema version " +
                     std::to_string(version) + "; this build reads up to version " +
                     std::to_string(latest) + ")");
  }
  if (version < latest) {
    if (!write) {
      throw StudyError(where + " is at study schema version " + std::to_string(version) +
                       "; this build reads version " + std::to_string(latest) +
                       ": open it for writing once to upgrade it");
    }
    try {
      storage::upgrade_postgresql_study(*db, schema::postgresql_migrations());
    } catch (const storage::Error& e) {
      throw_study_error(e.kind(), "cannot upgrade the study at " + where + ": " + e.what());
    }
  }
  return std::make_unique<Study::Impl>(location, std::move(db), write);
}

}  // namespace

// A path is a study location: a file, or a server study when it spells a postgresql:// URI
// (dataset/study_location.h).
Study Study::create(const std::filesystem::path& where, const StudyInfo& info) {
  const StudyLocation location = StudyLocation::parse(where.string());
  if (location.is_server()) {
    Study study(create_on_server(location));
    insert_study_row(*study.impl_, info);
    return study;
  }
  const std::filesystem::path path = location.file();
  study_file::create(path, schema::migrations());
  try {
    Study study(std::make_unique<Impl>(location, storage::open_sqlite(path, true), true));
    insert_study_row(*study.impl_, info);
    return study;
  } catch (...) {
    study_file::remove_unfinished(path);
    throw;
  }
}

bool Study::holds_study(const std::filesystem::path& where) {
  const StudyLocation location = StudyLocation::parse(where.string());
  if (!location.is_server()) {
    std::error_code ec;
    return std::filesystem::exists(std::filesystem::symlink_status(location.file(), ec));
  }
  try {
    return storage::open_postgresql(location.uri(), false)->schema_version() >= 0;
  } catch (const storage::Error& e) {
    throw_study_error(e.kind(), "cannot open the study at '" + location.text() + "': " + e.what());
  }
}

void Study::build(const std::filesystem::path& path, const StudyInfo& info,
                  const std::function<void(Study&)>& fill) {
  if (StudyLocation::is_server_text(path.string())) {
    Study study = create(path, info);
    fill(study);
    return;
  }
  if (holds_study(path)) {
    throw StudyError("'" + path.string() + "' already exists; not overwriting it");
  }
  const auto built = study_file::temporary_beside(path);
  try {
    Study study = create(built, info);
    fill(study);
  } catch (...) {
    study_file::remove_unfinished(built);
    throw;
  }
  try {
    study_file::publish(built, path);
  } catch (...) {
    study_file::remove_unfinished(built);
    throw;
  }
}

Study Study::open(const std::filesystem::path& where, StudyAccess access) {
  const StudyLocation location = StudyLocation::parse(where.string());
  if (location.is_server()) {
    Study study(open_on_server(location, access));
    if (access == StudyAccess::ReadWrite) {
      try {
        bool has_row = false;
        {
          auto q = study.impl_->query("SELECT count(*) FROM study");
          q.step();
          has_row = q->getColumn(0).getInt() > 0;
        }
        if (!has_row) insert_study_row(*study.impl_, StudyInfo{});
      } catch (const storage::Error& e) {
        throw_study_error(e.kind(),
                          "cannot open the study at '" + location.text() + "': " + e.what());
      }
    }
    return study;
  }
  const std::filesystem::path path = location.file();
  const int version = study_file::check(path, schema_version());
  const bool write = access == StudyAccess::ReadWrite;
  if (write) study_file::require_writable(path);
  if (version < schema_version()) {
    if (!write && ::access(path.c_str(), W_OK) != 0) {
      throw StudyError("'" + path.string() + "' is at study schema version " +
                       std::to_string(version) + " and read-only; this build reads version " +
                       std::to_string(schema_version()) + ": upgrade a writable copy first");
    }
    study_file::upgrade(path, schema::migrations());
  }
  try {
    Study study(std::make_unique<Impl>(location, storage::open_sqlite(path, write), write));
    if (!write) return study;
    // Damage found before anything is written into it (decision note of 2026-12-16).
    const auto problems = study.impl_->db->damage();
    if (!problems.empty()) {
      throw StudyError("'" + path.string() + "' is damaged (" + problems.front() +
                       (problems.size() > 1
                            ? "; " + std::to_string(problems.size() - 1) + " more problems"
                            : std::string()) +
                       "); nothing was written. Run 'pairlab check " + path.string() +
                       "' for the full report, and restore it from a backup");
    }
    // A file that had no study row (created at version 0 by an older tool) gets one now.
    // Checked with a read first: opening must not wait for another connection's long write.
    bool has_row = false;
    {
      auto q = study.impl_->query("SELECT count(*) FROM study");
      q.step();
      has_row = q->getColumn(0).getInt() > 0;
    }
    if (!has_row)
      study.impl_->transaction([&] {
        auto q = study.impl_->query(
            "INSERT INTO study (id, name, sensor_height_m, sensor_distance_m, "
            "created_at) VALUES (1, ?, 1.0, 3.0, ?) ON CONFLICT DO NOTHING");
        q->bind(1, path.stem().string());
        q->bind(2, now_iso());
        q->exec();
      });
    return study;
  } catch (const storage::Error& e) {
    throw_study_error(e.kind(), "cannot open '" + path.string() + "': " + e.what());
  }
}

const std::filesystem::path& Study::path() const {
  return impl_->path;
}

StudyInfo Study::info() const {
  return reading(*impl_, "the study", [&] {
    auto q = impl_->query(
        "SELECT name, sensor_height_m, sensor_distance_m, created_at FROM study WHERE id = 1");
    if (!q.step()) throw StudyError("'" + impl_->path.string() + "' has no study row");
    StudyInfo info;
    info.name = q->getColumn(0).getString();
    info.sensor_height_m = q->getColumn(1).getDouble();
    info.sensor_distance_m = q->getColumn(2).getDouble();
    info.created_at = q->getColumn(3).getString();
    info.schema_version = impl_->db->schema_version();
    return info;
  });
}

void Study::set_info(const StudyInfo& info) {
  if (!(info.sensor_height_m > 0) || !(info.sensor_distance_m > 0)) {
    throw StudyError("sensor height and distance must be positive (got " +
                     std::to_string(info.sensor_height_m) + " m, " +
                     std::to_string(info.sensor_distance_m) + " m)");
  }
  impl_->transaction([&] {
    auto q = impl_->query(
        "UPDATE study SET name = ?, sensor_height_m = ?, sensor_distance_m = ? WHERE id = 1");
    q->bind(1, info.name);
    q->bind(2, info.sensor_height_m);
    q->bind(3, info.sensor_distance_m);
    q->exec();
  });
}

void Study::transaction(const std::function<void()>& work) {
  impl_->transaction(work);
}

// ---- participants ---------------------------------------------------------------------

namespace {

constexpr const char* kParticipantColumns =
    "SELECT id, code, height_m, handedness, consent_date, note FROM participant ";

Participant read_participant(storage::Statement& s) {
  Participant p;
  p.id = s.getColumn(0).getInt64();
  p.code = s.getColumn(1).getString();
  p.height_m = s.getColumn(2).getDouble();
  p.handedness = handedness_from_code(s.getColumn(3).getString().at(0));
  p.consent_date = s.getColumn(4).getString();
  p.note = s.getColumn(5).getString();
  return p;
}

// The one rule the studio shows too (dataset/names.h), against the stored participants.
void validate_participant(const Participant& p, const std::vector<Participant>& existing) {
  const auto problems = participant_problems(p, existing);
  if (!problems.empty()) throw StudyError(problems.front());
}

}  // namespace

Id Study::add_participant(const Participant& participant) {
  Id id = 0;
  impl_->transaction([&] {
    validate_participant(participant, participants());
    auto q = impl_->query(
        "INSERT INTO participant (code, height_m, handedness, consent_date, note) "
        "VALUES (?, ?, ?, ?, ?) RETURNING id");
    q->bind(1, participant.code);
    q->bind(2, participant.height_m);
    q->bind(3, std::string(1, handedness_code(participant.handedness)));
    q->bind(4, participant.consent_date);
    q->bind(5, participant.note);
    id = q.returning_id();
  });
  return id;
}

void Study::update_participant(const Participant& participant) {
  impl_->transaction([&] {
    this->participant(participant.id);  // throws if missing
    validate_participant(participant, participants());
    auto q = impl_->query(
        "UPDATE participant SET code = ?, height_m = ?, handedness = ?, consent_date = ?, "
        "note = ? WHERE id = ?");
    q->bind(1, participant.code);
    q->bind(2, participant.height_m);
    q->bind(3, std::string(1, handedness_code(participant.handedness)));
    q->bind(4, participant.consent_date);
    q->bind(5, participant.note);
    q->bind(6, static_cast<int64_t>(participant.id));
    q->exec();
  });
}

std::vector<Participant> Study::participants() const {
  return reading(*impl_, "participants", [&] {
    return read_rows(*impl_, std::string(kParticipantColumns) + "ORDER BY code", read_participant);
  });
}

Participant Study::participant(Id id) const {
  return reading(*impl_, "a participant", [&] {
    return read_row(*impl_, std::string(kParticipantColumns) + "WHERE id = ?", id, "participant",
                    read_participant);
  });
}

std::optional<Participant> Study::find_participant(const std::string& code) const {
  return reading(*impl_, "a participant", [&]() -> std::optional<Participant> {
    auto q = impl_->query(std::string(kParticipantColumns) + "WHERE code = ?");
    q->bind(1, code);
    if (!q.step()) return std::nullopt;
    return read_participant(*q);
  });
}

namespace {

std::string read_key(storage::Statement& s) {
  return s.getColumn(0).getString();
}

// "K1, K2, K3 and 4 more": enough to find them, short enough for one line.
std::string some_keys(const std::vector<std::string>& keys) {
  constexpr std::size_t kNamed = 3;
  std::string out;
  for (std::size_t i = 0; i < keys.size() && i < kNamed; ++i) out += (i ? ", " : "") + keys[i];
  if (keys.size() > kNamed) out += " and " + std::to_string(keys.size() - kNamed) + " more";
  return out;
}

std::string takes_word(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " take" : " takes");
}

}  // namespace

Study::RemovedPlan Study::delete_participant(Id id) {
  RemovedPlan removed;
  impl_->transaction([&] {
    const Participant p = participant(id);
    // A take names its people; an imported take may name others than its cell's pairing, so
    // both are asked.
    std::vector<std::string> keys = read_rows(
        *impl_,
        "SELECT key FROM take WHERE participant_a = ? OR participant_b = ? OR plan_cell_id IN "
        "(SELECT c.id FROM plan_cell c JOIN pairing g ON c.pairing_id = g.id "
        "WHERE g.participant_a = ? OR g.participant_b = ?) ORDER BY id",
        read_key, id, id, id, id);
    if (!keys.empty()) {
      throw StudyError("participant " + p.code + " cannot be deleted: " + takes_word(keys.size()) +
                       (keys.size() == 1 ? " names them (" : " name them (") + some_keys(keys) +
                       "); recorded takes keep their people");
    }
    const auto remove = [&](const char* sql, int keys_bound) {
      auto q = impl_->query(sql);
      for (int i = 1; i <= keys_bound; ++i) q->bind(i, static_cast<int64_t>(id));
      return q->exec();
    };
    removed.plan_cells = remove(
        "DELETE FROM plan_cell WHERE pairing_id IN "
        "(SELECT id FROM pairing WHERE participant_a = ? OR participant_b = ?)",
        2);
    removed.pairings =
        remove("DELETE FROM pairing WHERE participant_a = ? OR participant_b = ?", 2);
    remove("DELETE FROM participant WHERE id = ?", 1);
  });
  return removed;
}

// ---- conditions -----------------------------------------------------------------------

namespace {

Condition read_condition(storage::Statement& s) {
  Condition c;
  c.id = s.getColumn(0).getInt64();
  c.hands = HandCombination::from_code(s.getColumn(1).getString());
  c.height = height_from_code(s.getColumn(2).getString());
  return c;
}

}  // namespace

std::vector<Condition> Study::conditions() const {
  return reading(*impl_, "conditions", [&] {
    return read_rows(*impl_, "SELECT id, hands, height FROM condition ORDER BY id", read_condition);
  });
}

Condition Study::condition(Id id) const {
  return reading(*impl_, "a condition", [&] {
    return read_row(*impl_, "SELECT id, hands, height FROM condition WHERE id = ?", id, "condition",
                    read_condition);
  });
}

Condition Study::condition(const HandCombination& hands, Height height) const {
  return reading(*impl_, "a condition", [&] {
    auto q = impl_->query("SELECT id, hands, height FROM condition WHERE hands = ? AND height = ?");
    q->bind(1, hands.code());
    q->bind(2, height_code(height));
    if (!q.step()) {
      throw StudyError("condition " + hands.code() + "-" + height_code(height) + " does not exist");
    }
    return read_condition(*q);
  });
}

// ---- pairings and the plan ------------------------------------------------------------

Id Study::add_pairing(Id participant_a, Id participant_b) {
  if (participant_a == participant_b) {
    throw StudyError("a pairing needs two different participants (got participant " +
                     std::to_string(participant_a) + " twice)");
  }
  Id id = 0;
  impl_->transaction([&] {
    participant(participant_a);  // each throws naming a missing participant
    participant(participant_b);
    {
      auto q = impl_->query("SELECT id FROM pairing WHERE participant_a = ? AND participant_b = ?");
      q->bind(1, static_cast<int64_t>(participant_a));
      q->bind(2, static_cast<int64_t>(participant_b));
      if (q.step()) {
        id = q->getColumn(0).getInt64();
        return;
      }
    }
    auto q = impl_->query(
        "INSERT INTO pairing (participant_a, participant_b) VALUES (?, ?) RETURNING id");
    q->bind(1, static_cast<int64_t>(participant_a));
    q->bind(2, static_cast<int64_t>(participant_b));
    id = q.returning_id();
  });
  return id;
}

std::vector<Pairing> Study::pairings() const {
  return reading(*impl_, "pairings", [&] {
    auto q = impl_->query("SELECT id, participant_a, participant_b FROM pairing ORDER BY id");
    std::vector<Pairing> out;
    while (q.step()) {
      out.push_back(
          {q->getColumn(0).getInt64(), q->getColumn(1).getInt64(), q->getColumn(2).getInt64()});
    }
    return out;
  });
}

Pairing Study::pairing(Id id) const {
  return reading(*impl_, "a pairing", [&] {
    auto q = impl_->query("SELECT id, participant_a, participant_b FROM pairing WHERE id = ?");
    q->bind(1, static_cast<int64_t>(id));
    if (!q.step()) throw StudyError("pairing " + std::to_string(id) + " does not exist");
    return Pairing{q->getColumn(0).getInt64(), q->getColumn(1).getInt64(),
                   q->getColumn(2).getInt64()};
  });
}

namespace {

constexpr const char* kCellColumns =
    "SELECT id, pairing_id, condition_id, repetition, position, status FROM plan_cell ";

PlanCell read_cell(storage::Statement& s) {
  PlanCell c;
  c.id = s.getColumn(0).getInt64();
  c.pairing_id = s.getColumn(1).getInt64();
  c.condition_id = s.getColumn(2).getInt64();
  c.repetition = s.getColumn(3).getInt();
  c.position = s.getColumn(4).getInt();
  c.status = cell_status_from_code(s.getColumn(5).getString());
  return c;
}

}  // namespace

Id Study::add_plan_cell(const PlanCell& cell) {
  if (cell.repetition < 1) {
    throw StudyError("plan cell repetition " + std::to_string(cell.repetition) +
                     " must be 1 or more");
  }
  if (cell.position < 0) {
    throw StudyError("plan cell position " + std::to_string(cell.position) +
                     " must not be negative");
  }
  Id id = 0;
  impl_->transaction([&] {
    pairing(cell.pairing_id);
    const Condition c = condition(cell.condition_id);
    {
      auto q = impl_->query(
          "SELECT id FROM plan_cell WHERE pairing_id = ? AND condition_id = ? AND repetition = ?");
      q->bind(1, static_cast<int64_t>(cell.pairing_id));
      q->bind(2, static_cast<int64_t>(cell.condition_id));
      q->bind(3, cell.repetition);
      if (q.step()) {
        throw StudyError("the plan already has pairing " + std::to_string(cell.pairing_id) + " x " +
                         c.code() + " repetition " + std::to_string(cell.repetition));
      }
    }
    auto q = impl_->query(
        "INSERT INTO plan_cell (pairing_id, condition_id, repetition, position, status) "
        "VALUES (?, ?, ?, ?, ?) RETURNING id");
    q->bind(1, static_cast<int64_t>(cell.pairing_id));
    q->bind(2, static_cast<int64_t>(cell.condition_id));
    q->bind(3, cell.repetition);
    q->bind(4, cell.position);
    q->bind(5, cell_status_code(cell.status));
    id = q.returning_id();
  });
  return id;
}

std::vector<PlanCell> Study::plan_cells() const {
  return reading(*impl_, "the plan", [&] {
    return read_rows(*impl_, std::string(kCellColumns) + "ORDER BY position, id", read_cell);
  });
}

PlanCell Study::plan_cell(Id id) const {
  return reading(*impl_, "a plan cell", [&] {
    return read_row(*impl_, std::string(kCellColumns) + "WHERE id = ?", id, "plan cell", read_cell);
  });
}

void Study::delete_plan_cells(const std::vector<Id>& cell_ids) {
  impl_->transaction([&] {
    for (Id id : cell_ids) {
      plan_cell(id);  // throws naming a missing cell
      const auto keys = read_rows(*impl_, "SELECT key FROM take WHERE plan_cell_id = ? ORDER BY id",
                                  read_key, id);
      if (!keys.empty()) {
        throw StudyError("plan cell " + std::to_string(id) + " has " + takes_word(keys.size()) +
                         " (" + some_keys(keys) + "); a cell with takes stays in the plan");
      }
      auto q = impl_->query("DELETE FROM plan_cell WHERE id = ?");
      q->bind(1, static_cast<int64_t>(id));
      q->exec();
    }
  });
}

void Study::set_cell_status(Id cell_id, CellStatus status) {
  const std::string cell_name = "plan cell " + std::to_string(cell_id);
  if (status != CellStatus::Pending && status != CellStatus::Recorded &&
      status != CellStatus::Accepted && status != CellStatus::Rejected) {
    throw StudyError(cell_name + ": status " + std::to_string(static_cast<int>(status)) +
                     " is not one of pending, recorded, accepted, rejected");
  }
  impl_->transaction([&] {
    const PlanCell cell = plan_cell(cell_id);  // throws naming a missing cell
    if (auto problem = cell_status_change_problem(cell.status, status))
      throw StudyError(cell_name + ": " + *problem);
    auto q = impl_->query("UPDATE plan_cell SET status = ? WHERE id = ?");
    q->bind(1, cell_status_code(status));
    q->bind(2, static_cast<int64_t>(cell_id));
    q->exec();
  });
}

// ---- settings -------------------------------------------------------------------------

void Study::set_setting(const std::string& key, const std::string& value) {
  if (key.empty()) throw StudyError("a setting needs a key");
  impl_->transaction([&] {
    auto q = impl_->query(
        "INSERT INTO setting (key, value) VALUES (?, ?) "
        "ON CONFLICT (key) DO UPDATE SET value = excluded.value");
    q->bind(1, key);
    q->bind(2, value);
    q->exec();
  });
}

std::optional<std::string> Study::setting(const std::string& key) const {
  return reading(*impl_, "setting " + key, [&]() -> std::optional<std::string> {
    auto q = impl_->query("SELECT value FROM setting WHERE key = ?");
    q->bind(1, key);
    if (!q.step()) return std::nullopt;
    return q->getColumn(0).getString();
  });
}

}  // namespace pairlab
