// scratch_dir.hpp — a fresh directory per test, removed afterwards.
#ifndef TESTS_OUTPUT_SCRATCH_DIR_HPP
#define TESTS_OUTPUT_SCRATCH_DIR_HPP

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

class ScratchDir : public ::testing::Test {
 public:
  static void put(const std::string& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
  }
  static std::string read(const std::string& p) {
    std::ostringstream s;
    s << std::ifstream(p, std::ios::binary).rdbuf();
    return s.str();
  }
  // Everything under `root` (types, contents, link targets), to prove nothing changed.
  static std::string snapshot(const std::filesystem::path& root) {
    namespace fs = std::filesystem;
    std::vector<std::string> lines;
    for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
         ++it) {
      const fs::file_status st = it->symlink_status();
      std::string line = it->path().string() + " " + std::to_string(static_cast<int>(st.type()));
      if (fs::is_regular_file(st)) line += " " + read(it->path().string());
      if (fs::is_symlink(st)) line += " -> " + fs::read_symlink(it->path()).string();
      lines.push_back(line);
    }
    std::sort(lines.begin(), lines.end());
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
  }

 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // The process id keeps two checkouts' test runs on one machine out of each other's way.
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("bicopter_output_") + info->test_suite_name() + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // Every entry of the scratch directory (names only), sorted.
  std::vector<std::string> entries(const std::string& sub = "") const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(dir_ / sub))
      out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  std::filesystem::path dir_;
};

#endif  // TESTS_OUTPUT_SCRATCH_DIR_HPP
