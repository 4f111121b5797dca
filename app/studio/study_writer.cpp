#include "app/studio/study_writer.h"

#include <QEventLoop>
#include <QPointer>

#include "app/studio/background_task.h"

namespace pairlab::studio {

struct StudyWriter::Connection {
  std::filesystem::path path;
  std::optional<Study> study;
};

StudyWriter::StudyWriter(std::filesystem::path study, QObject* parent)
    : QObject(parent), connection_(std::make_shared<Connection>()) {
  connection_->path = std::move(study);
  worker_ = new BackgroundTask(this);
}

StudyWriter::~StudyWriter() = default;

void StudyWriter::run(std::function<void(Study&)> write) {
  if (busy_) throw StudyBusy("another change is still being written to the study");
  struct Outcome {
    bool ended = false;
    std::exception_ptr error;
  };
  auto outcome = std::make_shared<Outcome>();
  QEventLoop loop;
  // The job's own end, not the task's signals: BackgroundTask reports a throw only as text.
  const bool started = worker_->start(
      [connection = connection_, write = std::move(write), outcome](TaskContext&) {
        try {
          if (!connection->study) connection->study.emplace(Study::open(connection->path));
          write(*connection->study);
        } catch (...) {
          outcome->error = std::current_exception();
        }
      },
      [outcome] { outcome->ended = true; });
  if (!started) throw StudyBusy("another change is still being written to the study");
  connect(worker_, &BackgroundTask::finished, &loop, &QEventLoop::quit);
  connect(worker_, &QObject::destroyed, &loop, &QEventLoop::quit);
  busy_ = true;
  emit busyChanged(true);
  const QPointer<StudyWriter> alive(this);
  loop.exec();
  if (alive) {
    busy_ = false;
    emit busyChanged(false);
  }
  if (outcome->error) std::rethrow_exception(outcome->error);
  if (!outcome->ended)
    throw std::runtime_error("the change was not written: the studio is closing");
}

}  // namespace pairlab::studio
