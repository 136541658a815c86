# Host builds of the firmware's portable parts (the ESP32 build is PlatformIO, esp32/; the
# Cortex-M4F measurement is measure.sh, qemu/):
#   bicopter::link       the link codec: telemetry frames, command lines (bicopter rig uses it)
#   bicopter::fw_core    loop logic + drivers over abstract ports (also what runs in SIL), on
#                        the control library (bicopter::control, control/)
#   bicopter::fw_sim_hw  host stand-ins for the ports: simulated MPU6050 registers, PWM, ...
set(BICOPTER_FIRMWARE_DIR "${CMAKE_CURRENT_SOURCE_DIR}" CACHE INTERNAL "firmware sources")

add_library(bicopter_link STATIC
  link/telemetry.cpp
  link/command.cpp)
add_library(bicopter::link ALIAS bicopter_link)
target_include_directories(bicopter_link PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(bicopter_link PUBLIC cxx_std_17)
target_link_libraries(bicopter_link PRIVATE project_warnings)

add_library(bicopter_fw_core STATIC
  core/control_cycle.cpp
  core/flight_computer.cpp
  core/imu_monitor.cpp
  core/params.cpp
  core/supervisor.cpp
  drivers/calibration_store.cpp
  drivers/esc.cpp
  drivers/esc_calibration.cpp
  drivers/mpu6050.cpp)
add_library(bicopter::fw_core ALIAS bicopter_fw_core)
target_include_directories(bicopter_fw_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# A build for a controller profile: DIR as written by `bicopter firmware PROFILE.toml --out DIR`
# (core/default_model.hpp then flies its firmware_profile.hpp). Empty: the paper's model.
set(BICOPTER_FIRMWARE_PROFILE_DIR "" CACHE PATH
    "directory written by `bicopter firmware`, flown by default (empty: the paper's model)")
if(BICOPTER_FIRMWARE_PROFILE_DIR)
  target_include_directories(bicopter_fw_core PUBLIC "${BICOPTER_FIRMWARE_PROFILE_DIR}")
  target_compile_definitions(bicopter_fw_core PUBLIC BICOPTER_FIRMWARE_PROFILE)
endif()
target_link_libraries(bicopter_fw_core PUBLIC bicopter::link bicopter::control PRIVATE project_warnings)

add_library(bicopter_fw_sim_hw STATIC sim_hw/mpu6050_model.cpp)
add_library(bicopter::fw_sim_hw ALIAS bicopter_fw_sim_hw)
target_link_libraries(bicopter_fw_sim_hw PUBLIC bicopter::fw_core PRIVATE project_warnings)

# Software in the loop (needs the simulator library): the firmware above flying the
# simulator's plant, rotors and ESCs through a simulated MPU6050 and simulated ESC inputs.
#   bicopter::fw_sil     the library (tests and bicopter-sil use it)
#   bicopter-sil         the firmware over a pseudo-terminal, for `bicopter rig`
if(TARGET bicopter::sim)
  add_library(bicopter_fw_sil STATIC sil/world.cpp sil/bench.cpp sil/trial.cpp
                              sil/ident_flight.cpp)
  add_library(bicopter::fw_sil ALIAS bicopter_fw_sil)
  target_link_libraries(bicopter_fw_sil PUBLIC bicopter::fw_sim_hw bicopter::sim
                                        PRIVATE project_warnings)

  find_package(CLI11 REQUIRED)
  add_library(bicopter_fw_sil_pty STATIC sil/pty_link.cpp)
  target_link_libraries(bicopter_fw_sil_pty PUBLIC bicopter::fw_core PRIVATE project_warnings)
  add_executable(bicopter-sil sil/pty_main.cpp)
  target_link_libraries(bicopter-sil PRIVATE bicopter_fw_sil bicopter_fw_sil_pty CLI11::CLI11
                                             project_warnings)
endif()
