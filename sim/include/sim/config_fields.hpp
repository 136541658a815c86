// sim/config_fields.hpp — the scenario keys: every scalar key of a config bound to its member
// (sim/fields.hpp), and which of them belong to the bench. The one table behind scenario and
// bench files, --set and the resolved config.
#ifndef SIM_CONFIG_FIELDS_HPP
#define SIM_CONFIG_FIELDS_HPP

#include <string>
#include <vector>

#include "sim/config.hpp"
#include "sim/fields.hpp"

namespace sim {

/// The scalar keys of a config, bound to its members.
Fields config_fields(SimConfig& c);
/// For a key an earlier version read: what replaced it (empty for any other key).
std::string retired_key_hint(const std::string& key);
/// The bench's tables ("plant", "rotor1", …, "estimator"): the rig, not the experiment.
const std::vector<std::string>& bench_tables();
/// Whether `key` ("imu.accel_offset_deg", or a table name) is in one of the bench's tables.
bool is_bench_key(const std::string& key);

}  // namespace sim

#endif  // SIM_CONFIG_FIELDS_HPP
