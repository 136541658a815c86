#include "bicopter/report/bench_tuning.hpp"

#include <filesystem>
#include <system_error>

#include "sim/scenario.hpp"

namespace bicopter {

namespace fs = std::filesystem;

std::optional<BenchTuning> bench_tuning_of(const std::string& profile,
                                           const std::string& bench_label) {
  const fs::path p(profile);
  const fs::path tuned = p.parent_path() / p.stem() / (bench_label + ".toml");
  std::error_code ec;
  if (!fs::is_regular_file(tuned, ec)) return std::nullopt;
  BenchTuning t;
  t.profile = tuned.lexically_normal().string();
  t.record = read_tuning_record(t.profile);
  return t;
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
