// Pending runs: a cross-validation's or sweep's runs stored before anyone trains them, and the
// claim that hands each to exactly one worker (docs/cluster.md). A claim is the training run
// itself, stored as running with the claiming connection as its writer: whether the worker
// still lives is then the run's own rule (dataset/recording_owner.h), nothing new to keep alive.
#include "dataset/study.h"
#include "dataset/study_impl.h"
#include "schema/version.h"

namespace pairlab {
namespace {

constexpr const char* kPendingColumns =
    "SELECT p.id, p.split_id, p.method, p.hyperparameters, p.seed, p.run_id FROM pending_run p ";

PendingRun read_pending(storage::Statement& s) {
  PendingRun p;
  p.id = s.getColumn(0).getInt64();
  p.split_id = s.getColumn(1).getInt64();
  p.method = s.getColumn(2).getString();
  p.hyperparameters = s.getColumn(3).getString();
  p.seed = static_cast<unsigned>(s.getColumn(4).getInt64());
  p.run_id = column_optional_id(s, 5);
  return p;
}

PendingRun::State state_of(RunStatus status) {
  switch (status) {
    case RunStatus::Running:
      return PendingRun::State::Running;
    case RunStatus::Complete:
      return PendingRun::State::Done;
    case RunStatus::Failed:
      return PendingRun::State::Failed;
    case RunStatus::Cancelled:
    case RunStatus::Interrupted:
      break;
  }
  return PendingRun::State::Pending;
}

TrainingRun as_run(const PendingRun& pending) {
  TrainingRun run;
  run.split_id = pending.split_id;
  run.method = pending.method;
  run.hyperparameters = pending.hyperparameters;
  run.seed = pending.seed;
  return run;
}

// On a server a login without a trainer's grants would be refused mid-way by the server's
// "permission denied"; said first, in the words of the roles (docs/server.md, docs/cluster.md).
void require_trainer(Study::Impl& impl, const std::string& doing) {
  if (impl.db->dialect() != storage::Dialect::PostgreSQL) return;
  auto q = impl.query(
      "SELECT current_user, CASE WHEN has_table_privilege('training_run', 'INSERT') AND "
      "has_table_privilege('training_run', 'UPDATE') AND has_table_privilege('pending_run', "
      "'INSERT') AND has_table_privilege('pending_run', 'UPDATE') THEN 1 ELSE 0 END");
  q.step();
  const std::string login = q->getColumn(0).getString();
  if (q->getColumn(1).getInt64() != 0) return;
  throw StudyError(impl.path.string() + ": the login '" + login + "' may not " + doing +
                   ": it may not write training runs (it needs the study's trainer role, "
                   "pairlab_<schema>_trainer; docs/cluster.md)");
}

}  // namespace

std::vector<Id> Study::add_pending_runs(const std::vector<PendingRun>& runs) {
  std::vector<Id> ids;
  require_trainer(*impl_, "queue runs");
  impl_->transaction([&] {
    const std::string stored_at = now_iso();
    for (std::size_t i = 0; i < runs.size(); ++i) {
      check_run(*impl_, as_run(runs[i]), "pending run " + std::to_string(i + 1));
      auto q = impl_->query(
          "INSERT INTO pending_run (split_id, method, hyperparameters, seed, stored_at) "
          "VALUES (?, ?, ?, ?, ?) RETURNING id");
      q->bind(1, static_cast<int64_t>(runs[i].split_id));
      q->bind(2, runs[i].method);
      q->bind(3, runs[i].hyperparameters.empty() ? std::string("{}") : runs[i].hyperparameters);
      q->bind(4, static_cast<int64_t>(runs[i].seed));
      q->bind(5, stored_at);
      ids.push_back(q.returning_id());
    }
  });
  return ids;
}

std::vector<PendingRun> Study::pending_runs() const {
  return reading(*impl_, "pending runs", [&] {
    auto pending = read_rows(*impl_, std::string(kPendingColumns) + "ORDER BY p.id", read_pending);
    for (auto& p : pending) {
      if (p.run_id) p.state = state_of(run(*p.run_id).status);
    }
    return pending;
  });
}

std::optional<TrainingRun> Study::claim_pending_run() {
  std::optional<TrainingRun> claimed;
  require_trainer(*impl_, "claim runs");
  impl_->transaction([&] {
    // Only runs not finished can be claimable; whether a running one's worker lives is
    // decided by reading its run. The write transaction keeps a second worker out until
    // this claim is stored.
    const auto open = read_rows(*impl_,
                                std::string(kPendingColumns) +
                                    "LEFT JOIN training_run r ON r.id = p.run_id "
                                    "WHERE p.run_id IS NULL OR r.status IN ('running', "
                                    "'interrupted', 'cancelled') ORDER BY p.id",
                                read_pending);
    for (const auto& pending : open) {
      if (pending.run_id && state_of(run(*pending.run_id).status) != PendingRun::State::Pending) {
        continue;
      }
      TrainingRun training = as_run(pending);
      training.status = RunStatus::Running;
      training.code_version = code_version();
      training.id = add_run(training);
      auto q = impl_->query("UPDATE pending_run SET run_id = ? WHERE id = ?");
      q->bind(1, static_cast<int64_t>(training.id));
      q->bind(2, static_cast<int64_t>(pending.id));
      q->exec();
      claimed = run(training.id);
      return;
    }
  });
  return claimed;
}

}  // namespace pairlab
