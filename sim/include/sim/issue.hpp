// sim/issue.hpp — what parameter validation returns: which key is wrong and why.
//
// Validation never throws; it lists every problem it finds. The key is the scenario key path
// ("plant.inertia_kg_m2"), so the loader can point at the line and column where it was set.
#ifndef SIM_ISSUE_HPP
#define SIM_ISSUE_HPP

#include <string>
#include <vector>

namespace sim {

struct Issue {
  std::string key;      ///< scenario key path, e.g. "rotor1.tau_up_s"
  std::string message;  ///< e.g. "must be in [0.03, 0.17] s, got 0.5"
};

using Issues = std::vector<Issue>;

/// Appends an issue when value is outside [lo, hi] (or not finite).
void check_range(Issues& issues, const std::string& key, double value, double lo, double hi,
                 const char* unit);

}  // namespace sim

#endif  // SIM_ISSUE_HPP
