#include "trainer/threads.h"

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace pairlab::trainer {

void flush_denormals() {
#if defined(__SSE__)
  _mm_setcsr(_mm_getcsr() | 0x8040);  // FTZ | DAZ
#endif
}

ThreadPool::ThreadPool(int threads) {
  const int n = threads < 1 ? 1 : threads;
  errors_.resize(n);
  for (int part = 1; part < n; ++part) workers_.emplace_back([this, part] { loop(part); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadPool::run(const std::function<void(int)>& work) {
  flush_denormals();
  {
    std::lock_guard lock(mutex_);
    work_ = &work;
    pending_ = static_cast<int>(workers_.size());
    for (auto& e : errors_) e = nullptr;
    ++generation_;
  }
  wake_.notify_all();
  try {
    work(0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
  work_ = nullptr;
  for (auto& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

void ThreadPool::loop(int part) {
  flush_denormals();
  long long seen = 0;
  for (;;) {
    const std::function<void(int)>* work = nullptr;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      work = work_;
    }
    try {
      (*work)(part);
    } catch (...) {
      errors_[part] = std::current_exception();
    }
    {
      std::lock_guard lock(mutex_);
      --pending_;
    }
    done_.notify_all();
  }
}

}  // namespace pairlab::trainer
