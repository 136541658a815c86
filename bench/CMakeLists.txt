# Benchmarks: built with the project, run on demand (never as tests).
#   bench_tsk             Google Benchmark: tsk (fast path, general, float) vs fuzzylite 6.0;
#                         the two-input TSK's general engine vs its grid fast path
#   instructions_driver   fixed workload for bench/instructions.sh (callgrind instruction counts)
# fuzzylite is linked here only; the library itself never depends on it.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: bench/ skipped")
  return()
endif()

add_subdirectory(sim)  # simulator benchmarks

find_package(Fuzzylite QUIET)
if(NOT Fuzzylite_FOUND)
  message(STATUS "fuzzylite not found: bench/ skipped")
  return()
endif()

set(_bench_support "${PROJECT_SOURCE_DIR}/tests/support")

add_executable(bench_tsk bench_tsk.cpp bench_tsk2.cpp)
target_link_libraries(bench_tsk PRIVATE tsk::tsk bicopter::control project_warnings benchmark::benchmark
                                        fuzzylite::fuzzylite)
target_include_directories(bench_tsk PRIVATE ${_bench_support}
                                             "${PROJECT_SOURCE_DIR}/firmware/core")

add_executable(instructions_driver instructions_driver.cpp)
target_link_libraries(instructions_driver PRIVATE tsk::tsk project_warnings fuzzylite::fuzzylite)
target_include_directories(instructions_driver PRIVATE ${_bench_support})
