#include "bicopter/report/bench_tuning.hpp"

#include <filesystem>
#include <system_error>

#include "sim/scenario.hpp"

namespace bicopter {

namespace fs = std::filesystem;

std::string profile_for_bench(const std::string& profile, const std::string& bench_label) {
  if (bench_label == kReferenceBenchLabel) return profile;
  const fs::path p(profile);
  const fs::path tuned = p.parent_path() / bench_label / p.filename();
  std::error_code ec;
  return fs::exists(tuned, ec) ? tuned.string() : profile;
}

std::optional<BenchTuning> bench_tuning_of(const std::string& profile,
                                           const std::string& bench_label) {
  const std::string flown = profile_for_bench(profile, bench_label);
  if (flown == profile) return std::nullopt;
  return BenchTuning{flown, read_tuning_record(flown)};
}

nlohmann::json bench_tuning_json(const std::optional<BenchTuning>& t, const LoadedController& c) {
  if (!t) return nullptr;
  nlohmann::json keys;
  if (!c.scenarios.empty()) {
    const nlohmann::json controller =
        sim::resolved_config(c.scenarios.front().config)["controller"];
    if (controller.contains(c.kind)) keys = controller[c.kind];
  }
  const TuningRecord& r = t->record;
  auto text = [](const std::string& s) { return s.empty() ? nlohmann::json() : nlohmann::json(s); };
  return {{"profile", t->profile},  {"command", text(r.command)}, {"spec", text(r.spec)},
          {"bench", text(r.bench)}, {"cost", text(r.cost)},       {"keys", keys}};
}

}  // namespace bicopter
