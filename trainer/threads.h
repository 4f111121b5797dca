// A persistent pool of worker threads for the trainer's hand-made data parallelism: the
// caller's thread takes part 0, the workers parts 1..n-1, and run() returns when all are done.
// Every thread of the pool (and the caller, on first use) flushes denormals to zero: gradients
// of saturated gates underflow and denormal arithmetic is many times slower.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace pairlab::trainer {

void flush_denormals();

class ThreadPool {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls work(part) for part in [0, size()); exceptions from a part are rethrown here.
  void run(const std::function<void(int part)>& work);

 private:
  void loop(int part);
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* work_ = nullptr;
  long long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;
};

}  // namespace pairlab::trainer
