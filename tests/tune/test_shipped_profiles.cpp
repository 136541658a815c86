// Every shipped tuned profile, flown again by the command its header records (spec, bench,
// dropped constraints), costs what its header records, to 1e-12: the profiles in controllers/
// (reference bench) and controllers/paper_rig/ (benches/paper_rig.toml) are what their commands
// give today. When a change to the simulator moves these costs, re-run the header's command.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tune/evaluate.hpp"
#include "tune/spec.hpp"

namespace {

const std::string kRoot = std::string(BICOPTER_SOURCE_DIR) + "/";

// The value after `label` in the profile's header ("" when the header has no such line).
std::string header_field(const std::string& profile, const std::string& label) {
  std::ifstream in(profile);
  std::string line;
  while (std::getline(in, line) && line.rfind('#', 0) == 0) {
    if (line.rfind(label, 0) == 0) return line.substr(line.find_first_not_of(' ', label.size()));
  }
  return "";
}

// `bicopter tune SPEC [--bench B] [--drop-constraint M@S]... --out P`, as the header records it.
struct Command {
  std::string spec, bench;
  std::vector<std::string> dropped;
};

Command parse_command(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  Command c;
  for (std::size_t i = 2; i < words.size(); ++i) {
    const bool has_value = i + 1 < words.size();
    if (words[i] == "--bench" && has_value) {
      c.bench = words[++i];
    } else if (words[i] == "--drop-constraint" && has_value) {
      c.dropped.push_back(words[++i]);
    } else if (words[i].rfind("--", 0) == 0) {
      ++i;  // --out, --start: not needed to evaluate the written profile
    } else if (i == 2) {
      c.spec = words[i];
    }
  }
  return c;
}

class ShippedProfile : public testing::TestWithParam<const char*> {};

TEST_P(ShippedProfile, CostsWhatItsHeaderRecordsOnItsBench) {
  const std::string profile = kRoot + GetParam();
  const std::string command = header_field(profile, "# command:");
  ASSERT_EQ(command.rfind("bicopter tune ", 0), 0u) << profile;
  const Command c = parse_command(command);
  EXPECT_EQ(header_field(profile, "# bench:"), c.bench.empty() ? "reference (built in)" : c.bench);
  const std::string cost = header_field(profile, "# cost:");
  ASSERT_NE(cost.find("->"), std::string::npos) << profile;
  const double recorded = std::strtod(cost.c_str() + cost.find("->") + 2, nullptr);

  tune::Spec spec =
      tune::load_spec(kRoot + c.spec, "", c.bench.empty() ? std::string() : kRoot + c.bench);
  for (const std::string& d : c.dropped)
    tune::drop_constraint(spec, d.substr(0, d.find('@')), d.substr(d.find('@') + 1),
                          {"--drop-constraint", 1, 1});
  // To 1e-12: the reference-bench profiles, written at an earlier revision, differ from
  // today's evaluation in the last bits (1e-15 relative, the order of the cost's sums).
  EXPECT_NEAR(tune::Evaluator(spec, 2).evaluate_profile(profile).cost, recorded, 1e-12 * recorded)
      << "re-run: " << command;
}

INSTANTIATE_TEST_SUITE_P(
    Profiles, ShippedProfile,
    testing::Values("controllers/pid.toml", "controllers/lqr.toml",
                    "controllers/state_feedback.toml", "controllers/mamdani.toml",
                    "controllers/tsk_tuned.toml", "controllers/tsk2_tuned.toml",
                    "controllers/pdc_tsk.toml", "controllers/paper_rig/pid.toml",
                    "controllers/paper_rig/lqr.toml", "controllers/paper_rig/state_feedback.toml",
                    "controllers/paper_rig/mamdani.toml", "controllers/paper_rig/tsk_tuned.toml",
                    "controllers/paper_rig/tsk2_tuned.toml", "controllers/paper_rig/pdc_tsk.toml",
                    "controllers/paper_rig/improved_tsk.toml"),
    [](const testing::TestParamInfo<const char*>& i) {
      std::string name = i.param;
      for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return name;
    });

}  // namespace
