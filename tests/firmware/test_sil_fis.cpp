// A FIS file written by Octave's fuzzy-logic-toolkit flies in the firmware: the build runs
// Octave's writefis (data/write_octave_tsk.m) and `bicopter fis codegen --form firmware` into
// octave_tsk_model.hpp; the SIL trial of that header is compared with the simulator flying the
// same .fis file unconverted (what `bicopter run` with controller.model = "x.fis" does).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "octave_tsk_model.hpp"
#include "sil/trial.hpp"
#include "sim/fuzzy_model.hpp"
#include "sim/scenario.hpp"

namespace fw::sil {
namespace {

// The SIL tolerances of test_sil.cpp (float firmware against the double simulator, measured
// differences in docs/firmware.md), on the paper's step case with its 30 s settle phase.
constexpr double kRmseTolDeg = 0.01;
constexpr double kIaeTolDegS = 0.06;
constexpr double kMaxTolDeg = 0.05;

TEST(SilFis, OctaveWrittenFisFliesInTheFirmwareAsInTheSimulator) {
  const ::sim::SimConfig c =
      ::sim::load_scenario(std::string(BICOPTER_SCENARIOS_DIR) + "/step_10.toml",
                           {"loop.settle_s=30"})
          .config;
  const SilTrial sil = run_sil_trial(c, kOctaveTskModel);
  for (const std::string& p : sil.problems) ADD_FAILURE() << p;

  ::sim::Issues issues;
  auto controller =
      ::sim::TskController::create(::sim::load_fuzzy_model(BICOPTER_OCTAVE_FIS), issues);
  ASSERT_NE(controller, nullptr) << (issues.empty() ? "" : issues.front().message);
  const ::sim::TrialResult pure = ::sim::run_trial(firmware_matched(c), *controller);
  ASSERT_EQ(sil.records.size(), pure.trace.size());
  EXPECT_TRUE(std::isfinite(sil.truth.rmse_deg));
  EXPECT_NEAR(sil.truth.rmse_deg, pure.truth.rmse_deg, kRmseTolDeg);
  EXPECT_NEAR(sil.truth.iae_deg_s, pure.truth.iae_deg_s, kIaeTolDegS);
  EXPECT_NEAR(sil.truth.max_abs_error_deg, pure.truth.max_abs_error_deg, kMaxTolDeg);
  std::printf("  octave_tsk step_10: RMSE %.4f/%.4f  IAE %.4f/%.4f  max|e| %.4f/%.4f (SIL/sim)\n",
              sil.truth.rmse_deg, pure.truth.rmse_deg, sil.truth.iae_deg_s, pure.truth.iae_deg_s,
              sil.truth.max_abs_error_deg, pure.truth.max_abs_error_deg);
}

}  // namespace
}  // namespace fw::sil
