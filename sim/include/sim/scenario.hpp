// sim/scenario.hpp — scenarios as TOML files, --set overrides, and the resolved config.
//
// A scenario file sets any subset of the keys listed by config_fields() (tables [plant],
// [rotor1], [rotor2], [esc], [command_mapping], [imu], [estimator], [loop], [trajectory],
// [controller], [controller.pid], [metrics], [montecarlo]) plus arrays of tables for the moves
// ([[trajectory.move]]) and the disturbances ([[disturbance.forced_rotors]],
// [[disturbance.torque_impulse]], [[disturbance.payload_step]], [[disturbance.sensor_dropout]]).
// Unknown keys, wrong types, out-of-range values and malformed TOML raise InputError with the
// file, line and column of the offending value. A scenario runs on a bench (sim/bench_file.hpp):
// the built-in reference bench, or a bench file applied under the scenario.
#ifndef SIM_SCENARIO_HPP
#define SIM_SCENARIO_HPP

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "sim/bench_file.hpp"
#include "sim/config.hpp"
#include "sim/controller.hpp"
#include "sim/key_places.hpp"
#include "sim/tsk_controller.hpp"

namespace sim {

struct Scenario {
  SimConfig config;
  std::string file;        ///< the scenario file as given
  std::string model_file;  ///< resolved TSK model path ("" for other controllers)
  /// Loaded when the controller is TSK: a TOML, FLL or FIS model (sim/fuzzy_model.hpp).
  bicopter::interop::Model model;
  BenchInfo bench;         ///< the bench it runs on
  KeyPlaces places;        ///< where each key was set (bench, scenario, profile or --set)
  KeyPlaces model_places;  ///< where each model key was set ("model.rate_filter_s")
};

/// Applies the bench file `bench` ("" = the built-in reference bench), loads the scenario over
/// it, applies controller profiles (TOML files setting only [controller...] tables, e.g.
/// controllers/pid.toml; a relative controller.model is relative to the profile), then
/// overrides ("key=value", value in TOML syntax), validates. Throws InputError.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {},
                       const std::vector<std::string>& profiles = {},
                       const std::string& bench = "");
/// Same from TOML text (tests); `name` stands in for the file name in diagnostics.
Scenario load_scenario_text(const std::string& text, const std::string& name,
                            const std::vector<std::string>& overrides = {},
                            const std::vector<std::string>& profiles = {},
                            const std::string& bench = "");

/// A scenario's files (bench, scenario, controller profiles) read and parsed once, to load the
/// scenario again with other overrides, as the tuner does at every evaluation. load() gives
/// what load_scenario() with the same arguments would; the TSK model the scenario names without
/// overrides is read once too. The constructor throws InputError for a file that cannot be
/// read or parsed; load() for what the overrides or the validation find.
class ScenarioFiles {
 public:
  explicit ScenarioFiles(const std::string& path, const std::vector<std::string>& profiles = {},
                         const std::string& bench = "");
  Scenario load(const std::vector<std::string>& overrides = {}) const;

 private:
  struct Read;
  std::string path_;
  std::shared_ptr<const Read> read_;
};

/// The controller a scenario asks for, configured and validated. Throws InputError, each issue
/// at the place its key was set.
std::unique_ptr<Controller> make_controller(const Scenario& s);

/// The resolved configuration as JSON (every key, edge units), for manifest.json.
nlohmann::json resolved_config(const SimConfig& c);

/// Loads a TSK model file (see models/initial_tsk.toml); `places` gets where each key was set
/// ("model.rate_filter_s", "rule.0.points_deg"). Throws InputError.
TskModel load_tsk_model(const std::string& path, KeyPlaces* places = nullptr);
TskModel load_tsk_model_text(const std::string& text, const std::string& name,
                             KeyPlaces* places = nullptr);
/// Writes a model in the same format (12 significant digits), loadable by load_tsk_model.
void write_tsk_model(const TskModel& m, std::ostream& out);
/// A model file's term from its shape name ("left_shoulder", "triangle", "trapezoid",
/// "right_shoulder") and breakpoints; false and a reason when they are unusable.
bool make_model_term(const std::string& shape, const std::vector<double>& points,
                     tsk::Term<double>& term, std::string& why);

}  // namespace sim

#endif  // SIM_SCENARIO_HPP
