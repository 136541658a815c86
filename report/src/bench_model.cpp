#include "bicopter/report/bench_model.hpp"

#include <cstdio>
#include <filesystem>

#include "bicopter/diagnostic.hpp"
#include "bicopter/output/location.hpp"
#include "bicopter/output/text.hpp"
#include "bicopter/report/tuning_record.hpp"
#include "design/model_text.hpp"
#include "design/profile_model.hpp"
#include "sim/fuzzy_model.hpp"
#include "sim/toml_file.hpp"

namespace bicopter {

namespace fs = std::filesystem;

std::optional<BenchModel> design_for_bench(const LoadedController& c, const std::string& bench_file,
                                           const std::string& bench_label,
                                           const std::string& command) {
  if (c.scenarios.empty()) return std::nullopt;
  return design_for_bench(c.scenarios.front(), c.profile, c.label, bench_file, bench_label,
                          command);
}

std::optional<BenchModel> design_for_bench(const sim::Scenario& s, const std::string& profile,
                                           const std::string& label, const std::string& bench_file,
                                           const std::string& bench_label,
                                           const std::string& command) {
  // Tuned terms belong to the model they were tuned on.
  const TuningRecord tuning = read_tuning_record(profile);
  if (tuning.tuned_on(bench_file) && tuning.model.empty()) return std::nullopt;
  const std::optional<design::BenchDesign> b = design::design_for_bench(s, bench_file);
  if (!b) return std::nullopt;
  const design::Design& d = b->design;
  const design::DesignResult& r = b->result;
  const std::string& design_file = b->design_file;
  BenchModel m;
  m.design_file = design_file;
  m.bench = bench_label;
  m.thrust_ratio = b->thrust_ratio;
  m.file = "models/" + output::safe_component(bench_label) + "_" + output::safe_component(label) +
           ".toml";
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.4g", m.thrust_ratio);
  m.text = design::model_text(
      d, r,
      "`" + command + "` from " + output::one_line(design_file) + " for the " +
          output::one_line(bench_label) + " bench (" +
          (bench_file.empty() ? std::string("built in") : output::one_line(bench_file)) +
          "; rotor 2 at " + ratio + " of rotor 1's thrust)");
  m.model = sim::to_fuzzy_model(r.model);
  return m;
}

std::string tuned_bench_file(const std::string& profile) {
  const TuningRecord tuning = read_tuning_record(profile);
  if (!tuning.tuned || tuning.tuned_on("")) return "";
  std::error_code ec;
  if (fs::is_regular_file(tuning.bench, ec)) return tuning.bench;
  for (fs::path dir = fs::absolute(profile, ec).parent_path(); !dir.empty();
       dir = dir.parent_path()) {
    const fs::path candidate = dir / tuning.bench;
    if (fs::is_regular_file(candidate, ec)) return candidate.lexically_normal().string();
    if (dir == dir.parent_path()) break;
  }
  bicopter::DiagnosticList d;
  d.add({profile, tuning.bench_line, 1},
        "the profile was tuned on the bench " + output::one_line(tuning.bench) +
            ", which is neither in the working directory nor above the profile; name it "
            "with --bench");
  d.throw_if_any();
  return "";
}

void fly(LoadedController& c, const BenchModel& m, const std::string& out_dir) {
  const std::string path = (fs::path(out_dir) / m.file).string();
  for (std::size_t i = 0; i < c.scenarios.size(); ++i) {
    c.scenarios[i].model = m.model;
    c.scenarios[i].model_file = path;
    c.controllers[i] = sim::make_controller(c.scenarios[i]);
  }
}

nlohmann::json bench_model_json(const LoadedController& c, const std::optional<BenchModel>& m) {
  const std::string file = c.scenarios.empty() ? "" : c.scenarios.front().model_file;
  if (!m)
    return {{"file", file.empty() ? nlohmann::json() : nlohmann::json(file)},
            {"designed_for_bench", false}};
  return {{"file", m->file},
          {"designed_for_bench", true},
          {"design_file", m->design_file},
          {"bench", m->bench},
          {"thrust_ratio", m->thrust_ratio}};
}

}  // namespace bicopter
