// sim/parallel.hpp — the one worker pool: Monte Carlo batches and the tuner's evaluations both
// run their jobs through it.
//
// Workers take job indices from a shared counter and each job writes only its own slot, so
// neither the order nor the number of threads can change a result. The calling thread is one of
// the workers.
#ifndef SIM_PARALLEL_HPP
#define SIM_PARALLEL_HPP

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace sim {

/// The number of workers for `jobs` jobs on `threads` threads (0 = hardware concurrency): at
/// least one, never more than there are jobs.
inline std::size_t worker_count(std::size_t jobs, int threads) {
  const std::size_t wanted = threads > 0 ? static_cast<std::size_t>(threads)
                                         : std::max(1U, std::thread::hardware_concurrency());
  return std::max<std::size_t>(1, std::min(jobs, wanted));
}

/// Runs jobs 0..jobs−1. Each worker calls make_worker() once and then the function it returned
/// on every index it takes; what a worker needs of its own (a controller copy) lives in there.
template <class MakeWorker>
void run_parallel(std::size_t jobs, int threads, MakeWorker make_worker) {
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    auto job = make_worker();
    for (std::size_t i = next++; i < jobs; i = next++) job(i);
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < worker_count(jobs, threads); ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
}

}  // namespace sim

#endif  // SIM_PARALLEL_HPP
