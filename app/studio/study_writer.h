// Writes to the open study from a page, off the GUI thread. Each write runs on a worker
// (BackgroundTask) with the writer's own Study connection (opened by the first write, used by
// one job at a time), and the caller waits for it in a local event loop: the window keeps
// painting and answering keys while a busy file (up to its busy timeout) or a PostgreSQL server
// takes its time, yet the page still gets its answer in order, as a modal box does. An exception
// of the write is thrown again on the GUI thread, its type kept (a DraftConflict stays one), so
// the page handles it as it handled its own writes (docs/studio.md, "Threading").
//
// While one write waits, a second one is refused with StudyBusy: the page says so instead of
// starting a write inside a write.
#pragma once

#include <QObject>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>

#include "dataset/study.h"

namespace pairlab::studio {

class BackgroundTask;

class StudyBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StudyWriter : public QObject {
  Q_OBJECT
 public:
  StudyWriter(std::filesystem::path study, QObject* parent = nullptr);
  ~StudyWriter() override;

  // Runs `write` on the worker and returns its result once it ended; throws what it threw.
  template <typename T>
  T write(std::function<T(Study&)> write) {
    auto result = std::make_shared<std::optional<T>>();
    run([write = std::move(write), result](Study& study) { result->emplace(write(study)); });
    return std::move(**result);
  }
  void write(std::function<void(Study&)> write) { run(std::move(write)); }

  // A write is on its way (the caller is inside write()).
  bool busy() const { return busy_; }

 signals:
  void busyChanged(bool busy);

 private:
  struct Connection;
  void run(std::function<void(Study&)> write);

  std::shared_ptr<Connection> connection_;
  BackgroundTask* worker_;
  bool busy_ = false;
};

}  // namespace pairlab::studio
