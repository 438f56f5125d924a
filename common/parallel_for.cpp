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
  std::unique_lock<std::mutex> lock(mutex_);
  while (next_ < size_) {
    const std::size_t index = next_++;
    const auto* job = job_;
    lock.unlock();
    try {
      (*job)(index, thread);
    } catch (...) {
      lock.lock();
      if (!failure_) failure_ = std::current_exception();
      lock.unlock();
    }
    lock.lock();
    if (++finished_ == size_) done_.notify_one();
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
  }
}

void ParallelFor::run(std::size_t n, const std::function<void(std::size_t, int)>& job) {
  if (n == 0) return;
  bool shared = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &job;
    size_ = n;
    next_ = finished_ = 0;
    failure_ = nullptr;
    shared = n > 1 && !pool_.empty();
    if (shared) ++generation_;
  }
  if (shared) wake_.notify_all();
  drain(0);
  // Done when every index is: a pool thread that wakes only now finds nothing left and sleeps again.
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return finished_ == size_; });
  if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
}

}  // namespace graspkit
