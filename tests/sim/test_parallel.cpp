// The worker pool: every job runs exactly once, on as many workers as asked and no more than
// there are jobs, and each worker's own state is made once per worker.
#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "sim/parallel.hpp"

namespace {

TEST(Parallel, WorkerCountIsBoundedByJobsAndAtLeastOne) {
  EXPECT_EQ(sim::worker_count(10, 3), 3u);
  EXPECT_EQ(sim::worker_count(2, 8), 2u);
  EXPECT_EQ(sim::worker_count(0, 4), 1u);
  EXPECT_GE(sim::worker_count(100, 0), 1u);  // 0 = hardware concurrency
}

TEST(Parallel, EveryJobRunsExactlyOnceForAnyThreadCount) {
  for (const int threads : {1, 2, 7}) {
    for (const std::size_t jobs :
         {std::size_t{0}, std::size_t{1}, std::size_t{5}, std::size_t{200}}) {
      std::vector<int> runs(jobs, 0);
      std::atomic<int> workers{0};
      sim::run_parallel(jobs, threads, [&] {
        ++workers;
        return [&](std::size_t i) { ++runs[i]; };  // slot i is written by one job only
      });
      for (std::size_t i = 0; i < jobs; ++i) EXPECT_EQ(runs[i], 1) << threads << " " << i;
      EXPECT_EQ(static_cast<std::size_t>(workers.load()), sim::worker_count(jobs, threads));
    }
  }
}

}  // namespace
