// benches/paper_rig.toml: written by `bicopter infer`, it loads as a bench and every inferred
// value lies inside its prior.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "infer/infer.hpp"
#include "infer/unknowns.hpp"
#include "sim/bench_file.hpp"

namespace {

const std::string kFile = std::string(BICOPTER_SOURCE_DIR) + "/benches/paper_rig.toml";

TEST(PaperRig, LoadsWithEveryInferredValueInsideItsPrior) {
  sim::SimConfig c;
  const sim::BenchInfo info = sim::load_bench(kFile, c);
  EXPECT_EQ(info.name, "paper_rig");
  const sim::SimConfig reference;
  int moved = 0;
  for (const infer::Unknown& u : infer::unknowns(reference)) {
    EXPECT_GE(u.value(c), u.prior.lower) << u.prior.name;
    EXPECT_LE(u.value(c), u.prior.upper) << u.prior.name;
    moved += u.value(c) != u.value(reference) ? 1 : 0;
  }
  EXPECT_GT(moved, 0);  // an inferred bench, not the reference written out
}

TEST(PaperRig, SaysWhichCommandWroteIt) {
  std::stringstream in;
  in << std::ifstream(kFile).rdbuf();
  const std::string text = in.str();
  EXPECT_NE(text.find("# command:  bicopter infer "), std::string::npos);
  EXPECT_NE(text.find("# inferred: "), std::string::npos);
  // Made with today's default design, so the header's command reproduces it.
  EXPECT_NE(text.find(" --design " + infer::Options{}.design + " "), std::string::npos);
}

}  // namespace
