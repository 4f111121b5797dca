#include "app/studio/draft_keeper.h"

#include <QCoreApplication>
#include <QEvent>
#include <QEventLoop>
#include <QTimer>
#include <QtGlobal>

#include "app/studio/background_task.h"

namespace pairlab::studio {

struct DraftKeeper::Connection {
  std::filesystem::path path;
  std::optional<Study> study;  // opened by the first write
};

namespace {
// A keep is one small transaction; this only bounds a wait on another process's long write.
constexpr std::chrono::milliseconds kSettleTimeout{15000};
}  // namespace

DraftKeeper::DraftKeeper(std::filesystem::path study, QObject* parent)
    : QObject(parent), connection_(std::make_shared<Connection>()) {
  connection_->path = std::move(study);
  writer_ = new BackgroundTask(this);
  delay_ = new QTimer(this);
  delay_->setSingleShot(true);
  delay_->setInterval(kDelay);
  connect(delay_, &QTimer::timeout, this, &DraftKeeper::writeNow);
  connect(writer_, &BackgroundTask::failed, this, &DraftKeeper::onWriteFailed);
  connect(writer_, &BackgroundTask::succeeded, this, &DraftKeeper::onWritten);
}

DraftKeeper::~DraftKeeper() {
  blockSignals(true);  // the page that listens is going away
  delay_->stop();
  settle();
  if (pending_.empty()) return;
  try {
    if (writer_->running()) {
      // The last write is stuck on a lock; its connection is still in use there.
      Connection own{connection_->path, std::nullopt};
      write(own, pending_);
    } else {
      write(*connection_, pending_);
    }
  } catch (const std::exception& e) {
    qWarning("pairlab-studio: unsaved drafts not kept in %s: %s", connection_->path.c_str(),
             e.what());
  }
}

void DraftKeeper::keep(Id take_id, const std::string& annotator, std::optional<KeptDraft> draft) {
  pending_[{take_id, annotator}] = std::move(draft);
  if (!writer_->running()) delay_->start();
}

void DraftKeeper::forget(Id take_id, const std::string& annotator) {
  pending_.erase({take_id, annotator});
}

void DraftKeeper::settle() {
  if (!writer_->running()) return;
  writer_->wait(kSettleTimeout);
  // Deliver the job's end now, so a failed batch is back in pending_ before the caller's
  // forget() and not after it.
  QCoreApplication::sendPostedEvents(writer_, QEvent::MetaCall);
}

void DraftKeeper::settleAnswering() {
  if (!writer_->running()) return;
  QEventLoop loop;
  // finished comes after succeeded / failed: a failed batch is back in pending_ by then.
  connect(writer_, &BackgroundTask::finished, &loop, &QEventLoop::quit);
  loop.exec();
}

bool DraftKeeper::idle() const {
  return pending_.empty() && !writer_->running() && !delay_->isActive();
}

void DraftKeeper::write(Connection& connection, const Batch& batch) {
  if (!connection.study) connection.study.emplace(Study::open(connection.path));
  Study& study = *connection.study;
  study.transaction([&] {
    for (const auto& [key, draft] : batch) {
      if (draft) {
        study.keep_draft(*draft);
      } else {
        study.discard_draft(key.first, key.second);
      }
    }
  });
}

void DraftKeeper::writeNow() {
  if (pending_.empty() || writer_->running()) return;
  in_flight_ = std::make_shared<Batch>(std::move(pending_));
  pending_.clear();
  writer_->start(
      [connection = connection_, batch = in_flight_](TaskContext&) { write(*connection, *batch); });
}

void DraftKeeper::onWriteFailed(const QString& message) {
  // Edits made meanwhile are newer than the batch; the rest is tried again a little later
  // (a lock held elsewhere passes; a study that refuses writes keeps saying so, quietly).
  if (in_flight_) {
    for (auto& [key, draft] : *in_flight_) pending_.try_emplace(key, std::move(draft));
  }
  in_flight_.reset();
  emit failed(message);
  QTimer::singleShot(kRetry, this, [this] {
    if (!pending_.empty()) delay_->start();
  });
}

void DraftKeeper::onWritten() {
  in_flight_.reset();
  emit kept();
  if (!pending_.empty()) delay_->start();
}

}  // namespace pairlab::studio
