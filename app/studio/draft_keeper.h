// Keeps the Clips page's unsaved drafts in the study file while the annotator edits, so a crash
// of the studio loses at most the last kDelay of work (docs/decisions/2026-12-16-annotator-
// drafts.md). The GUI thread only hands over the latest state of each take's draft; a
// BackgroundTask writes what changed in one transaction. The tasks share one connection of the
// keeper's own, opened by the first and used by one job at a time (never two threads at once),
// so a keep does not reopen the study.
//
// Before a page saves or discards a draft (one transaction with the version, StudyWriter),
// it calls settleAnswering() and forget(), so a write still in flight cannot bring the draft back.
// Destroying the keeper writes what is still pending: a window closed without saving keeps its
// drafts for the next start.
#pragma once

#include <QObject>
#include <QString>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "dataset/study.h"

class QTimer;

namespace pairlab::studio {

class BackgroundTask;

class DraftKeeper : public QObject {
  Q_OBJECT
 public:
  // Edits within this time are written together.
  static constexpr std::chrono::milliseconds kDelay{300};
  // After a failed write.
  static constexpr std::chrono::milliseconds kRetry{2000};

  explicit DraftKeeper(std::filesystem::path study, QObject* parent = nullptr);
  ~DraftKeeper() override;

  // The latest state of the draft of (take, annotator): kept when given, removed when empty
  // (saved, undone to the saved state, discarded).
  void keep(Id take_id, const std::string& annotator, std::optional<KeptDraft> draft);
  // Drops what is pending for (take, annotator): the caller just wrote it itself.
  void forget(Id take_id, const std::string& annotator);
  // Waits for the write in flight, if any (it is one small transaction).
  void settle();
  // The same, while the window keeps answering (a local event loop): before a page's own write,
  // when the keep in flight may be waiting for a lock held elsewhere.
  void settleAnswering();
  // Nothing pending and nothing being written.
  bool idle() const;

 signals:
  // After each batch reached the file.
  void kept();
  // A batch could not be written; it is tried again after kRetry.
  void failed(const QString& message);

 private:
  using Key = std::pair<Id, std::string>;
  using Batch = std::map<Key, std::optional<KeptDraft>>;
  struct Connection;
  void writeNow();
  void onWriteFailed(const QString& message);
  void onWritten();
  static void write(Connection& connection, const Batch& batch);

  std::shared_ptr<Connection> connection_;
  Batch pending_;
  std::shared_ptr<Batch> in_flight_;
  BackgroundTask* writer_;
  QTimer* delay_;
};

}  // namespace pairlab::studio
