// Bench files: benches/reference.toml is the built-in defaults, write_bench round-trips, the
// layers' precedence, and the shipped scenarios leave the bench alone. (Bad bench files and
// their diagnostics: test_reader_errors.cpp.)
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bicopter/diagnostic.hpp"
#include "sim/bench_file.hpp"
#include "sim/config_fields.hpp"
#include "sim/scenario.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kReference = std::string(BICOPTER_SOURCE_DIR) + "/benches/reference.toml";
const std::string kHeader = "[bench]\nname = \"b\"\ndescription = \"d\"\n";  // 3 lines

// Every bench key's value, in the file's units (the config_fields table's view).
std::vector<std::pair<std::string, nlohmann::json>> bench_values(const sim::SimConfig& config) {
  sim::SimConfig c = config;
  std::vector<std::pair<std::string, nlohmann::json>> out;
  for (const sim::Field& f : sim::config_fields(c))
    if (sim::is_bench_key(f.key)) out.emplace_back(f.key, f.get());
  return out;
}

// A config whose every bench key differs from the default (and is still in range).
sim::SimConfig changed_bench() {
  sim::SimConfig c;
  for (sim::Field& f : sim::config_fields(c)) {
    if (!sim::is_bench_key(f.key)) continue;
    const nlohmann::json v = f.get();
    toml::table t;
    if (v.is_number_float()) {
      // Odd values whose shortest decimal is long: the writer must not round them.
      const double x = v.get<double>();
      t.insert("v", x == 0.0 ? 0.0123456789012345 : x * 1.0987654321098765);
    } else if (v.is_boolean()) {
      t.insert("v", !v.get<bool>());
    } else if (v.is_number_integer()) {
      t.insert("v", v.get<int>() + 1);
    } else if (f.key == "plant.model") {
      t.insert("v", "linear");
    } else if (f.key == "estimator.kind") {
      t.insert("v", "kalman_bias");
    } else {
      ADD_FAILURE() << "no changed value for " << f.key;
      continue;
    }
    EXPECT_EQ(f.set(*t.get("v")), "") << f.key;
  }
  // Ranges and orderings the factor would break.
  c.plant.heave_factor = 0.31;
  c.plant.payload_position_m = 0.0123456789012345;
  c.rotor[0].full_pulse_us = c.rotor[1].full_pulse_us = 2000.0;
  c.mapping.base_us[0] = 1301.3333333333333;
  c.mapping.base_us[1] = 1297.1111111111111;
  c.mapping.authority_us = 41.234567890123456;
  c.imu.gyro_bias_dps = 19.87654321098765;  // within the datasheet's ±20 °/s
  c.imu.gyro_range_dps = 1000.0;            // the MPU6050's settings
  c.imu.accel_range_g = 16.0;
  c.estimator.alpha = 0.9512345678901234;
  return c;
}

TEST(BenchFile, ReferenceFileIsTheBuiltInDefaults) {
  sim::SimConfig loaded = changed_bench();  // so a key the file forgot cannot pass unseen
  sim::KeyPlaces places;
  const sim::BenchInfo info = sim::load_bench(kReference, loaded, &places);
  EXPECT_EQ(info.name, "reference");
  EXPECT_EQ(info.file, kReference);
  EXPECT_EQ(info.content_hash.rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(info.content_hash.size(), 8u + 16u);
  const auto expected = bench_values(sim::SimConfig{});
  const auto got = bench_values(loaded);
  ASSERT_EQ(got.size(), expected.size());
  ASSERT_GT(expected.size(), 40u);  // every bench table, not a few keys
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(got[i].second, expected[i].second) << expected[i].first;
    EXPECT_EQ(places.count(expected[i].first), 1u) << expected[i].first << " not set in the file";
  }
}

TEST(BenchFile, WrittenBenchReadsBackToTheSameValues) {
  const sim::SimConfig original = changed_bench();
  ASSERT_TRUE(sim::validate(original).empty()) << sim::validate(original).front().key;
  std::ostringstream text;
  sim::write_bench(original,
                   {"fitted",
                    "a \"quoted\" description\nover two lines",
                    {"written by a test", "", "second line"},
                    {{"plant.inertia_kg_m2", "fitted to the step"}}},
                   text);
  EXPECT_NE(text.str().find("# written by a test\n#\n# second line\n"), std::string::npos);
  EXPECT_NE(text.str().find("  # fitted to the step\n"), std::string::npos) << text.str();

  sim::SimConfig read;  // defaults: every key must come from the file
  const sim::BenchInfo info = sim::load_bench_text(text.str(), "w.toml", read);
  EXPECT_EQ(info.name, "fitted");
  EXPECT_EQ(info.description, "a \"quoted\" description\nover two lines");
  const auto expected = bench_values(original);
  const auto got = bench_values(read);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(got[i].second, expected[i].second) << expected[i].first;
  std::ostringstream again;
  sim::write_bench(read, {"fitted", info.description, {}, {}}, again);
  std::ostringstream plain;
  sim::write_bench(original, {"fitted", info.description, {}, {}}, plain);
  EXPECT_EQ(again.str(), plain.str());
}

TEST(BenchFile, ReferenceWritesBackAsItsOwnValues) {
  sim::SimConfig c;
  std::ostringstream text;
  sim::write_bench(c, {"reference", "d", {}, {}}, text);
  EXPECT_NE(text.str().find("\n[rotor2]\nthrust_coeff_n_s2 = 1.4534999999999999e-05\n"),
            std::string::npos)
      << text.str();
  EXPECT_NE(text.str().find("\nstop_angle_deg = 45.0\n"), std::string::npos);
  EXPECT_EQ(text.str().find("[loop]"), std::string::npos);
}

// ---- precedence: defaults < bench < scenario < controller profile < --set -----------------

class BenchLayers : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bench_layers_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    write("bench.toml",
          kHeader +
              "[plant]\ninertia_kg_m2 = 0.02\narm_m = 0.3\n"
              "[imu]\naccel_offset_deg = 1.5\n[command_mapping]\nauthority_us = 30\n");
    write("pid.toml", "[controller]\nkind = \"pid\"\n[controller.pid]\nkp_us_per_deg = 7\n");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(BenchLayers, EachLayerOverridesTheOneBelow) {
  write("s.toml", "name = \"s\"\n[plant]\ninertia_kg_m2 = 0.025\n");
  const sim::Scenario s = sim::load_scenario(path("s.toml"), {"imu.accel_offset_deg=0.7"},
                                             {path("pid.toml")}, path("bench.toml"));
  EXPECT_DOUBLE_EQ(s.config.plant.inertia_kg_m2, 0.025);  // scenario over bench
  EXPECT_DOUBLE_EQ(s.config.plant.arm_m, 0.3);            // bench over defaults
  EXPECT_DOUBLE_EQ(s.config.imu.accel_offset_deg, 0.7);   // --set over bench
  EXPECT_DOUBLE_EQ(s.config.mapping.authority_us, 30.0);
  EXPECT_DOUBLE_EQ(s.config.plant.restoring_n_m_per_rad, sim::PlantParams{}.restoring_n_m_per_rad);
  EXPECT_DOUBLE_EQ(s.config.controller.pid.kp_us_per_deg, 7.0);  // profile
  EXPECT_EQ(s.places.at("plant.inertia_kg_m2").file, path("s.toml"));
  EXPECT_EQ(s.places.at("plant.arm_m").file, path("bench.toml"));
  EXPECT_EQ(s.places.at("plant.arm_m").line, 6);
  EXPECT_EQ(s.places.at("imu.accel_offset_deg").file, "--set 1");
  EXPECT_EQ(s.bench.name, "b");
  EXPECT_EQ(s.bench.file, path("bench.toml"));
}

TEST_F(BenchLayers, WithoutABenchFileTheReferenceBenchRuns) {
  write("s.toml", "name = \"s\"\n");
  const sim::Scenario s = sim::load_scenario(path("s.toml"));
  EXPECT_EQ(s.bench.name, "reference");
  EXPECT_EQ(s.bench.file, "");
  EXPECT_EQ(bench_values(s.config), bench_values(sim::SimConfig{}));
  EXPECT_TRUE(sim::bench_json(s.bench)["file"].is_null());
}

TEST(BenchFile, ShippedScenariosSetNoBenchKey) {
  const fs::path dir = fs::path(BICOPTER_SOURCE_DIR) / "scenarios";
  int scenarios = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".toml") continue;
    ++scenarios;
    const sim::Scenario s = sim::load_scenario(e.path().string());
    for (const auto& [key, at] : s.places)
      EXPECT_FALSE(sim::is_bench_key(key)) << e.path() << " sets " << key << " (line " << at.line
                                           << "): a bench key belongs in benches/";
  }
  EXPECT_GT(scenarios, 10);
}

}  // namespace
