# Benchmarks: built with the project, run on demand (never as tests).
#   bench_tsk             Google Benchmark: tsk (fast path, general, float) vs fuzzylite 6.0
#   instructions_driver   fixed workload for bench/instructions.sh (callgrind instruction counts)
# fuzzylite is linked here only; the library itself never depends on it.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: bench/ skipped")
  return()
endif()

# fuzzylite 6.0: pkg-config first, then a plain search. An imported target, so its headers are
# SYSTEM includes and the project's -Werror warnings never apply to them.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(BICOPTER_BENCH_FL QUIET IMPORTED_TARGET fuzzylite)
endif()
if(TARGET PkgConfig::BICOPTER_BENCH_FL)
  set(_bench_fuzzylite PkgConfig::BICOPTER_BENCH_FL)
else()
  find_path(BICOPTER_FUZZYLITE_INCLUDE_DIR fl/Headers.h)
  find_library(BICOPTER_FUZZYLITE_LIBRARY fuzzylite)
  if(BICOPTER_FUZZYLITE_INCLUDE_DIR AND BICOPTER_FUZZYLITE_LIBRARY)
    add_library(bicopter_bench_fuzzylite UNKNOWN IMPORTED)
    set_target_properties(bicopter_bench_fuzzylite PROPERTIES
      IMPORTED_LOCATION "${BICOPTER_FUZZYLITE_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${BICOPTER_FUZZYLITE_INCLUDE_DIR}")
    set(_bench_fuzzylite bicopter_bench_fuzzylite)
  endif()
endif()
if(NOT _bench_fuzzylite)
  message(STATUS "fuzzylite not found: bench/ skipped")
  return()
endif()

set(_bench_support "${PROJECT_SOURCE_DIR}/tests/support")

add_executable(bench_tsk bench_tsk.cpp)
target_link_libraries(bench_tsk PRIVATE tsk::tsk project_warnings benchmark::benchmark
                                        ${_bench_fuzzylite})
target_include_directories(bench_tsk PRIVATE ${_bench_support})

add_executable(instructions_driver instructions_driver.cpp)
target_link_libraries(instructions_driver PRIVATE tsk::tsk project_warnings ${_bench_fuzzylite})
target_include_directories(instructions_driver PRIVATE ${_bench_support})
