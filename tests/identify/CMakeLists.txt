# Bench identification: the telemetry reader's errors, the fit on SIL-flown simulated rigs.
# A rig drawn, flown through the SIL firmware, logged and read back (round_trip.hpp).
add_library(identify_round_trip STATIC round_trip.cpp)
target_link_libraries(identify_round_trip PUBLIC bicopter::identify bicopter::fw_sil
  GTest::gtest PRIVATE bicopter_flight_log project_warnings)
add_executable(identify_round_trip_tests test_round_trip.cpp)
target_link_libraries(identify_round_trip_tests PRIVATE identify_round_trip project_warnings
  GTest::gtest_main)
# The short round trip is the suite's longest test (about a minute): COST starts it first, so it
# does not become the tail of a parallel run on a clean build (no timing history yet).
gtest_discover_tests(identify_round_trip_tests TEST_PREFIX "identify." PROPERTIES LABELS integration
  COST 1000)
# The full round trip (20 rigs, 60 s logs), on demand: cmake --build --preset ci --target
# identify_round_trip_full
add_custom_target(identify_round_trip_full
  COMMAND identify_round_trip_tests --gtest_also_run_disabled_tests --gtest_filter=*TwentyRigs*
  DEPENDS identify_round_trip_tests USES_TERMINAL)

# Tuning on an identified bench against tuning on the true one (docs/identify.md).
add_executable(identify_tune_tests test_tune_on_identified.cpp tune_on_identified.cpp)
target_link_libraries(identify_tune_tests PRIVATE identify_round_trip bicopter::tune
  project_warnings GTest::gtest_main)
target_compile_definitions(identify_tune_tests PRIVATE BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(identify_tune_tests TEST_PREFIX "identify." PROPERTIES LABELS integration)
# The full checks (PID and TSK, the specs' own search), on demand: cmake --build --preset ci
# --target identify_tune_check_full
add_custom_target(identify_tune_check_full
  COMMAND identify_tune_tests --gtest_also_run_disabled_tests --gtest_filter=*WithinTenPercent*
  DEPENDS identify_tune_tests USES_TERMINAL)

add_executable(identify_cli_tests test_identify_cli.cpp)
target_link_libraries(identify_cli_tests PRIVATE bicopter_telemetry_csv project_warnings
  GTest::gtest_main)
target_include_directories(identify_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(identify_cli_tests PRIVATE BICOPTER_EXE="$<TARGET_FILE:bicopter>")
add_dependencies(identify_cli_tests bicopter)
gtest_discover_tests(identify_cli_tests TEST_PREFIX "identify." PROPERTIES LABELS integration)
