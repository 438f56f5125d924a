#include "parallel_for.h"

#include <algorithm>
#include <utility>

namespace graspkit {

ParallelFor::ParallelFor(int threads) {
  const int n = threads > 0 ? threads : std::max(1, int(std::thread::hardware_concurrency()));
  for (int t = 1; t < n; ++t) pool_.emplace_back([this, t] { work(t); });
}

ParallelFor::~ParallelFor() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : pool_) t.join();
}

void ParallelFor::drain(int thread) {
  for (;;) {
    std::size_t index;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (next_ >= size_) return;
      index = next_++;
    }
    try {
      (*job_)(index, thread);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!failure_) failure_ = std::current_exception();
    }
  }
}

void ParallelFor::work(int thread) {
  unsigned seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    drain(thread);
    std::lock_guard<std::mutex> lock(mutex_);
    if (--busy_ == 0) done_.notify_one();
  }
}

void ParallelFor::run(std::size_t n, const std::function<void(std::size_t, int)>& job) {
  if (n == 0) return;
  bool shared = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &job;
    size_ = n;
    next_ = 0;
    failure_ = nullptr;
    shared = n > 1 && !pool_.empty();
    if (shared) {
      busy_ = int(pool_.size());
      ++generation_;
    }
  }
  if (shared) wake_.notify_all();
  drain(0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return busy_ == 0; });
  job_ = nullptr;
  if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
}

}  // namespace graspkit
