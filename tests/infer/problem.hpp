// problem.hpp — the inference problem on the repository's own inputs (targets, design,
// scenarios), for the infer tests.
#ifndef TESTS_INFER_PROBLEM_HPP
#define TESTS_INFER_PROBLEM_HPP

#include <string>

#include "infer/infer.hpp"

inline infer::Options repository_options() {
  const std::string root = BICOPTER_SOURCE_DIR;
  infer::Options o;
  o.targets = root + "/data/paper_results.toml";
  o.design = root + "/models/paper_e_only.design.toml";
  o.scenarios = root + "/scenarios";
  o.threads = 2;
  return o;
}

#endif  // TESTS_INFER_PROBLEM_HPP
