// Annotations and cleaning recipes (append-only), splits, training runs, models and metrics.
#include <set>

#include "dataset/names.h"
#include "dataset/recording_owner.h"
#include "dataset/study.h"
#include "dataset/study_impl.h"

namespace pairlab {
namespace {

std::string take_name(Id id) {
  return "take " + std::to_string(id);
}

void require_take(Study::Impl& impl, Id take_id) {
  auto q = impl.query("SELECT 1 FROM take WHERE id = ?");
  q->bind(1, static_cast<int64_t>(take_id));
  if (!q.step()) throw StudyError(take_name(take_id) + " does not exist");
}

constexpr const char* kAnnotationColumns =
    "SELECT id, take_id, annotator, version, contact_frame, hand_a, hand_b, trim_start, "
    "trim_end, flags, accepted, adjudicated, confidence, note, created_at FROM annotation ";

Annotation read_annotation(storage::Statement& s) {
  Annotation a;
  a.id = s.getColumn(0).getInt64();
  a.take_id = s.getColumn(1).getInt64();
  a.annotator = s.getColumn(2).getString();
  a.version = s.getColumn(3).getInt();
  a.contact_frame = column_optional_int(s, 4);
  if (!s.getColumn(5).isNull()) a.hand_a = hand_from_code(s.getColumn(5).getString().at(0));
  if (!s.getColumn(6).isNull()) a.hand_b = hand_from_code(s.getColumn(6).getString().at(0));
  a.trim_start = column_optional_int(s, 7);
  a.trim_end = column_optional_int(s, 8);
  a.flags = static_cast<unsigned>(s.getColumn(9).getInt64());
  if (!s.getColumn(10).isNull()) a.accepted = s.getColumn(10).getInt() != 0;
  a.adjudicated = s.getColumn(11).getInt() != 0;
  a.confidence = s.getColumn(12).getDouble();
  a.note = s.getColumn(13).getString();
  a.created_at = s.getColumn(14).getString();
  return a;
}

std::optional<std::string> hand_text(const std::optional<Hand>& hand) {
  if (!hand) return std::nullopt;
  return std::string(1, hand_code(*hand));
}

}  // namespace

// ---- annotations ----------------------------------------------------------------------

Id Study::add_annotation(const Annotation& annotation, bool allow_reserved) {
  const std::string what =
      "annotation of " + take_name(annotation.take_id) + " by '" + annotation.annotator + "'";
  if (auto problem =
          name_problem(annotation.annotator, "annotator name", kMaxAnnotatorNameLength)) {
    throw StudyError("annotation of " + take_name(annotation.take_id) + ": " + *problem);
  }
  if (same_ignoring_case(annotation.annotator, kSimulatorAnnotator) && !allow_reserved) {
    throw StudyError("annotator '" + annotation.annotator +
                     "' is reserved for the simulator's ground truth");
  }
  const auto negative = [](const std::optional<int>& v) { return v && *v < 0; };
  if (negative(annotation.contact_frame) || negative(annotation.trim_start) ||
      negative(annotation.trim_end)) {
    throw StudyError(what + ": frame numbers must not be negative");
  }
  if (annotation.trim_start && annotation.trim_end &&
      *annotation.trim_start > *annotation.trim_end) {
    throw StudyError(what + ": trim start " + std::to_string(*annotation.trim_start) +
                     " is after trim end " + std::to_string(*annotation.trim_end));
  }
  if (!(annotation.confidence >= 0.0 && annotation.confidence <= 1.0)) {
    throw StudyError(what + ": confidence " + std::to_string(annotation.confidence) +
                     " is not between 0 and 1");
  }
  Id id = 0;
  impl_->transaction([&] {
    const Take t = take(annotation.take_id);
    if (annotation.contact_frame && *annotation.contact_frame >= t.frame_count) {
      throw StudyError(what + ": contact frame " + std::to_string(*annotation.contact_frame) +
                       " is beyond the take's " + std::to_string(t.frame_count) + " frames");
    }
    if (annotation.trim_end && *annotation.trim_end >= t.frame_count) {
      throw StudyError(what + ": trim end " + std::to_string(*annotation.trim_end) +
                       " is beyond the take's " + std::to_string(t.frame_count) + " frames");
    }
    int version = 1;
    {
      auto q = impl_->query(
          "SELECT COALESCE(MAX(version), 0) + 1 FROM annotation WHERE take_id = ? AND "
          "annotator = ?");
      q->bind(1, static_cast<int64_t>(annotation.take_id));
      q->bind(2, annotation.annotator);
      q.step();
      version = q->getColumn(0).getInt();
    }
    auto q = impl_->query(
        "INSERT INTO annotation (take_id, annotator, version, contact_frame, hand_a, hand_b, "
        "trim_start, trim_end, flags, accepted, adjudicated, confidence, note, created_at) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING id");
    q->bind(1, static_cast<int64_t>(annotation.take_id));
    q->bind(2, annotation.annotator);
    q->bind(3, version);
    bind_optional(*q, 4, annotation.contact_frame);
    bind_optional_text(*q, 5, hand_text(annotation.hand_a));
    bind_optional_text(*q, 6, hand_text(annotation.hand_b));
    bind_optional(*q, 7, annotation.trim_start);
    bind_optional(*q, 8, annotation.trim_end);
    q->bind(9, static_cast<int64_t>(annotation.flags));
    if (annotation.accepted) {
      q->bind(10, *annotation.accepted ? 1 : 0);
    } else {
      q->bind(10);
    }
    q->bind(11, annotation.adjudicated ? 1 : 0);
    q->bind(12, annotation.confidence);
    q->bind(13, annotation.note);
    q->bind(14, now_iso());
    id = q.returning_id();
  });
  return id;
}

std::vector<Annotation> Study::annotation_history(Id take_id) const {
  return reading(*impl_, "annotations of " + take_name(take_id), [&] {
    require_take(*impl_, take_id);
    return read_rows(*impl_, std::string(kAnnotationColumns) + "WHERE take_id = ? ORDER BY id",
                     read_annotation, take_id);
  });
}

std::optional<Annotation> Study::current_annotation(Id take_id,
                                                    const std::string& annotator) const {
  return reading(
      *impl_, "annotations of " + take_name(take_id), [&]() -> std::optional<Annotation> {
        auto q = impl_->query(std::string(kAnnotationColumns) +
                              "WHERE take_id = ? AND annotator = ? ORDER BY version DESC LIMIT 1");
        q->bind(1, static_cast<int64_t>(take_id));
        q->bind(2, annotator);
        if (!q.step()) return std::nullopt;
        return read_annotation(*q);
      });
}

// Only each annotator's current version counts: a later version without the mark withdraws
// an adjudication.
std::optional<Annotation> Study::adjudicated_annotation(Id take_id) const {
  return reading(
      *impl_, "annotations of " + take_name(take_id), [&]() -> std::optional<Annotation> {
        auto q =
            impl_->query(std::string(kAnnotationColumns) +
                         "WHERE take_id = ?1 AND adjudicated = 1 AND version = "
                         "(SELECT MAX(version) FROM annotation AS latest WHERE latest.take_id = "
                         "?1 AND latest.annotator = annotation.annotator) "
                         "ORDER BY id DESC LIMIT 1");
        q->bind(1, static_cast<int64_t>(take_id));
        if (!q.step()) return std::nullopt;
        return read_annotation(*q);
      });
}

std::vector<std::string> Study::annotators() const {
  return reading(*impl_, "annotators", [&] {
    auto q = impl_->query("SELECT DISTINCT annotator FROM annotation ORDER BY annotator");
    std::vector<std::string> out;
    while (q.step()) out.push_back(q->getColumn(0).getString());
    return out;
  });
}

// ---- cleaning recipes -----------------------------------------------------------------

namespace {

constexpr const char* kCleaningColumns =
    "SELECT id, take_id, position, operation, parameters, annotator, active, created_at "
    "FROM cleaning_step ";

CleaningStep read_step(storage::Statement& s) {
  CleaningStep c;
  c.id = s.getColumn(0).getInt64();
  c.take_id = s.getColumn(1).getInt64();
  c.position = s.getColumn(2).getInt();
  c.operation = s.getColumn(3).getString();
  c.parameters = s.getColumn(4).getString();
  c.annotator = s.getColumn(5).getString();
  c.active = s.getColumn(6).getInt() != 0;
  c.created_at = s.getColumn(7).getString();
  return c;
}

}  // namespace

Id Study::add_cleaning_step(const CleaningStep& step) {
  const std::string what = "cleaning step of " + take_name(step.take_id);
  if (step.operation.empty()) throw StudyError(what + " needs an operation");
  if (auto problem = name_problem(step.annotator, "annotator name", kMaxAnnotatorNameLength)) {
    throw StudyError(what + ": " + *problem);
  }
  if (step.position < 0) throw StudyError(what + ": position must not be negative");
  Id id = 0;
  impl_->transaction([&] {
    require_take(*impl_, step.take_id);
    int position = step.position;
    if (position == 0) {
      auto q = impl_->query(
          "SELECT COALESCE(MAX(position), 0) + 1 FROM cleaning_step WHERE take_id = ?");
      q->bind(1, static_cast<int64_t>(step.take_id));
      q.step();
      position = q->getColumn(0).getInt();
    }
    if (!json_valid(step.parameters.empty() ? std::string("{}") : step.parameters)) {
      throw StudyError(what + ": parameters are not valid JSON: " + step.parameters);
    }
    auto q = impl_->query(
        "INSERT INTO cleaning_step (take_id, position, operation, parameters, annotator, active, "
        "created_at) VALUES (?, ?, ?, ?, ?, ?, ?) RETURNING id");
    q->bind(1, static_cast<int64_t>(step.take_id));
    q->bind(2, position);
    q->bind(3, step.operation);
    q->bind(4, step.parameters.empty() ? std::string("{}") : step.parameters);
    q->bind(5, step.annotator);
    q->bind(6, step.active ? 1 : 0);
    q->bind(7, now_iso());
    id = q.returning_id();
  });
  return id;
}

std::vector<CleaningStep> Study::cleaning_history(Id take_id) const {
  return reading(*impl_, "cleaning recipe of " + take_name(take_id), [&] {
    return read_rows(*impl_, std::string(kCleaningColumns) + "WHERE take_id = ? ORDER BY id",
                     read_step, take_id);
  });
}

std::vector<CleaningStep> Study::cleaning_steps(Id take_id) const {
  return reading(*impl_, "cleaning recipe of " + take_name(take_id), [&] {
    return read_rows(*impl_,
                     std::string(kCleaningColumns) +
                         "WHERE id IN (SELECT MAX(id) FROM cleaning_step WHERE take_id = ? "
                         "GROUP BY position) AND active = 1 ORDER BY position",
                     read_step, take_id);
  });
}

// ---- splits ---------------------------------------------------------------------------

Id Study::add_split(const Split& split) {
  if (split.name.empty()) throw StudyError("a split needs a name");
  if (!(split.test_fraction > 0.0 && split.test_fraction < 1.0)) {
    throw StudyError("split '" + split.name + "': test fraction " +
                     std::to_string(split.test_fraction) + " is not between 0 and 1");
  }
  std::set<Id> seen;
  for (const auto* part : {&split.train, &split.test}) {
    for (Id take_id : *part) {
      if (!seen.insert(take_id).second) {
        throw StudyError("split '" + split.name + "': " + take_name(take_id) + " is listed twice");
      }
    }
  }
  Id id = 0;
  impl_->transaction([&] {
    if (find_split(split.name)) throw StudyError("split '" + split.name + "' already exists");
    auto q = impl_->query(
        "INSERT INTO split (name, kind, seed, test_fraction, created_at) VALUES (?, ?, ?, ?, ?) "
        "RETURNING id");
    q->bind(1, split.name);
    q->bind(2, split_kind_code(split.kind));
    q->bind(3, static_cast<int64_t>(split.seed));
    q->bind(4, split.test_fraction);
    q->bind(5, split.created_at.empty() ? now_iso() : split.created_at);
    id = q.returning_id();
    auto member =
        impl_->query("INSERT INTO split_member (split_id, take_id, role) VALUES (?, ?, ?)");
    for (const auto& [part, role] :
         {std::pair{&split.train, "train"}, std::pair{&split.test, "test"}}) {
      for (Id take_id : *part) {
        require_take(*impl_, take_id);
        member->bind(1, static_cast<int64_t>(id));
        member->bind(2, static_cast<int64_t>(take_id));
        member->bind(3, role);
        member->exec();
        member->reset();
      }
    }
  });
  return id;
}

namespace {

constexpr const char* kSplitColumns =
    "SELECT id, name, kind, seed, test_fraction, created_at FROM split ";

Split read_split_row(storage::Statement& s) {
  Split out;
  out.id = s.getColumn(0).getInt64();
  out.name = s.getColumn(1).getString();
  out.kind = split_kind_from_code(s.getColumn(2).getString());
  out.seed = static_cast<unsigned>(s.getColumn(3).getInt64());
  out.test_fraction = s.getColumn(4).getDouble();
  out.created_at = s.getColumn(5).getString();
  return out;
}

void read_members(Study::Impl& impl, Split& split) {
  auto q = impl.query("SELECT take_id, role FROM split_member WHERE split_id = ? ORDER BY take_id");
  q->bind(1, static_cast<int64_t>(split.id));
  while (q.step()) {
    (q->getColumn(1).getString() == "train" ? split.train : split.test)
        .push_back(q->getColumn(0).getInt64());
  }
}

}  // namespace

std::vector<Split> Study::splits() const {
  return reading(*impl_, "splits", [&] {
    std::vector<Split> out;
    {
      auto q = impl_->query(std::string(kSplitColumns) + "ORDER BY id");
      while (q.step()) out.push_back(read_split_row(*q));
    }
    for (auto& s : out) read_members(*impl_, s);
    return out;
  });
}

Split Study::split(Id id) const {
  return reading(*impl_, "split " + std::to_string(id), [&] {
    Split out;
    {
      auto q = impl_->query(std::string(kSplitColumns) + "WHERE id = ?");
      q->bind(1, static_cast<int64_t>(id));
      if (!q.step()) throw StudyError("split " + std::to_string(id) + " does not exist");
      out = read_split_row(*q);
    }
    read_members(*impl_, out);
    return out;
  });
}

std::optional<Split> Study::find_split(const std::string& name) const {
  return reading(*impl_, "split '" + name + "'", [&]() -> std::optional<Split> {
    Split out;
    {
      auto q = impl_->query(std::string(kSplitColumns) + "WHERE name = ?");
      q->bind(1, name);
      if (!q.step()) return std::nullopt;
      out = read_split_row(*q);
    }
    read_members(*impl_, out);
    return out;
  });
}

void Study::delete_split(const std::string& name) {
  impl_->transaction([&] {
    const auto split = find_split(name);
    if (!split) throw StudyError("no split named '" + name + "'");
    std::vector<Id> runs;
    {
      auto q = impl_->query("SELECT id FROM training_run WHERE split_id = ? ORDER BY id");
      q->bind(1, static_cast<int64_t>(split->id));
      while (q.step()) runs.push_back(q->getColumn(0).getInt64());
    }
    if (!runs.empty()) {
      std::string list;
      for (std::size_t i = 0; i < runs.size(); ++i) {
        if (i == 8) {
          list += " and " + std::to_string(runs.size() - i) + " more";
          break;
        }
        list += (i ? ", #" : "#") + std::to_string(runs[i]);
      }
      throw StudyError("split '" + name + "' is kept: " + std::to_string(runs.size()) +
                       (runs.size() == 1 ? " training run uses it (" : " training runs use it (") +
                       list + ")");
    }
    {
      // A pending run still to be trained keeps its split as a stored run does.
      auto q = impl_->query("SELECT count(*) FROM pending_run WHERE split_id = ?");
      q->bind(1, static_cast<int64_t>(split->id));
      q.step();
      const auto pending = q->getColumn(0).getInt64();
      if (pending > 0) {
        throw StudyError("split '" + name + "' is kept: " + std::to_string(pending) +
                         (pending == 1 ? " pending run uses it" : " pending runs use it"));
      }
    }
    auto q = impl_->query("DELETE FROM split WHERE id = ?");
    q->bind(1, static_cast<int64_t>(split->id));
    q->exec();
  });
}

// ---- training runs, models, metrics ---------------------------------------------------

namespace {

// On a server a running run is tied to its writer's session, not only its process: the session
// holds an advisory lock named by the study's schema and the run's id while the run is running, and
// the server drops it when the session ends, whichever host the writer was on (a node that
// died, a worker killed on a cluster). Everyone may read pg_locks, so any reader can tell.
constexpr const char* kRunLockClass =
    "(SELECT CAST(CAST(oid AS bigint) % 2147483647 AS integer) FROM pg_namespace "
    "WHERE nspname = current_schema())";

std::string run_lock_held(const std::string& run_id, bool by_this_session) {
  return std::string(
             "EXISTS (SELECT 1 FROM pg_locks l WHERE l.locktype = 'advisory' AND "
             "l.granted AND l.objsubid = 2 AND l.database = (SELECT oid FROM pg_database "
             "WHERE datname = current_database()) AND CAST(l.classid AS bigint) = ") +
         kRunLockClass + " AND CAST(l.objid AS bigint) = " + run_id +
         (by_this_session ? " AND l.pid = pg_backend_pid())" : ")");
}

// The columns of read_run; the last says on a server whether the run's session holds it (NULL
// in a file, where the writer's process says).
std::string run_columns(const Study::Impl& impl) {
  const bool server = impl.db->dialect() == storage::Dialect::PostgreSQL;
  return std::string(
             "SELECT id, split_id, method, hyperparameters, seed, status, started_at, "
             "finished_at, seconds, log, code_version, writer_host, writer_pid, writer_start, "
             "writer_token, ") +
         (server ? "CASE WHEN " + run_lock_held("training_run.id", false) + " THEN 1 ELSE 0 END"
                 : std::string("NULL")) +
         " FROM training_run ";
}

// A server session keeps the lock of each run it stores as running, and lets it go when it
// stores the run as anything else.
void hold_run_lock(Study::Impl& impl, Id run_id, bool running) {
  if (impl.db->dialect() != storage::Dialect::PostgreSQL) return;
  auto q = impl.query(running ? "SELECT pg_try_advisory_lock(" + std::string(kRunLockClass) +
                                    ", CAST(?1 AS integer)) WHERE NOT " + run_lock_held("?1", true)
                              : "SELECT pg_advisory_unlock(" + std::string(kRunLockClass) +
                                    ", CAST(?1 AS integer)) WHERE " + run_lock_held("?1", true));
  q->bind(1, static_cast<int64_t>(run_id));
  while (q.step()) {
  }
}

TrainingRun read_run(storage::Statement& s) {
  TrainingRun r;
  r.id = s.getColumn(0).getInt64();
  r.split_id = s.getColumn(1).getInt64();
  r.method = s.getColumn(2).getString();
  r.hyperparameters = s.getColumn(3).getString();
  r.seed = static_cast<unsigned>(s.getColumn(4).getInt64());
  r.status = run_status_from_code(s.getColumn(5).getString());
  r.started_at = s.getColumn(6).getString();
  r.finished_at = s.getColumn(7).getString();
  r.seconds = s.getColumn(8).getDouble();
  r.log = s.getColumn(9).getString();
  r.code_version = s.getColumn(10).getString();
  // A run whose trainer died reads as interrupted, as a take whose recorder died does.
  if (r.status == RunStatus::Running) {
    // On a server both must hold: the lock covers other hosts, where writer_alive cannot look,
    // and the process here is known dead at once, before the server has noticed its session end.
    const bool alive = writer_alive({s.getColumn(11).getString(), s.getColumn(12).getInt64(),
                                     s.getColumn(13).getInt64(), s.getColumn(14).getString()}) &&
                       (s.getColumn(15).isNull() || s.getColumn(15).getInt64() != 0);
    if (!alive) r.status = RunStatus::Interrupted;
  }
  return r;
}

}  // namespace

void check_run(Study::Impl& impl, const TrainingRun& run, const std::string& what) {
  if (run.method.empty()) throw StudyError(what + " needs a method");
  {
    auto q = impl.query("SELECT 1 FROM split WHERE id = ?");
    q->bind(1, static_cast<int64_t>(run.split_id));
    if (!q.step()) {
      throw StudyError(what + ": split " + std::to_string(run.split_id) + " does not exist");
    }
  }
  if (!json_valid(run.hyperparameters.empty() ? std::string("{}") : run.hyperparameters)) {
    throw StudyError(what + ": hyper-parameters are not valid JSON: " + run.hyperparameters);
  }
}

namespace {

// A running run remembers this connection as its writer (dataset/recording_owner.h).
void bind_run(storage::Statement& q, const TrainingRun& run, const std::string& token) {
  q.bind(1, static_cast<int64_t>(run.split_id));
  q.bind(2, run.method);
  q.bind(3, run.hyperparameters.empty() ? std::string("{}") : run.hyperparameters);
  q.bind(4, static_cast<int64_t>(run.seed));
  q.bind(5, run_status_code(run.status));
  q.bind(6, run.started_at.empty() ? now_iso() : run.started_at);
  q.bind(7, run.finished_at);
  q.bind(8, run.seconds);
  q.bind(9, run.log);
  q.bind(10, run.code_version);
  const bool running = run.status == RunStatus::Running;
  const RecordingWriter writer = running ? this_writer(token) : RecordingWriter{};
  q.bind(11, writer.host);
  q.bind(12, static_cast<int64_t>(writer.pid));
  q.bind(13, static_cast<int64_t>(writer.start));
  q.bind(14, writer.token);
}

}  // namespace

Id Study::add_run(const TrainingRun& run) {
  Id id = 0;
  impl_->transaction([&] {
    check_run(*impl_, run, "training run");
    auto q = impl_->query(
        "INSERT INTO training_run (split_id, method, hyperparameters, seed, status, started_at, "
        "finished_at, seconds, log, code_version, writer_host, writer_pid, writer_start, "
        "writer_token) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING id");
    bind_run(*q, run, impl_->token);
    id = q.returning_id();
    hold_run_lock(*impl_, id, run.status == RunStatus::Running);
  });
  return id;
}

void Study::update_run(const TrainingRun& run) {
  const std::string what = "training run " + std::to_string(run.id);
  impl_->transaction([&] {
    check_run(*impl_, run, what);
    auto q = impl_->query(
        "UPDATE training_run SET split_id = ?, method = ?, hyperparameters = ?, seed = ?, "
        "status = ?, started_at = ?, finished_at = ?, seconds = ?, log = ?, code_version = ?, "
        "writer_host = ?, writer_pid = ?, writer_start = ?, writer_token = ? WHERE id = ?");
    bind_run(*q, run, impl_->token);
    q->bind(15, static_cast<int64_t>(run.id));
    if (q->exec() == 0) throw StudyError(what + " does not exist");
    hold_run_lock(*impl_, run.id, run.status == RunStatus::Running);
  });
}

std::vector<TrainingRun> Study::runs() const {
  return reading(*impl_, "training runs",
                 [&] { return read_rows(*impl_, run_columns(*impl_) + "ORDER BY id", read_run); });
}

TrainingRun Study::run(Id id) const {
  return reading(*impl_, "training run " + std::to_string(id), [&] {
    return read_row(*impl_, run_columns(*impl_) + "WHERE id = ?", id, "training run", read_run);
  });
}

Id Study::add_model(Id run_id, const std::string& name, const std::vector<unsigned char>& blob) {
  Id id = 0;
  impl_->transaction([&] {
    run(run_id);
    auto q = impl_->query(
        "INSERT INTO model (run_id, name, blob, created_at) VALUES (?, ?, ?, ?) RETURNING id");
    q->bind(1, static_cast<int64_t>(run_id));
    q->bind(2, name);
    q->bind_blob(3, blob.data(), blob.size());
    q->bind(4, now_iso());
    id = q.returning_id();
  });
  return id;
}

std::vector<unsigned char> Study::model_blob(Id model_id) const {
  return reading(*impl_, "model " + std::to_string(model_id), [&] {
    auto q = impl_->query("SELECT blob FROM model WHERE id = ?");
    q->bind(1, static_cast<int64_t>(model_id));
    if (!q.step()) throw StudyError("model " + std::to_string(model_id) + " does not exist");
    const storage::Column c = q->getColumn(0);
    const auto* data = static_cast<const unsigned char*>(c.getBlob());
    return std::vector<unsigned char>(data, data + c.getBytes());
  });
}

std::optional<Id> Study::model_of_run(Id run_id) const {
  return reading(*impl_, "model of run " + std::to_string(run_id), [&]() -> std::optional<Id> {
    auto q = impl_->query("SELECT id FROM model WHERE run_id = ? ORDER BY id DESC LIMIT 1");
    q->bind(1, static_cast<int64_t>(run_id));
    if (!q.step()) return std::nullopt;
    return q->getColumn(0).getInt64();
  });
}

void Study::add_metrics(const std::vector<Metric>& metrics) {
  impl_->transaction([&] {
    std::set<Id> runs_seen;
    // PostgreSQL names the unique index's columns; SQLite matches an expression index only
    // without them.
    auto q = impl_->query(std::string("INSERT INTO metric (run_id, take_id, name, variant, value) "
                                      "VALUES (?, ?, ?, ?, ?) ON CONFLICT ") +
                          (impl_->db->dialect() == storage::Dialect::PostgreSQL
                               ? "(run_id, (COALESCE(take_id, 0)), name, variant) "
                               : "") +
                          "DO UPDATE SET value = excluded.value");
    for (const Metric& m : metrics) {
      if (m.name.empty())
        throw StudyError("a metric of run " + std::to_string(m.run_id) + " needs a name");
      if (runs_seen.insert(m.run_id).second) run(m.run_id);
      if (m.take_id) {
        auto t = impl_->query("SELECT 1 FROM take WHERE id = ?");
        t->bind(1, static_cast<int64_t>(*m.take_id));
        if (!t.step()) {
          throw StudyError("metric " + m.name + " of run " + std::to_string(m.run_id) + ": " +
                           take_name(*m.take_id) + " does not exist");
        }
      }
      q->bind(1, static_cast<int64_t>(m.run_id));
      bind_optional(*q, 2, m.take_id);
      q->bind(3, m.name);
      q->bind(4, m.variant);
      q->bind(5, m.value);
      q->exec();
      q->reset();
    }
  });
}

std::vector<Metric> Study::metrics(Id run_id) const {
  return reading(*impl_, "metrics of run " + std::to_string(run_id), [&] {
    auto q = impl_->query(
        "SELECT run_id, take_id, name, variant, value FROM metric WHERE run_id = ? ORDER BY id");
    q->bind(1, static_cast<int64_t>(run_id));
    std::vector<Metric> out;
    while (q.step()) {
      Metric m;
      m.run_id = q->getColumn(0).getInt64();
      m.take_id = column_optional_id(*q, 1);
      m.name = q->getColumn(2).getString();
      m.variant = q->getColumn(3).getString();
      m.value = q->getColumn(4).getDouble();
      out.push_back(m);
    }
    return out;
  });
}

}  // namespace pairlab
