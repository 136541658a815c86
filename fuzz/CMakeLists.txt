# libFuzzer targets for the FLL, FIS and FLD readers and the scenario loader (clang, with the
# sanitizers; the sanitize preset builds them beside the unit tests):
#   cmake --preset sanitize && cmake --build --preset fuzz && ctest --preset fuzz
# Each target is registered as a short CTest run (label fuzz, ~15 s each); run longer by hand:
#   build/sanitize/fuzz/fuzz_fll -max_total_time=600 -dict=fuzz/fll.dict CORPUS_DIR fuzz/corpus/fll
# A crash found becomes a regression input under tests/interop/data/regressions/.
option(BICOPTER_FUZZ "Build the libFuzzer targets (needs clang++)" OFF)
if(NOT BICOPTER_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BICOPTER_FUZZ needs clang++ (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++")
endif()

if(NOT BICOPTER_SANITIZE)
  message(FATAL_ERROR "BICOPTER_FUZZ needs BICOPTER_SANITIZE=ON (the sanitize preset sets both)")
endif()

set(BICOPTER_FUZZ_SECONDS 15 CACHE STRING "Length of each CTest fuzz run, in seconds")

# The fuzzed libraries themselves carry libFuzzer's coverage instrumentation, so the build that
# runs the unit tests under the sanitizers also fuzzes: nothing is compiled twice. Without
# libFuzzer linked (the unit tests), the sanitizer runtime's no-op hooks receive the coverage.
# They and the fuzzers are optimised (the rest of that build is not): at -O0 a fuzzer runs 8 to
# 11 times fewer inputs in its 15 s.
set(_fuzzed -O2 -fsanitize=fuzzer-no-link)
target_compile_options(bicopter_interop PRIVATE ${_fuzzed})
target_compile_options(bicopter_sim PRIVATE ${_fuzzed})  # the scenario loader

set(_fuzz_lib_fll bicopter_interop)
set(_fuzz_lib_fis bicopter_interop)
set(_fuzz_lib_fld bicopter_interop)
set(_fuzz_lib_scenario bicopter_sim)
add_custom_target(fuzz_targets)
foreach(_t fll fis fld scenario)
  add_executable(fuzz_${_t} fuzz_${_t}.cpp)
  target_link_libraries(fuzz_${_t} PRIVATE ${_fuzz_lib_${_t}} project_warnings)
  target_compile_options(fuzz_${_t} PRIVATE -O2 -fsanitize=fuzzer)
  target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_targets fuzz_${_t})
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/corpus-${_t})
  add_test(NAME fuzz.${_t}
    COMMAND ${CMAKE_COMMAND} -E env UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
            $<TARGET_FILE:fuzz_${_t}> -max_total_time=${BICOPTER_FUZZ_SECONDS} -timeout=10
            -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1
            -dict=${CMAKE_CURRENT_SOURCE_DIR}/${_t}.dict
            -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash-${_t}-
            ${_work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_t})
  set_tests_properties(fuzz.${_t} PROPERTIES LABELS fuzz TIMEOUT 120
    FIXTURES_REQUIRED fuzz_corpus_${_t})
  add_test(NAME fuzz.${_t}.corpus COMMAND ${CMAKE_COMMAND} -E make_directory ${_work})
  set_tests_properties(fuzz.${_t}.corpus PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_corpus_${_t})
endforeach()
