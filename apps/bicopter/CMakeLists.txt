# bicopter program: the command line (parsing only) over the report, sim, design, tune and
# interop libraries.
find_package(CLI11 REQUIRED)

# rig_command + serial_port: `bicopter rig`, over the firmware's link codec (bicopter::link).
# One file per subcommand, each exposing register_<name> (command.hpp); main.cpp lists them.
add_executable(bicopter main.cpp run_command.cpp report_cli.cpp keys_command.cpp
                        design_command.cpp rig_command.cpp serial_port.cpp
                        mamdani_fll_command.cpp tune_command.cpp)
target_link_libraries(bicopter PRIVATE bicopter::report bicopter::sim bicopter::design
                                       bicopter::interop_cli bicopter::link bicopter::tune
                                       CLI11::CLI11
                                       project_warnings)
target_compile_definitions(bicopter PRIVATE
  BICOPTER_GIT_REVISION="${BICOPTER_GIT_REVISION}" BICOPTER_VERSION="${PROJECT_VERSION}")
