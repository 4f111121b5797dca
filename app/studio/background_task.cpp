#include "app/studio/background_task.h"

#include <QDeadlineTimer>
#include <QThread>
#include <algorithm>
#include <exception>

namespace pairlab::studio {

void TaskContext::report(double fraction, const std::string& message) {
  fraction_.store(std::clamp(fraction, 0.0, 1.0), std::memory_order_relaxed);
  if (!message.empty()) {
    std::lock_guard lock(message_mutex_);
    message_ = message;
  }
  generation_.fetch_add(1, std::memory_order_release);
}

struct BackgroundTask::Job {
  TaskContext context;
  QThread* thread = nullptr;
  std::function<void()> done;
  std::string error;  // set by the worker thread before it ends; read after the join
  bool threw = false;
};

BackgroundTask::BackgroundTask(QObject* parent) : QObject(parent) {
  poll_.setInterval(kProgressInterval);
  connect(&poll_, &QTimer::timeout, this, &BackgroundTask::pollProgress);
}

BackgroundTask::~BackgroundTask() {
  if (!job_) return;
  job_->context.stop_.request_stop();
  QThread* thread = job_->thread;
  disconnect(thread, nullptr, this, nullptr);
  if (thread->wait(QDeadlineTimer(kJoinTimeout.count()))) {
    delete thread;
  } else {
    // The work ignores cancellation for now; let it end on its own rather than freeze the
    // window. The thread's functor keeps the job alive until then.
    QObject::connect(thread, &QThread::finished, thread, &QObject::deleteLater);
  }
}

bool BackgroundTask::start(std::function<void(TaskContext&)> work, std::function<void()> done) {
  if (job_) return false;
  auto job = std::make_shared<Job>();
  job->done = std::move(done);
  job->thread = QThread::create([job, work = std::move(work)] {
    try {
      work(job->context);
    } catch (const std::exception& e) {
      job->threw = true;
      job->error = e.what();
    } catch (...) {
      job->threw = true;
      job->error = "unknown error";
    }
  });
  connect(job->thread, &QThread::finished, this, &BackgroundTask::onThreadFinished);
  job_ = job;
  seen_generation_ = 0;
  job->thread->start();
  poll_.start();
  emit started();
  return true;
}

bool BackgroundTask::running() const {
  return static_cast<bool>(job_);
}

void BackgroundTask::cancel() {
  if (job_) job_->context.stop_.request_stop();
}

bool BackgroundTask::wait(std::chrono::milliseconds timeout) {
  if (!job_) return true;
  return job_->thread->wait(QDeadlineTimer(timeout.count()));
}

void BackgroundTask::pollProgress() {
  if (!job_) return;
  const TaskContext& ctx = job_->context;
  const unsigned generation = ctx.generation_.load(std::memory_order_acquire);
  if (generation == seen_generation_) return;
  seen_generation_ = generation;
  QString message;
  {
    std::lock_guard lock(ctx.message_mutex_);
    message = QString::fromStdString(ctx.message_);
  }
  emit progress(ctx.fraction_.load(std::memory_order_relaxed), message);
}

void BackgroundTask::onThreadFinished() {
  if (!job_) return;
  pollProgress();
  poll_.stop();
  std::shared_ptr<Job> job = std::move(job_);
  job_.reset();
  job->thread->wait();  // already finished: returns at once
  delete job->thread;
  job->thread = nullptr;

  if (job->threw) {
    emit failed(QString::fromStdString(job->error));
  } else if (job->context.cancelled()) {
    emit cancelled();
  } else {
    bool ok = true;
    if (job->done) {
      try {
        job->done();
      } catch (const std::exception& e) {
        ok = false;
        emit failed(QString::fromStdString(e.what()));
      }
    }
    if (ok) emit succeeded();
  }
  emit finished();
}

}  // namespace pairlab::studio
