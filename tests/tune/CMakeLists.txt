# tuner tests: improvement from a stated start, determinism, spec errors, dropped
# constraints; the CLI and the shipped profiles.
add_executable(tune_unit_tests test_tuner.cpp test_spec_errors.cpp test_golden_cost.cpp
                               test_drop_constraint.cpp)
target_link_libraries(tune_unit_tests PRIVATE bicopter::tune project_warnings GTest::gtest_main)
target_compile_definitions(tune_unit_tests PRIVATE
  TUNE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data" BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bicopter_unit_tests(tune_unit_tests TEST_PREFIX "tune.")

# The shipped profiles' costs: 12 full evaluations, kept out of the sanitizer stage's unit tests.
add_executable(tune_integration_tests test_cli.cpp test_shipped_profiles.cpp)
target_link_libraries(tune_integration_tests PRIVATE bicopter::tune project_warnings
  GTest::gtest_main)
target_compile_definitions(tune_integration_tests PRIVATE
  TUNE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data" BICOPTER_EXE="$<TARGET_FILE:bicopter>"
  BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tune_integration_tests bicopter)
target_include_directories(tune_integration_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
gtest_discover_tests(tune_integration_tests TEST_PREFIX "tune." PROPERTIES LABELS integration)
