// sim/linear_factory.hpp — the first half of every linear controller's factory (LQR, pole
// placement, the TSK of state-feedback laws): check the keys and the command mapping, then
// design, and stop at the first stage that reports an issue.
#ifndef SIM_LINEAR_FACTORY_HPP
#define SIM_LINEAR_FACTORY_HPP

#include <cstddef>

#include "sim/issue.hpp"
#include "sim/pid_controller.hpp"

namespace sim {

/// d = design() when p and w validate; false when either or the design added issues.
template <class Params, class Design, class Designer>
bool validate_and_design(const Params& p, const CommandMapping& w, Issues& issues,
                         Designer&& design, Design& d) {
  const std::size_t before = issues.size();
  validate(p, issues);
  validate(w, issues);
  if (issues.size() != before) return false;
  d = design();
  return issues.size() == before;
}

}  // namespace sim

#endif  // SIM_LINEAR_FACTORY_HPP
