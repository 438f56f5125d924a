// A small pool of threads that runs one indexed job at a time across them and the caller: what the planner
// needs to evaluate a batch of candidates at once. Idle threads block (no spinning): where cores are few, a
// spinning thread takes the core from the one doing the work (README, Benchmarks).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace graspkit {

class ParallelFor {
 public:
  /// `threads` in all, the caller included (0: one per hardware thread).
  explicit ParallelFor(int threads = 0);
  ~ParallelFor();
  ParallelFor(const ParallelFor&) = delete;
  ParallelFor& operator=(const ParallelFor&) = delete;

  int threads() const { return int(pool_.size()) + 1; }
  /// Calls job(index, thread) for every index in [0, n), thread in [0, threads()) naming who runs it (for
  /// per-thread scratch), and returns once all have returned. The first exception a job throws is rethrown
  /// here (the other indices still run).
  void run(std::size_t n, const std::function<void(std::size_t index, int thread)>& job);

 private:
  void work(int thread);
  void drain(int thread);

  std::vector<std::thread> pool_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t, int)>* job_ = nullptr;
  std::size_t size_ = 0, next_ = 0, finished_ = 0;  // indices in the job, handed out, done (all under mutex_)
  unsigned generation_ = 0;                         // one per run() that wakes the pool
  bool stopping_ = false;
  std::exception_ptr failure_;
};

}  // namespace graspkit
