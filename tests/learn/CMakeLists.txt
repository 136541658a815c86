# bicopter learn: the hybrid learner recovers known TSKs, generalises, stops early; the command.
add_executable(learn_unit_tests test_recovery.cpp)
target_link_libraries(learn_unit_tests PRIVATE bicopter::learn project_warnings GTest::gtest_main)
gtest_discover_tests(learn_unit_tests TEST_PREFIX "learn." PROPERTIES LABELS unit)

add_executable(learn_integration_tests test_learn_cli.cpp)
target_link_libraries(learn_integration_tests PRIVATE bicopter_telemetry_csv project_warnings
  GTest::gtest_main)
target_include_directories(learn_integration_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
  ${PROJECT_SOURCE_DIR}/tests/output)
target_compile_definitions(learn_integration_tests PRIVATE
  LEARN_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data" BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BICOPTER_EXE="$<TARGET_FILE:bicopter>")
add_dependencies(learn_integration_tests bicopter)
gtest_discover_tests(learn_integration_tests TEST_PREFIX "learn." PROPERTIES LABELS integration)
