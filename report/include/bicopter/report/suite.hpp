// bicopter/report/suite.hpp — the paper's experiments, in report order: the one list `reproduce`
// and `compare` both run (each entry is a scenario file in scenarios/).
#ifndef BICOPTER_REPORT_SUITE_HPP
#define BICOPTER_REPORT_SUITE_HPP

#include <string>
#include <vector>

namespace bicopter {

enum class ExperimentKind { Step, Tracking, Robustness, MonteCarlo };

struct ExperimentSpec {
  std::string id;  ///< scenario name; scenarios/<id>.toml
  ExperimentKind kind;
  std::string title;  ///< what the paper calls it
};

/// Every experiment of the paper (§4): the 10° step, five tracking cases, three robustness
/// runs and the three 50-trial batches.
const std::vector<ExperimentSpec>& paper_suite();

/// The suite restricted to `ids` (all when empty), in suite order. Throws std::invalid_argument
/// naming an unknown id.
std::vector<ExperimentSpec> select_experiments(const std::vector<std::string>& ids);

const char* to_string(ExperimentKind k) noexcept;

}  // namespace bicopter

#endif  // BICOPTER_REPORT_SUITE_HPP
