# libFuzzer targets for the FLL, FIS and FLD readers and the scenario loader, built in the
# sanitizer build (the asan preset: clang, ASan + UBSan on everything, unit tests beside them):
#   cmake --preset asan && cmake --build --preset fuzz && ctest --preset fuzz
# Each target is registered as a short CTest run (label fuzz, ~15 s each); run longer by hand:
#   build/asan/fuzz/fuzz_fll -max_total_time=600 -dict=fuzz/fll.dict CORPUS_DIR fuzz/corpus/fll
# A crash found becomes a regression input under tests/interop/data/regressions/.
option(BICOPTER_FUZZ "Build the libFuzzer targets (needs clang++ and BICOPTER_SANITIZE)" OFF)
if(NOT BICOPTER_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT BICOPTER_SANITIZE)
  message(FATAL_ERROR "BICOPTER_FUZZ needs clang++ (libFuzzer) and BICOPTER_SANITIZE=ON: "
                      "configure with the asan preset")
endif()

set(BICOPTER_FUZZ_SECONDS 15 CACHE STRING "Length of each CTest fuzz run, in seconds")

# The libraries the targets fuzz carry libFuzzer's coverage instrumentation themselves (the
# sanitizers are on for the whole build): one compilation serves their unit tests and the fuzzers.
target_compile_options(bicopter_interop PRIVATE -fsanitize=fuzzer-no-link)
target_compile_options(bicopter_sim PRIVATE -fsanitize=fuzzer-no-link)  # the scenario loader
# What the fuzz targets compile keeps clang's signedness check (cmake/ProjectWarnings.cmake).
set_target_properties(bicopter_interop bicopter_sim bicopter_output bicopter_diagnostic
                      PROPERTIES BICOPTER_SIGN_CONVERSION ON)
set(_fuzz_lib_fll bicopter_interop)
set(_fuzz_lib_fis bicopter_interop)
set(_fuzz_lib_fld bicopter_interop)
set(_fuzz_lib_scenario bicopter_sim)
add_custom_target(fuzz_targets)
foreach(_t fll fis fld scenario)
  add_executable(fuzz_${_t} fuzz_${_t}.cpp)
  target_link_libraries(fuzz_${_t} PRIVATE ${_fuzz_lib_${_t}} project_warnings)
  target_compile_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${_t} PROPERTIES BICOPTER_SIGN_CONVERSION ON)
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
