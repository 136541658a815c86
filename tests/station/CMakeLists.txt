# bicopter station: the request guard (unit) and the page in headless Chromium against the
# SIL rig (integration; playwright-core from the build's `npm ci` drives /usr/bin/chromium).
if(NOT TARGET bicopter_station)
  return()
endif()

add_executable(station_tests test_request_guard.cpp test_event_stream.cpp test_firmware_tables.cpp
                             "${PROJECT_SOURCE_DIR}/apps/bicopter/serial_port.cpp")
target_link_libraries(station_tests PRIVATE bicopter_station bicopter::fw_core bicopter::sim
                                            project_warnings GTest::gtest_main)
bicopter_unit_tests(station_tests TEST_PREFIX "station.")

# Bad input exits 2 with PATH:1:1: error: ..., an unusable port or SIL program exits 1.
add_test(NAME station.bad_input
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:bicopter>
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/bad_input
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/station_bad_input.cmake")
set_tests_properties(station.bad_input PROPERTIES LABELS integration)

find_program(NODE_PROGRAM node)
if(NOT NODE_PROGRAM OR NOT EXISTS /usr/bin/chromium OR NOT TARGET bicopter-sil)
  message(STATUS "station browser tests: not registered (need node, chromium and bicopter-sil)")
  return()
endif()

# A simulated 14 s run (the paper's 10-degree step, run longer) for the replay.
set(_run "${CMAKE_CURRENT_BINARY_DIR}/run14")
add_test(NAME station.make_run
         COMMAND bicopter run "${PROJECT_SOURCE_DIR}/scenarios/step_10.toml"
                 --set loop.duration_s=14 --out "${_run}" --no-plots --quiet)
set_tests_properties(station.make_run PROPERTIES FIXTURES_SETUP station_run LABELS integration)

set(_env "NODE_PATH=${STATION_NODE_DIR}/node_modules" "BICOPTER_EXE=$<TARGET_FILE:bicopter>"
         "BICOPTER_SIL_EXE=$<TARGET_FILE:bicopter-sil>" "STATION_RUN_DIR=${_run}")
set(_script "${CMAKE_CURRENT_SOURCE_DIR}/station_browser.js")
foreach(case live arming params degrees motor_test ident cross_origin page_loss corrupted
             replay)
  add_test(NAME station.browser.${case} COMMAND ${NODE_PROGRAM} "${_script}" ${case})
  # Run alone: they check real-time figures (frame rates, no frame lost), which a test running
  # beside them on a 2-core machine can starve the station's reader of.
  set_tests_properties(station.browser.${case} PROPERTIES
    ENVIRONMENT "${_env}" FIXTURES_REQUIRED station_run LABELS integration TIMEOUT 90
    RUN_SERIAL TRUE)
endforeach()
# The figures of docs/station.md (10 s of telemetry, 20 commands, five replays; about 25 s):
# on demand, `cmake --build --preset ci --target station_measure`.
add_custom_target(station_measure
  COMMAND bicopter run "${PROJECT_SOURCE_DIR}/scenarios/step_10.toml" --set loop.duration_s=14
          --out "${_run}" --no-plots --quiet
  COMMAND ${CMAKE_COMMAND} -E env ${_env} ${NODE_PROGRAM} "${_script}" measure
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  DEPENDS bicopter bicopter-sil USES_TERMINAL VERBATIM)
