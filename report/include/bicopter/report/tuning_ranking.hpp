// bicopter/report/tuning_ranking.hpp — which controllers of a comparison are ranked by the cost
// their tuning reached. A cost compares only with costs of the same definition on the same
// bench (tune::cost_definition), so the ranking holds the profiles tuned on the bench compared
// on with the cost most of them share; every other tuned profile is listed with the reason.
#ifndef BICOPTER_REPORT_TUNING_RANKING_HPP
#define BICOPTER_REPORT_TUNING_RANKING_HPP

#include <cstddef>
#include <string>
#include <vector>

#include "bicopter/report/tuning_record.hpp"

namespace bicopter {

struct TuningRank {
  TuningRecord record;
  bool on_bench = false;   ///< tuned on the bench compared on
  std::size_t rank = 0;    ///< 1 = the lowest cost; 0 = not ranked
  std::string not_ranked;  ///< why a tuned profile is not ranked ("" when ranked or not tuned)
};

/// The rank of each of `profiles` (same order) among those tuned on `bench_file` ("" = the
/// reference bench); the specs their headers name are read under `root`. Throws InputError when
/// such a spec exists but does not load, or lacks a constraint the header's command dropped.
std::vector<TuningRank> rank_tunings(const std::vector<std::string>& profiles,
                                     const std::string& bench_file, const std::string& root);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_TUNING_RANKING_HPP
