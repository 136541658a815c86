#include "design/profile_model.hpp"

#include <filesystem>
#include <system_error>

#include "bicopter/diagnostic.hpp"
#include "design/bench_design.hpp"
#include "sim/bench_file.hpp"
#include "sim/toml_file.hpp"
#include "sim/tsk_controller.hpp"

namespace design {

namespace fs = std::filesystem;

std::string design_file_of(const std::string& model_file) {
  const fs::path m(model_file);
  if (m.extension() != ".toml") return "";
  const fs::path d = m.parent_path() / (m.stem().string() + ".design.toml");
  std::error_code ec;
  return fs::is_regular_file(d, ec) ? d.lexically_normal().string() : "";
}

std::optional<BenchDesign> design_for_bench(const sim::Scenario& s, const std::string& bench_file) {
  const sim::ControllerKind kind = s.config.controller.kind;
  if (kind != sim::ControllerKind::Tsk && kind != sim::ControllerKind::AdaptiveTsk)
    return std::nullopt;
  const std::string file = design_file_of(s.model_file);
  if (file.empty()) return std::nullopt;
  BenchDesign b;
  b.design_file = file;
  b.design = load_design(file);
  if (b.design.two_input()) return std::nullopt;

  sim::SimConfig bench;
  if (!bench_file.empty()) sim::load_bench(bench_file, bench);
  b.thrust_ratio = thrust_ratio(bench);
  b.result = design_for_bench(b.design, bench);
  sim::Issues issues;
  if (sim::TskController::create(b.result.model, issues) == nullptr || !issues.empty()) {
    bicopter::DiagnosticList diags;
    sim::report_issues(diags, issues, b.design.places, file);
    diags.throw_if_any();
  }
  return b;
}

}  // namespace design
