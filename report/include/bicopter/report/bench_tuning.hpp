// bicopter/report/bench_tuning.hpp — a controller profile's tuning for one bench. `reproduce` and
// `compare` fly the profile `<dir>/<name>.toml` on the bench labelled B with `<dir>/B/<name>.toml`
// when there is one: the profile `bicopter tune SPEC --bench benches/B.toml` wrote for that bench
// (its header records the command), so the controller's tuned terms are that bench's, not
// another's. The reference bench's profiles are `<dir>/<name>.toml` themselves.
#ifndef BICOPTER_REPORT_BENCH_TUNING_HPP
#define BICOPTER_REPORT_BENCH_TUNING_HPP

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "bicopter/report/suite_run.hpp"
#include "bicopter/report/tuning_record.hpp"

namespace bicopter {

struct BenchTuning {
  std::string profile;  ///< the tuned profile, `<dir>/<bench>/<name>.toml`
  TuningRecord record;  ///< what its `bicopter tune` header says
};

/// The profile to fly for `profile` on the bench labelled `bench_label` (bench_label() of its
/// file): `<dir>/<bench_label>/<name>.toml` when that exists, else `profile`. The one place that
/// knows the layout; a file there that does not load is the caller's error, never skipped.
std::string profile_for_bench(const std::string& profile, const std::string& bench_label);

/// The tuning of `profile` for the bench labelled `bench_label`; nullopt when there is none.
std::optional<BenchTuning> bench_tuning_of(const std::string& profile,
                                           const std::string& bench_label);

/// {"profile", "command", "spec", "bench", "cost", "keys"}: keys is the controller's own table
/// (`controller.<kind>`, e.g. controller.tsk) as `c` flies it; null when `t` is empty.
nlohmann::json bench_tuning_json(const std::optional<BenchTuning>& t, const LoadedController& c);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_BENCH_TUNING_HPP
