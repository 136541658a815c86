# bicopter program: thin command line over the simulator library.
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)

# The revision is read once at configure time (re-run cmake to refresh it).
execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE BICOPTER_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE _git_result)
if(NOT _git_result EQUAL 0 OR BICOPTER_GIT_REVISION STREQUAL "")
  set(BICOPTER_GIT_REVISION "unknown")
endif()

# The experiments, the report and the comparison, a library so tests can call
# the pass/miss and summary code directly.
add_library(bicopter_report STATIC
  experiment.cpp
  suite.cpp
  targets.cpp
  paper_results.cpp
  svg_chart.cpp
  document.cpp
  suite_run.cpp
  report.cpp
  estimator_section.cpp
  design_section.cpp
  report_command.cpp
  exit_code.cpp)
target_include_directories(bicopter_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bicopter_report PUBLIC bicopter::sim tomlplusplus::tomlplusplus
                                      PRIVATE bicopter::design project_warnings)
target_compile_definitions(bicopter_report PRIVATE
  BICOPTER_GIT_REVISION="${BICOPTER_GIT_REVISION}" BICOPTER_VERSION="${PROJECT_VERSION}")

# rig_command + serial_port: `bicopter rig`, over the firmware's link codec (bicopter::link).
add_executable(bicopter main.cpp run_command.cpp design_command.cpp rig_command.cpp
                        serial_port.cpp mamdani_fll_command.cpp tune_command.cpp)
target_link_libraries(bicopter PRIVATE bicopter_report bicopter::sim bicopter::design
                                       bicopter::interop_cli bicopter::link bicopter::tune
                                       CLI11::CLI11
                                       project_warnings)
target_compile_definitions(bicopter PRIVATE
  BICOPTER_GIT_REVISION="${BICOPTER_GIT_REVISION}" BICOPTER_VERSION="${PROJECT_VERSION}")
