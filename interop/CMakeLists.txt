# bicopter_interop: FLL / FIS / FLD readers and writers, evaluation through tsk engines, C++
# code generation and surface plots; plus the `fis` CLI11 subcommand
# (the bicopter program wires it in).
# Desktop only: the embedded core (src/tsk) never depends on it.
find_package(CLI11 REQUIRED)

add_library(bicopter_interop STATIC
  src/model.cpp
  src/text.cpp
  src/convert.cpp
  src/fll.cpp
  src/fis.cpp
  src/fld.cpp
  src/evaluate.cpp
  src/codegen.cpp
  src/codegen_firmware.cpp
  src/surface.cpp)
add_library(bicopter::interop ALIAS bicopter_interop)
target_include_directories(bicopter_interop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bicopter_interop PUBLIC tsk::tsk bicopter::diagnostic
                      PRIVATE bicopter::input_file bicopter::output project_warnings)
target_compile_features(bicopter_interop PUBLIC cxx_std_17)

# The `fis` subcommand, for any CLI11 program (apps/bicopter wires it in).
add_library(bicopter_interop_cli STATIC cli/fis_command.cpp)
add_library(bicopter::interop_cli ALIAS bicopter_interop_cli)
target_include_directories(bicopter_interop_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(bicopter_interop_cli PUBLIC bicopter_interop CLI11::CLI11
  PRIVATE bicopter::sim bicopter::output project_warnings)

