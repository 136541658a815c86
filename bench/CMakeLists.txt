# Benchmarks: built with the project, run on demand (never as tests).
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: bench/ skipped")
  return()
endif()
