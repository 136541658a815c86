// damped_bench.hpp — a second bench for tests of `--bench`: benches/reference.toml with five
// times its bearing damping, named "damped".
#ifndef TESTS_SUPPORT_DAMPED_BENCH_HPP
#define TESTS_SUPPORT_DAMPED_BENCH_HPP

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

/// Writes the bench as `dir`/damped.toml and returns its path.
inline std::string write_damped_bench(const std::filesystem::path& dir) {
  std::ifstream in(std::string(BICOPTER_SOURCE_DIR) + "/benches/reference.toml");
  std::stringstream read;
  read << in.rdbuf();
  std::string text = read.str();
  const std::string from = "bearing_damping_n_m_s_per_rad = 0.006 ";
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos)
    text.replace(at, from.size(), "bearing_damping_n_m_s_per_rad = 0.03  ");
  const std::string name = "name = \"reference\"";
  text.replace(text.find(name), name.size(), "name = \"damped\"");
  const std::string file = (dir / "damped.toml").string();
  std::ofstream(file) << text;
  return file;
}

#endif  // TESTS_SUPPORT_DAMPED_BENCH_HPP
