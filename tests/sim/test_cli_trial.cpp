// `bicopter run --trial N`: trial N of a Monte Carlo batch flown alone, its drawn rig as the
// run's bench (recorded in the manifest); a controller not designed from the bench flies it
// exactly as in the batch. An index outside the batch is bad input: exit 2, nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_bicopter.hpp"
#include "test_dir.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kRoot = std::string(BICOPTER_SOURCE_DIR) + "/";

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(std::ifstream(p)); }

// trials.csv's row `trial` as column → value.
std::vector<std::pair<std::string, double>> csv_row(const fs::path& p, int trial) {
  std::ifstream in(p);
  std::string header, line, cell;
  std::getline(in, header);
  for (int i = 0; i <= trial; ++i) std::getline(in, line);
  std::vector<std::pair<std::string, double>> row;
  std::istringstream names(header), values(line);
  while (std::getline(names, cell, ',')) {
    std::string v;
    std::getline(values, v, ',');
    row.emplace_back(cell, std::stod(v));
  }
  return row;
}

double column(const std::vector<std::pair<std::string, double>>& row, const std::string& name) {
  for (const auto& [k, v] : row)
    if (k == name) return v;
  ADD_FAILURE() << "no column " << name;
  return 0.0;
}

class CliTrial : public TestDir {
 protected:
  std::string run_mc(const std::string& extra, const std::string& out) {
    return "run " + kRoot + "scenarios/mc_track_10.toml --controller " + kRoot +
           "controllers/pid.toml --set montecarlo.trials=3 --no-plots --quiet --out " +
           (dir_ / out).string() + extra;
  }
};

TEST_F(CliTrial, FliesTheBatchsTrialAloneOnItsDrawnRig) {
  ASSERT_EQ(run(run_mc("", "batch")).code, 0);
  ASSERT_EQ(run(run_mc(" --trial 2", "trial")).code, 0);
  const auto row = csv_row(dir_ / "batch" / "trials.csv", 2);
  const nlohmann::json metrics = read_json(dir_ / "trial" / "metrics.json");
  const nlohmann::json manifest = read_json(dir_ / "trial" / "manifest.json");
  // trials.csv keeps 9 significant digits.
  const double rmse = column(row, "rmse_deg");
  EXPECT_NEAR(metrics["rmse_deg"].get<double>(), rmse, 1e-8 * rmse);
  const double inertia = column(row, "inertia_kg_m2");
  EXPECT_NEAR(manifest["config"]["plant"]["inertia_kg_m2"].get<double>(), inertia, 1e-8 * inertia);
  EXPECT_EQ(manifest["trials"], 0);
  EXPECT_NE(manifest["config"]["plant"]["inertia_kg_m2"].get<double>(), 0.015);
}

TEST_F(CliTrial, AnIndexOutsideTheBatchExitsTwoAndWritesNothing) {
  const Result r = run(run_mc(" --trial 3", "x"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("mc_track_10.toml:1:1: error: --trial 3: the scenario's batch has 3 "
                          "trials"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

}  // namespace
