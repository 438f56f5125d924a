// The planner's thread pool: every index runs exactly once, thread ids stay in range, a job's exception
// reaches the caller and the pool stays usable.
#include <graspkit/common/error.h>
#include <graspkit/common/parallel_for.h>

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

namespace graspkit::testing {
namespace {

TEST(ParallelFor, EveryIndexOnceOnEveryThreadCount) {
  for (int threads : {1, 2, 5}) {
    ParallelFor parallel(threads);
    EXPECT_EQ(parallel.threads(), threads);
    for (std::size_t n : {0, 1, 7, 1000}) {
      std::vector<std::atomic<int>> runs(n);
      std::atomic<bool> thread_in_range{true};
      parallel.run(n, [&](std::size_t i, int thread) {
        runs[i].fetch_add(1);
        if (thread < 0 || thread >= threads) thread_in_range = false;
      });
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(runs[i].load(), 1) << "index " << i << " of " << n;
      EXPECT_TRUE(thread_in_range);
    }
  }
  EXPECT_GE(ParallelFor().threads(), 1);
}

TEST(ParallelFor, AJobsExceptionReachesTheCaller) {
  ParallelFor parallel(2);
  std::atomic<int> ran{0};
  EXPECT_THROW(parallel.run(100,
                            [&](std::size_t i, int) {
                              ran.fetch_add(1);
                              if (i == 17) throw Error("index 17 failed");
                            }),
               Error);
  EXPECT_EQ(ran.load(), 100) << "the other indices still run";
  std::atomic<int> after{0};
  parallel.run(10, [&](std::size_t, int) { after.fetch_add(1); });
  EXPECT_EQ(after.load(), 10);
}

}  // namespace
}  // namespace graspkit::testing
