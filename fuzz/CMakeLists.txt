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

# An instrumented copy links what its original links, so a new dependency cannot be forgotten.
function(bicopter_copy_links original copy)
  get_target_property(_public ${original} INTERFACE_LINK_LIBRARIES)
  get_target_property(_all ${original} LINK_LIBRARIES)
  target_link_libraries(${copy} PUBLIC ${_public} PRIVATE ${_all})
endfunction()

# The interop library again, instrumented for coverage and sanitizers.
get_target_property(_interop_sources bicopter_interop SOURCES)
get_target_property(_interop_dir bicopter_interop SOURCE_DIR)
list(TRANSFORM _interop_sources PREPEND "${_interop_dir}/")
add_library(bicopter_interop_fuzzing STATIC ${_interop_sources})
target_include_directories(bicopter_interop_fuzzing PUBLIC ${_interop_dir}/include)
bicopter_copy_links(bicopter_interop bicopter_interop_fuzzing)
target_compile_options(bicopter_interop_fuzzing PRIVATE -fsanitize=fuzzer-no-link ${_san})

# The simulator library again, instrumented the same way, for the scenario loader.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
get_target_property(_sim_sources bicopter_sim SOURCES)
get_target_property(_sim_dir bicopter_sim SOURCE_DIR)
list(TRANSFORM _sim_sources PREPEND "${_sim_dir}/")
add_library(bicopter_sim_fuzzing STATIC ${_sim_sources})
target_include_directories(bicopter_sim_fuzzing PUBLIC ${_sim_dir}/include)
bicopter_copy_links(bicopter_sim bicopter_sim_fuzzing)
target_compile_definitions(bicopter_sim_fuzzing PRIVATE BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(bicopter_sim_fuzzing PRIVATE -fsanitize=fuzzer-no-link ${_san})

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
