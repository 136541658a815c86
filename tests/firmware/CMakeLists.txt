# Firmware tests: host unit tests of the portable logic, drivers and link codec (label unit),
# and the Cortex-M4F measurement under QEMU (label cross; fails when the toolchain or
# qemu-system-arm is missing, since CI installs them).
add_executable(firmware_unit_tests
  test_mpu6050_driver.cpp
  test_esc.cpp
  test_calibration_store.cpp
  test_telemetry_codec.cpp
  test_command_codec.cpp
  test_params.cpp
  test_control_cycle.cpp
  test_fixed_point_cycle.cpp
  test_arming.cpp
  test_failsafes.cpp
  test_calibration_flow.cpp
  test_loop_telemetry.cpp
  test_imu_monitor.cpp
  test_supervisor.cpp
  test_link_loss.cpp
  test_fault_injection.cpp
  test_rule_degrees.cpp
  test_adaptive_tsk.cpp
  test_reference_feedforward.cpp
  test_reference_shaper_cycle.cpp
  test_param_read.cpp
  test_motor_test.cpp
  test_excitation.cpp
  test_ident_mode.cpp
  test_profile_engines.cpp)
target_link_libraries(firmware_unit_tests PRIVATE bicopter::fw_sim_hw project_warnings
                                                  GTest::gtest_main)
# tests/support: the paper-shaped system (a reference shape for the TSK law's tests).
target_include_directories(firmware_unit_tests PRIVATE "${BICOPTER_FIRMWARE_DIR}/../tests/support")
bicopter_unit_tests(firmware_unit_tests TEST_PREFIX "firmware.")

# Builds firmware/qemu for Cortex-M4F, checks the control core for heap, exception and
# double-precision symbols, runs it under qemu-system-arm and checks the budgets; the last line
# is cycle_instructions=<n> code_bytes=<n> ram_bytes=<n>.
add_test(NAME firmware.qemu_cycle
         COMMAND bash "${BICOPTER_FIRMWARE_DIR}/measure.sh" "${CMAKE_BINARY_DIR}/fw-qemu")
# Pass/fail is measure.sh's exit code (a PASS_REGULAR_EXPRESSION would ignore it).
set_tests_properties(firmware.qemu_cycle PROPERTIES LABELS cross TIMEOUT 300)

# The ESP32 application (platform layer + the unity file PlatformIO compiles) built on the host
# against declaration stand-ins: catches signature slips and name clashes between the portable
# files; it does not replace a PlatformIO build on real hardware.
add_executable(firmware_esp32_host_build
  "${BICOPTER_FIRMWARE_DIR}/esp32/src/main.cpp"
  "${BICOPTER_FIRMWARE_DIR}/esp32/src/portable.cpp"
  esp32_shim/host_main.cpp)
target_include_directories(firmware_esp32_host_build PRIVATE esp32_shim "${BICOPTER_FIRMWARE_DIR}")
target_link_libraries(firmware_esp32_host_build PRIVATE bicopter::control project_warnings)
add_test(NAME firmware.esp32_host_boot COMMAND firmware_esp32_host_build)
set_tests_properties(firmware.esp32_host_boot PROPERTIES LABELS unit)
add_dependencies(unit_tests firmware_esp32_host_build)

# The firmware's TSKs against the simulator's, on the shipped model files, and the shipped
# profiles through both (needs the simulator library, so only where it is part of the build).
if(TARGET bicopter::sim)
  # test_profile_parity: every shipped profile the firmware can fly, through its cycle and
  # through the simulator's controller on one sensor stream, bit for bit.
  add_executable(firmware_sim_parity_tests test_sim_parity.cpp test_profile_parity.cpp
                                           test_tsk2_engine.cpp test_pdc_model_header.cpp)
  target_link_libraries(firmware_sim_parity_tests PRIVATE bicopter::fw_core bicopter::sim
                                                          project_warnings GTest::gtest_main)
  target_compile_definitions(firmware_sim_parity_tests PRIVATE
    BICOPTER_MODELS_DIR="${BICOPTER_FIRMWARE_DIR}/../models"
    BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  bicopter_unit_tests(firmware_sim_parity_tests TEST_PREFIX "firmware.")
endif()

# Software in the loop: the firmware against the simulator's plant through its own drivers,
# compared with the pure simulation on the paper's cases, and flights driven by command lines.
if(TARGET bicopter::fw_sil)
  add_executable(firmware_sil_tests test_sil.cpp test_sil_ident.cpp)
  target_link_libraries(firmware_sil_tests PRIVATE bicopter::fw_sil project_warnings
                                                   GTest::gtest_main)
  target_compile_definitions(firmware_sil_tests PRIVATE
    BICOPTER_SCENARIOS_DIR="${BICOPTER_FIRMWARE_DIR}/../scenarios")
  bicopter_unit_tests(firmware_sil_tests TEST_PREFIX "firmware.")
endif()

# Firmware data written by the project's commands at build time, flown in SIL against the
# simulator flying its source (test_sil_generated.cpp): a FIS written by Octave's
# fuzzy-logic-toolkit (data/write_octave_tsk.m) through the real `fis codegen --form firmware`,
# and shipped controller profiles through the real `bicopter firmware`.
if(TARGET bicopter::fw_sil AND TARGET bicopter)
  find_program(BICOPTER_OCTAVE_EXE octave)
  set(_fw_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
  add_custom_command(OUTPUT ${_fw_gen}/octave_tsk.fis
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_fw_gen}
    COMMAND ${BICOPTER_OCTAVE_EXE} --no-gui --quiet --no-init-file
            ${CMAKE_CURRENT_SOURCE_DIR}/data/write_octave_tsk.m ${_fw_gen}/octave_tsk.fis
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/write_octave_tsk.m
    COMMENT "Octave writefis -> octave_tsk.fis" VERBATIM)
  add_custom_command(OUTPUT ${_fw_gen}/octave_tsk_model.hpp
    COMMAND ${BICOPTER_CODEGEN} fis codegen ${_fw_gen}/octave_tsk.fis --form firmware
            --out ${_fw_gen}/octave_tsk_model.hpp
    DEPENDS ${BICOPTER_CODEGEN} ${_fw_gen}/octave_tsk.fis
    COMMENT "fis codegen --form firmware octave_tsk.fis" VERBATIM)
  set(_fw_profiles ${_fw_gen}/octave_tsk_model.hpp)
  foreach(_profile tsk_tuned improved_tsk adaptive_tsk tsk2 tsk2_tuned pid mamdani)
    set(_src ${PROJECT_SOURCE_DIR}/controllers/${_profile}.toml)
    add_custom_command(OUTPUT ${_fw_gen}/profiles/${_profile}/${_profile}_profile.hpp
      COMMAND ${BICOPTER_CODEGEN} firmware ${_src} --out ${_fw_gen}/profiles/${_profile} --quiet
      DEPENDS ${BICOPTER_CODEGEN} ${_src}
      COMMENT "bicopter firmware controllers/${_profile}.toml" VERBATIM)
    list(APPEND _fw_profiles ${_fw_gen}/profiles/${_profile}/${_profile}_profile.hpp)
  endforeach()
  add_executable(firmware_sil_generated_tests test_sil_generated.cpp ${_fw_profiles})
  target_include_directories(firmware_sil_generated_tests PRIVATE ${_fw_gen})
  target_link_libraries(firmware_sil_generated_tests PRIVATE bicopter::fw_sil project_warnings
                                                             GTest::gtest_main)
  target_compile_definitions(firmware_sil_generated_tests PRIVATE
    BICOPTER_SCENARIOS_DIR="${BICOPTER_FIRMWARE_DIR}/../scenarios"
    BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BICOPTER_OCTAVE_FIS="${_fw_gen}/octave_tsk.fis")
  bicopter_unit_tests(firmware_sil_generated_tests TEST_PREFIX "firmware.")

  # The include switch of core/default_model.hpp, as a build with BICOPTER_FIRMWARE_PROFILE_DIR
  # sees it (test_profile_build.cpp).
  add_executable(firmware_profile_build_tests test_profile_build.cpp
                 ${_fw_gen}/profiles/adaptive_tsk/adaptive_tsk_profile.hpp)
  target_include_directories(firmware_profile_build_tests PRIVATE ${_fw_gen}/profiles/adaptive_tsk)
  target_compile_definitions(firmware_profile_build_tests PRIVATE BICOPTER_FIRMWARE_PROFILE)
  target_link_libraries(firmware_profile_build_tests PRIVATE bicopter::fw_sim_hw project_warnings
                                                             GTest::gtest_main)
  bicopter_unit_tests(firmware_profile_build_tests TEST_PREFIX "firmware.")
endif()

# The chain over a pseudo-terminal: bicopter-sil and `bicopter rig` as separate processes.
if(TARGET bicopter-sil AND TARGET bicopter)
  add_executable(firmware_sil_pty_tests test_sil_pty.cpp)
  target_link_libraries(firmware_sil_pty_tests PRIVATE bicopter::link project_warnings
                                                       GTest::gtest_main)
  target_compile_definitions(firmware_sil_pty_tests PRIVATE
    BICOPTER_EXE="$<TARGET_FILE:bicopter>" BICOPTER_SIL_EXE="$<TARGET_FILE:bicopter-sil>")
  add_dependencies(firmware_sil_pty_tests bicopter bicopter-sil)
  gtest_discover_tests(firmware_sil_pty_tests TEST_PREFIX "firmware."
                       PROPERTIES LABELS integration TIMEOUT 30)
endif()

# `bicopter rig` against a flooding and a hung-up pseudo-terminal: deadlines of 1 s.
if(TARGET bicopter)
  find_package(Threads REQUIRED)
  add_executable(firmware_rig_pty_tests test_rig_pty.cpp)
  target_link_libraries(firmware_rig_pty_tests PRIVATE bicopter::link project_warnings
                                                       GTest::gtest_main Threads::Threads)
  target_compile_definitions(firmware_rig_pty_tests PRIVATE BICOPTER_EXE="$<TARGET_FILE:bicopter>")
  add_dependencies(firmware_rig_pty_tests bicopter)
  gtest_discover_tests(firmware_rig_pty_tests TEST_PREFIX "firmware."
                       PROPERTIES LABELS integration TIMEOUT 30)
endif()

# `bicopter rig` on a port that does not exist: a message and exit code 1.
if(TARGET bicopter)
  add_test(NAME firmware.rig_cannot_open_port
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:bicopter>
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/rig_cannot_open_port.cmake")
  set_tests_properties(firmware.rig_cannot_open_port PROPERTIES LABELS integration)
endif()

# `bicopter firmware`: the data it writes, the profiles it refuses, the outputs it never replaces.
if(TARGET bicopter)
  add_test(NAME firmware.export_cli
           COMMAND ${CMAKE_COMMAND} -DBICOPTER=$<TARGET_FILE:bicopter>
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/export_cli
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_firmware_cli.cmake")
  set_tests_properties(firmware.export_cli PROPERTIES LABELS integration)
endif()
