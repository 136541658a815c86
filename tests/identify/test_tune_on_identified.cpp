// A controller tuned on an identified bench, scored on the true bench against one tuned there
// (tune_on_identified.hpp). The rig is seed 2100's first draw: a draw's own seed is its batch
// seed plus its index, and the round trip's are 2026–2045, so no identification test has seen
// it. The full checks run the tuning specs' own search
// (target identify_tune_check_full); the target is a cost within 10 % of the true bench's tuning.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tune_on_identified.hpp"

namespace {

constexpr std::uint64_t kUnseenSeed = 2100;
constexpr double kCostRatioTarget = 1.10;

// The rule the paper_rig tunings follow (docs/tuning.md, "Tuned on paper_rig"): where the
// forced-rotor override throws the controllers into the stop, its two bounds (deviation, stop
// contact) are a property of the bench, not of a controller, and are not checked; the same for
// both specs, on the true and the identified bench. On this rig both start controllers reach
// 45.3° there on either bench, and with the bounds kept every tuning ends in the stop too
// (45.02–45.48°) but one, the TSK tuned on the true bench (32.9°, 3.0° off in steady state;
// docs/identify.md). What stays checked: no stop contact in the tracking cases and the batch,
// and the steady-state bound in every case, the forced-rotor one too.
const std::vector<std::string> kDropped = {"max_abs_error_deg@robust_rotor2_high",
                                           "stop_contact_s@robust_rotor2_high"};

// The figures, and the attribution's last row (every identified quantity put into the true
// bench) reproduces the identified bench: nothing else differs between the two. The rule's
// premise, as far as the tuning cannot move it: the start touches the stop in the forced-rotor
// case on either bench.
void check_outcome(const tune_on_identified::Outcome& o) {
  ASSERT_FALSE(o.attribution.empty());
  for (const tune::Evaluation* e : {&o.on_true.initial, &o.on_identified.initial})
    EXPECT_GT(tune_on_identified::worst(*e, kDropped.back()), 0.0);
  EXPECT_EQ(o.attribution.back().identified_tuned.cost, o.on_identified.final.cost);
  EXPECT_LT(o.ratio(), kCostRatioTarget);
}

tune_on_identified::Check full(const char* spec) {
  tune_on_identified::Check c;
  c.spec = std::string(BICOPTER_SOURCE_DIR) + "/tuning/" + spec;
  c.rig_seed = kUnseenSeed;
  c.log_s = 60.0;  // as the full round trip
  c.dropped = kDropped;
  return c;
}

TEST(TuneOnIdentified, DISABLED_PidWithinTenPercent) {
  const auto o = tune_on_identified::run(full("pid.toml"), ::testing::TempDir());
  check_outcome(o);
}

TEST(TuneOnIdentified, DISABLED_TskWithinTenPercent) {
  const auto o = tune_on_identified::run(full("tsk.toml"), ::testing::TempDir());
  check_outcome(o);
}

}  // namespace
