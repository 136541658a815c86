# libFuzzer targets for the FLL, FIS and FLD readers and the scenario loader (clang only):
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DBICOPTER_FUZZ=ON
# Each target is registered as a short CTest run (label fuzz, ~15 s each); run longer by hand:
#   build/fuzz/fuzz/fuzz_fll -max_total_time=600 -dict=fuzz/fll.dict CORPUS_DIR fuzz/corpus/fll
# A crash found becomes a regression input under tests/interop/data/regressions/.
option(BICOPTER_FUZZ "Build the libFuzzer targets (needs clang++)" OFF)
if(NOT BICOPTER_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BICOPTER_FUZZ needs clang++ (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++")
endif()

set(BICOPTER_FUZZ_SECONDS 15 CACHE STRING "Length of each CTest fuzz run, in seconds")
set(_san -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# A library again, instrumented for coverage and sanitizers: the same sources, include root,
# definitions and links as the original, so a new source or dependency cannot be forgotten.
function(bicopter_instrumented_copy original copy)
  get_target_property(_sources ${original} SOURCES)
  get_target_property(_dir ${original} SOURCE_DIR)
  list(TRANSFORM _sources PREPEND "${_dir}/")
  add_library(${copy} STATIC ${_sources})
  target_include_directories(${copy} PUBLIC ${_dir}/include)
  get_target_property(_public ${original} INTERFACE_LINK_LIBRARIES)
  get_target_property(_all ${original} LINK_LIBRARIES)
  target_link_libraries(${copy} PUBLIC ${_public} PRIVATE ${_all})
  get_target_property(_definitions ${original} COMPILE_DEFINITIONS)
  if(_definitions)
    target_compile_definitions(${copy} PRIVATE ${_definitions})
  endif()
  target_compile_options(${copy} PRIVATE -fsanitize=fuzzer-no-link ${_san})
endfunction()

# The originals' imported dependencies are visible only in their own folders: find them here too.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
bicopter_instrumented_copy(bicopter_interop bicopter_interop_fuzzing)
bicopter_instrumented_copy(bicopter_sim bicopter_sim_fuzzing)  # for the scenario loader

set(_fuzz_lib_fll bicopter_interop_fuzzing)
set(_fuzz_lib_fis bicopter_interop_fuzzing)
set(_fuzz_lib_fld bicopter_interop_fuzzing)
set(_fuzz_lib_scenario bicopter_sim_fuzzing)
foreach(_t fll fis fld scenario)
  add_executable(fuzz_${_t} fuzz_${_t}.cpp)
  target_link_libraries(fuzz_${_t} PRIVATE ${_fuzz_lib_${_t}} project_warnings)
  target_compile_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer ${_san})
  target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer ${_san})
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
