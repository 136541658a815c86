# bicopter learn: the hybrid learner recovers known TSKs, generalises, stops early; the command.
add_executable(learn_unit_tests test_recovery.cpp test_generalisation.cpp)
target_link_libraries(learn_unit_tests PRIVATE bicopter::learn project_warnings GTest::gtest_main)
bicopter_unit_tests(learn_unit_tests TEST_PREFIX "learn.")

# The command, and Octave's fuzzy-logic-toolkit evaluating the learned .fis files (readfis,
# evalfis); a missing Octave fails the test, never skips it.
find_program(BICOPTER_OCTAVE_EXE octave)
if(NOT BICOPTER_OCTAVE_EXE)
  message(WARNING "octave not found: the learned-model Octave check will fail")
  set(BICOPTER_OCTAVE_EXE "")
endif()
add_executable(learn_integration_tests test_learn_cli.cpp test_octave_evalfis.cpp)
target_link_libraries(learn_integration_tests PRIVATE bicopter_telemetry_csv project_warnings
  GTest::gtest_main)
target_include_directories(learn_integration_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
  ${PROJECT_SOURCE_DIR}/tests/output)
target_compile_definitions(learn_integration_tests PRIVATE
  LEARN_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data" BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OCTAVE_EXE="${BICOPTER_OCTAVE_EXE}" BICOPTER_EXE="$<TARGET_FILE:bicopter>")
add_dependencies(learn_integration_tests bicopter)
gtest_discover_tests(learn_integration_tests TEST_PREFIX "learn." PROPERTIES LABELS integration
  TIMEOUT 300)
