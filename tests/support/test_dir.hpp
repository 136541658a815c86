// test_dir.hpp — a fixture giving each test a fresh directory of its own, named after the test
// and removed after it.
#ifndef TESTS_SUPPORT_TEST_DIR_HPP
#define TESTS_SUPPORT_TEST_DIR_HPP

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

class TestDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("bicopter_" + std::string(t->test_suite_name()) + "_" + t->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

#endif  // TESTS_SUPPORT_TEST_DIR_HPP
