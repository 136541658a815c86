# The linear baselines: PID against hand-computed steps, the LQR and pole-placement
# designs (unit), the same designs against GNU Octave's control package (dlqr, place, acker, c2d;
# Debian octave-control; a missing octave-cli fails the test, never skips it), and the closed loop.
find_program(BICOPTER_OCTAVE_CLI octave-cli)
if(NOT BICOPTER_OCTAVE_CLI)
  message(WARNING "octave-cli not found: baselines.octave_design will fail")
  set(BICOPTER_OCTAVE_CLI octave-cli)
endif()

# GCC's -Wnull-dereference misfires in inlined Eigen code (see sim/CMakeLists.txt).
set_source_files_properties(test_linear_design.cpp export_design.cpp test_pdc_design.cpp PROPERTIES
  COMPILE_OPTIONS -Wno-null-dereference)
add_executable(baseline_unit_tests test_pid_discrete.cpp test_linear_design.cpp
  test_set_point_weight.cpp test_state_feedback_feedforward.cpp)
target_link_libraries(baseline_unit_tests PRIVATE bicopter::sim project_warnings GTest::gtest_main)
bicopter_unit_tests(baseline_unit_tests TEST_PREFIX "baselines.")

add_executable(baseline_export_design export_design.cpp)
target_link_libraries(baseline_export_design PRIVATE bicopter::sim project_warnings)
add_test(NAME baselines.octave_design
  COMMAND sh -c "\"$<TARGET_FILE:baseline_export_design>\" designs.m && \"${BICOPTER_OCTAVE_CLI}\" --no-gui --quiet --norc \"${CMAKE_CURRENT_SOURCE_DIR}/check_design.m\" designs.m"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(baselines.octave_design PROPERTIES LABELS integration)

add_executable(baseline_closed_loop_tests test_closed_loop_baselines.cpp test_pdc_design.cpp
  test_two_dof_tracking.cpp)
target_link_libraries(baseline_closed_loop_tests PRIVATE bicopter::sim project_warnings
  GTest::gtest_main)
target_compile_definitions(baseline_closed_loop_tests PRIVATE
  BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(baseline_closed_loop_tests TEST_PREFIX "baselines." PROPERTIES
  LABELS integration)
