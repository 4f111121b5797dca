// Runs one piece of long work off the GUI thread and reports back on it. The studio's only
// threading helper: opening a study, loading frames, and later training and recording all go
// through it, so every page follows the same rule (docs/studio.md, "Threading").
//
//   auto* task = new BackgroundTask(this);
//   connect(task, &BackgroundTask::progress, bar, [bar](double f, const QString&) { ... });
//   task->run<Result>([path](TaskContext& ctx) { ...; ctx.report(0.5, "half"); return r; },
//                     [this](Result r) { /* GUI thread */ });
//
// The work runs on a QThread. It reports progress through TaskContext (any rate, lock-free for
// the fraction); the GUI pulls the latest value on a ~30 Hz QTimer, so a chatty worker never
// floods the event loop. Cancelling sets an atomic flag the work polls (ctx.cancelled()) or
// reads through ctx.stop_token(). An exception thrown by the work becomes failed(message) on the
// GUI thread; nothing escapes the thread.
//
// One task object runs one job at a time. Destroying it while the job runs requests
// cancellation, waits up to kJoinTimeout, and otherwise lets the thread finish on its own
// (its results are dropped) instead of blocking the window.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>

class QThread;

namespace pairlab::studio {

// What the work sees. Thread-safe; lives as long as the job.
class TaskContext {
 public:
  // fraction in [0, 1] (clamped); message optional (kept when empty).
  void report(double fraction, const std::string& message = {});
  bool cancelled() const { return stop_.stop_requested(); }
  std::stop_token stop_token() const { return stop_.get_token(); }

 private:
  friend class BackgroundTask;
  std::stop_source stop_;
  std::atomic<double> fraction_{0.0};
  std::atomic<unsigned> generation_{0};  // bumped on every report, so the timer sees news
  mutable std::mutex message_mutex_;
  std::string message_;
};

class BackgroundTask : public QObject {
  Q_OBJECT
 public:
  static constexpr std::chrono::milliseconds kProgressInterval{33};
  static constexpr std::chrono::milliseconds kJoinTimeout{2000};

  explicit BackgroundTask(QObject* parent = nullptr);
  ~BackgroundTask() override;

  // Starts `work` on a new thread; `done` runs on the GUI thread with its result unless the job
  // was cancelled or threw. Returns false (and starts nothing) while a job is running.
  template <typename T>
  bool run(std::function<T(TaskContext&)> work, std::function<void(T)> done) {
    auto result = std::make_shared<std::optional<T>>();
    return start([work = std::move(work), result](TaskContext& ctx) { result->emplace(work(ctx)); },
                 [done = std::move(done), result] {
                   if (*result) done(std::move(**result));
                 });
  }
  bool start(std::function<void(TaskContext&)> work, std::function<void()> done = {});

  bool running() const;
  // Asks the running job to stop; it ends with cancelled() once it notices.
  void cancel();
  // Blocks up to `timeout` for the running job to end (tests, shutdown). True when it ended.
  bool wait(std::chrono::milliseconds timeout);

 signals:
  void started();
  // Coalesced: at most once per kProgressInterval, and only when the work reported something new.
  void progress(double fraction, const QString& message);
  void succeeded();
  void failed(const QString& message);
  void cancelled();
  // After succeeded/failed/cancelled: the task can run again.
  void finished();

 private:
  struct Job;
  void pollProgress();
  void onThreadFinished();

  std::shared_ptr<Job> job_;
  QTimer poll_;
  unsigned seen_generation_ = 0;
};

}  // namespace pairlab::studio
