# simulator tests, one file per behaviour.
set(SIM_UNIT_TESTS
  test_plant_analytic.cpp
  test_rk4.cpp
  test_rotor.cpp
  test_command_mapping.cpp
  test_forced_rotors.cpp
  test_trajectory.cpp
  test_reference_shaper.cpp
  test_metrics.cpp
  test_effort_metrics.cpp
  test_tsk_tuning.cpp
  test_tsk_feedforward.cpp
  test_tsk2_tuning.cpp
  test_imu_estimator.cpp
  test_calibration.cpp
  test_validation.cpp
  test_scenario_errors.cpp
  test_bench_file.cpp
  test_reader_errors.cpp
  test_input_bounds.cpp
  test_controller_profiles.cpp
  test_scenario_files.cpp
  test_fuzzy_model_errors.cpp
  test_determinism.cpp
  test_randomise_bench.cpp
  test_loop_timing.cpp
  test_bench_stepper.cpp
  test_trial_pair.cpp
  test_plant_step_accuracy.cpp
  test_batch_summary.cpp
  test_metric_fields.cpp
  test_parallel.cpp
  test_mamdani_controller.cpp
  test_adaptive_tsk_controller.cpp
  test_tsk2_controller.cpp
  test_lyapunov.cpp
  test_golden_results.cpp
  test_allocations.cpp)

add_executable(sim_unit_tests ${SIM_UNIT_TESTS})
target_link_libraries(sim_unit_tests PRIVATE bicopter::sim project_warnings GTest::gtest_main)
target_compile_definitions(sim_unit_tests PRIVATE BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bicopter_unit_tests(sim_unit_tests TEST_PREFIX "sim.")

add_executable(sim_integration_tests test_closed_loop.cpp test_cli.cpp test_cli_trial.cpp
                                     test_bench_cli.cpp)
target_link_libraries(sim_integration_tests PRIVATE bicopter::sim project_warnings GTest::gtest_main)
target_compile_definitions(sim_integration_tests PRIVATE
  BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BICOPTER_EXE="$<TARGET_FILE:bicopter>")
add_dependencies(sim_integration_tests bicopter)
target_include_directories(sim_integration_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
gtest_discover_tests(sim_integration_tests TEST_PREFIX "sim." PROPERTIES LABELS integration)
