// sim/key_places.hpp — where each key of a run was set (a file's line and column, or a --set
// argument), so that a check made after loading can point at the key.
#ifndef SIM_KEY_PLACES_HPP
#define SIM_KEY_PLACES_HPP

#include <map>
#include <string>

#include "bicopter/diagnostic.hpp"

namespace sim {

/// Where each key path ("controller.pid.kp_us_per_deg", "model.rate_filter_s") was set.
using KeyPlaces = std::map<std::string, bicopter::SourcePlace>;

}  // namespace sim

#endif  // SIM_KEY_PLACES_HPP
