// A controller tuned on an identified bench, scored on the true bench against one tuned there
// (tune_on_identified.hpp). The rig is seed 2100's first draw: a draw's own seed is its batch
// seed plus its index, and the round trip's are 2026–2045, so no identification test has seen
// it. The full checks run the tuning specs' own search
// (target identify_tune_check_full); the target is a cost within 10 % of the true bench's tuning.
#include <gtest/gtest.h>

#include <string>

#include "tune_on_identified.hpp"

namespace {

constexpr std::uint64_t kUnseenSeed = 2100;
constexpr double kCostRatioTarget = 1.10;

// The figures, and the attribution's last row (every identified quantity put into the true
// bench) reproduces the identified bench: nothing else differs between the two.
void check_outcome(const tune_on_identified::Outcome& o) {
  ASSERT_FALSE(o.attribution.empty());
  EXPECT_EQ(o.attribution.back().identified_tuned.cost, o.on_identified.final.cost);
  EXPECT_LT(o.ratio(), kCostRatioTarget);
}

tune_on_identified::Check full(const char* spec) {
  tune_on_identified::Check c;
  c.spec = std::string(BICOPTER_SOURCE_DIR) + "/tuning/" + spec;
  c.rig_seed = kUnseenSeed;
  c.log_s = 60.0;  // as the full round trip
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
