# bicopter program: the command line (parsing only) over the report, sim, design, tune and
# interop libraries.
find_package(CLI11 REQUIRED)

# rig_command + serial_port: `bicopter rig`, over the firmware's link codec (bicopter::link).
# One file per subcommand, each exposing register_<name> (command.hpp); main.cpp lists them.
# The telemetry CSV of `bicopter rig --csv` and of the station's recordings, built always.
add_library(bicopter_telemetry_csv STATIC telemetry_csv.cpp telemetry_log.cpp)
target_include_directories(bicopter_telemetry_csv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bicopter_telemetry_csv PUBLIC bicopter::link
                                             PRIVATE bicopter::output bicopter::diagnostic project_warnings)
# The flight an identification fits, from a telemetry recording (bicopter identify, its tests).
add_library(bicopter_flight_log STATIC flight_log_csv.cpp)
target_include_directories(bicopter_flight_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bicopter_flight_log PUBLIC bicopter_telemetry_csv bicopter::identify
                                          PRIVATE project_warnings)

add_executable(bicopter main.cpp run_command.cpp report_cli.cpp keys_command.cpp
                        design_command.cpp firmware_command.cpp rig_command.cpp serial_port.cpp
                        mamdani_fll_command.cpp tune_command.cpp identify_command.cpp
                        infer_command.cpp
                        learn_command.cpp learn_data.cpp)
target_link_libraries(bicopter PRIVATE bicopter::report bicopter::sim bicopter::design
                                       bicopter::interop_cli bicopter::link bicopter::tune bicopter::learn
                                       bicopter::fw_core bicopter_telemetry_csv bicopter_flight_log
                                       bicopter::infer
                                       CLI11::CLI11
                                       project_warnings)
target_compile_definitions(bicopter PRIVATE
  BICOPTER_GIT_REVISION="${BICOPTER_GIT_REVISION}" BICOPTER_VERSION="${PROJECT_VERSION}")
bicopter_precompile(bicopter <CLI/CLI.hpp>)  # every subcommand's file includes it

# `bicopter station` (station/): cpp-httplib from Debian, and the page with uPlot from the npm
# registry, fetched by `npm ci` at build time from web/package-lock.json and compiled into the
# program (no network at run time).
find_package(Threads REQUIRED)
find_package(PkgConfig)
if(PkgConfig_FOUND)
  # Debian builds the library (with TLS, zlib, brotli): its flags must match the header's.
  pkg_check_modules(HTTPLIB IMPORTED_TARGET cpp-httplib>=0.11)
endif()
find_program(NPM_PROGRAM npm)
if(HTTPLIB_FOUND AND NPM_PROGRAM)
  set(_web "${PROJECT_SOURCE_DIR}/web")
  set(STATION_NODE_DIR "${PROJECT_BINARY_DIR}/web" CACHE INTERNAL "node_modules of the station")
  set(_uplot "${STATION_NODE_DIR}/node_modules/uplot/dist")
  add_custom_command(
    OUTPUT "${_uplot}/uPlot.iife.min.js" "${_uplot}/uPlot.min.css"
    COMMAND ${CMAKE_COMMAND} -E copy "${_web}/package.json" "${_web}/package-lock.json"
            "${STATION_NODE_DIR}"
    COMMAND ${NPM_PROGRAM} ci --no-audit --no-fund --ignore-scripts
    WORKING_DIRECTORY "${STATION_NODE_DIR}"
    DEPENDS "${_web}/package.json" "${_web}/package-lock.json"
    COMMENT "npm ci: the station's uPlot (and playwright-core for its tests)" VERBATIM)
  file(MAKE_DIRECTORY "${STATION_NODE_DIR}")
  set(_assets
      "/index.html=${_web}/index.html" "/station.js=${_web}/station.js"
      "/station.css=${_web}/station.css" "/uPlot.iife.min.js=${_uplot}/uPlot.iife.min.js"
      "/uPlot.min.css=${_uplot}/uPlot.min.css")
  string(REPLACE ";" "|" _assets "${_assets}")
  set(_asset_files "${_web}/index.html" "${_web}/station.js" "${_web}/station.css"
                   "${_uplot}/uPlot.iife.min.js" "${_uplot}/uPlot.min.css")
  set(_generated "${CMAKE_CURRENT_BINARY_DIR}/station_web_assets.cpp")
  add_custom_command(
    OUTPUT "${_generated}"
    COMMAND ${CMAKE_COMMAND} "-DOUT=${_generated}" "-DFILES=${_assets}"
            -P "${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake"
    DEPENDS ${_asset_files} "${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake"
    COMMENT "Embedding the station's page" VERBATIM)
  add_library(bicopter_station STATIC
    station/station_command.cpp station/rig_link.cpp station/event_stream.cpp
    station/request_guard.cpp station/sil_process.cpp station/firmware_tables.cpp
    "${_generated}")  # SerialPort: serial_port.cpp, compiled into the program
  target_include_directories(bicopter_station PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(bicopter_station PUBLIC CLI11::CLI11 bicopter::link bicopter_telemetry_csv
                                         PRIVATE bicopter::report bicopter::fw_core bicopter::output
                                                 PkgConfig::HTTPLIB Threads::Threads
                                                 project_warnings)
  target_link_libraries(bicopter PRIVATE bicopter_station)
  target_compile_definitions(bicopter PRIVATE BICOPTER_HAS_STATION=1)
else()
  message(STATUS "bicopter station: not built (needs cpp-httplib and npm; scripts/install-deps.sh)")
endif()
