// sim/bench_file.hpp — benches as files: the rig a scenario runs on (benches/reference.toml).
//
// A bench file sets only the bench's tables (bench_tables(): [plant], [rotor1], [rotor2], [esc],
// [command_mapping], [imu], [estimator], [calibration]) with the scenario files' own keys, plus a
// [bench] table with `name` and `description`. The layers of a run, each over the one before:
//   built-in defaults < bench file < scenario file < controller profiles < --set,
// so one bench changes the rig under every scenario, and a scenario may still vary the rig as
// part of its experiment. A key outside those tables, an unknown key, a wrong type and an
// out-of-range value are errors at their file:line:col, all of them at once.
#ifndef SIM_BENCH_FILE_HPP
#define SIM_BENCH_FILE_HPP

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "sim/config.hpp"
#include "sim/key_places.hpp"

namespace sim {

/// Which bench a run used, for manifest.json. The default is the built-in reference bench.
struct BenchInfo {
  std::string name = "reference";
  std::string description = "the built-in defaults, the same as benches/reference.toml";
  std::string file;          ///< as given; "" for the built-in defaults
  std::string resolved;      ///< the file's absolute, normalised path
  std::string content_hash;  ///< "fnv1a64:" and 16 hex digits of the file's bytes
};

/// Applies the bench file at `path` over `config` (keys the file does not set keep their
/// values), then checks the bench keys' ranges. `places`, when given, gets where each key was
/// set. Throws bicopter::InputError with every error of the file.
BenchInfo load_bench(const std::string& path, SimConfig& config, KeyPlaces* places = nullptr);
/// Same from TOML text; `name` stands in for the file in diagnostics.
BenchInfo load_bench_text(const std::string& text, const std::string& name, SimConfig& config,
                          KeyPlaces* places = nullptr);

/// What a written bench file says besides the values.
struct BenchText {
  std::string name;
  std::string description;
  std::vector<std::string> header;             ///< comment lines at the top (provenance)
  std::map<std::string, std::string> sources;  ///< key ("plant.inertia_kg_m2") → its source
};

/// Writes every bench key of `config` as a bench file: values as the shortest decimals that
/// read back exactly (in the file's units), each key's source beside it when `text` has one.
/// load_bench reads it back to the same key values.
void write_bench(const SimConfig& config, const BenchText& text, std::ostream& out);

/// {"name", "description", "file", "resolved", "content_hash"} (null where there is no file).
nlohmann::json bench_json(const BenchInfo& bench);

}  // namespace sim

#endif  // SIM_BENCH_FILE_HPP
