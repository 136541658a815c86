#include "infer/paper_controller.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "bicopter/diagnostic.hpp"
#include "design/bench_design.hpp"
#include "sim/fields.hpp"

namespace infer {

design::Design paper_form(design::Design d) {
  for (int j = 0; j < 2; ++j) {
    const std::string rotor = "rotor" + std::to_string(j + 1);
    for (const auto& [key, value] :
         {std::pair{"rate_pct_per_deg_s", d.rotor[j].rate_pct_per_deg_s},
          {"integral_pct_per_deg_s", d.rotor[j].integral_pct_per_deg_s}}) {
      if (value == 0.0) continue;
      const std::string name = rotor + "." + key;
      const auto at = d.places.find(name);
      throw bicopter::InputError(
          {{at != d.places.end() ? at->second : bicopter::SourcePlace{d.file, 1, 1},
            name + " is " + sim::exact_number(value) +
                ": infer designs the paper's e-only controller, which has no rate or integral "
                "term; give a design without them (models/paper_e_only.design.toml)"}});
    }
  }
  return d;
}

std::unique_ptr<sim::TskController> controller_for(const design::Design& paper,
                                                   const sim::SimConfig& bench) {
  const design::DesignResult r = design::design_for_bench(paper, bench);
  sim::Issues issues;
  std::unique_ptr<sim::TskController> c = sim::TskController::create(r.model, issues);
  if (c == nullptr)
    throw std::runtime_error(
        "the designed model is refused: " +
        (issues.empty() ? std::string("?") : issues.front().key + ": " + issues.front().message));
  return c;
}

}  // namespace infer
