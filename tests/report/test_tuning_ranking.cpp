// rank_tunings ranks by the cost their tuning reached only the profiles tuned on the bench
// compared on with the cost most of them share, and says why each other tuned profile is not
// ranked; on a tie the first profile's cost is the shared one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "bicopter/report/tuning_ranking.hpp"

namespace {

const std::string kRoot = BICOPTER_SOURCE_DIR;
const std::string kPaperRig = kRoot + "/benches/paper_rig.toml";
const std::string kAnotherCost =
    "another cost: its signal, scenarios or weights and constraints differ from the ranked "
    "profiles'";

struct Want {
  std::size_t rank;
  const char* not_ranked;
};

TEST(TuningRanking, RanksOnlyTheProfilesTunedOnTheBenchWithTheSharedCost) {
  // paper_rig's PID as if its command had kept every constraint of its spec.
  const char* const kKeptAll = "pid tuned with every constraint";
  const std::filesystem::path kept_all =
      std::filesystem::temp_directory_path() / "tuning_ranking_test_pid.toml";
  {
    std::ifstream in(kRoot + "/controllers/paper_rig/pid.toml");
    std::stringstream text;
    text << in.rdbuf();
    std::ofstream(kept_all) << std::regex_replace(text.str(),
                                                  std::regex(" --drop-constraint [^ ]+"), "");
  }
  const struct {
    const char* name;
    std::vector<std::string> profiles;  ///< under ROOT/controllers/, or kKeptAll
    std::string bench;
    std::vector<Want> want;
  } cases[] = {
      {"reference, by cost; a hand-designed profile and another bench's tuning unranked",
       {"pid.toml", "paper_tsk.toml", "lqr.toml", "paper_rig/lqr.toml"},
       "",
       {{2, ""}, {0, ""}, {1, ""}, {0, "another bench"}}},
      {"paper_rig: the improved TSK's own cost is outvoted",
       {"paper_rig/improved_tsk.toml", "paper_rig/pid.toml", "paper_rig/lqr.toml"},
       kPaperRig,
       {{0, kAnotherCost.c_str()}, {2, ""}, {1, ""}}},
      {"paper_rig, a tie: the first profile's cost is the shared one",
       {"paper_rig/improved_tsk.toml", "paper_rig/pid.toml"},
       kPaperRig,
       {{1, ""}, {0, kAnotherCost.c_str()}}},
      {"paper_rig, the same tie the other way round",
       {"paper_rig/pid.toml", "paper_rig/improved_tsk.toml"},
       kPaperRig,
       {{1, ""}, {0, kAnotherCost.c_str()}}},
      {"the same spec with all its constraints is another cost than with two dropped",
       {"paper_rig/pid.toml", "paper_rig/lqr.toml", kKeptAll},
       kPaperRig,
       {{2, ""}, {1, ""}, {0, "another cost: its constraints differ from the ranked profiles'"}}},
  };
  for (const auto& c : cases) {
    std::vector<std::string> profiles;
    for (const std::string& p : c.profiles)
      profiles.push_back(p == kKeptAll ? kept_all.string() : kRoot + "/controllers/" + p);
    const std::vector<bicopter::TuningRank> got = bicopter::rank_tunings(profiles, c.bench, kRoot);
    ASSERT_EQ(got.size(), c.want.size()) << c.name;
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].rank, c.want[i].rank) << c.name << ": " << c.profiles[i];
      EXPECT_EQ(got[i].not_ranked, c.want[i].not_ranked) << c.name << ": " << c.profiles[i];
    }
  }
  std::filesystem::remove(kept_all);
}

}  // namespace
