find_package(GTest REQUIRED)
include(GoogleTest)

# The unit tests' executables, and only them: `unit_tests` is what the asan preset builds, so the
# sanitizer stage compiles no program, benchmark or integration test it would not run.
# bicopter_unit_tests(target [TEST_PREFIX p]) registers one (gtest_discover_tests, label unit);
# the test unit_tests.complete fails when a unit-labelled test runs an executable not registered.
add_custom_target(unit_tests)
function(bicopter_unit_tests target)
  gtest_discover_tests(${target} ${ARGN} PROPERTIES LABELS unit)
  add_dependencies(unit_tests ${target})
endfunction()

# The bicopter program that writes firmware data at build time (`fis codegen`, `bicopter
# firmware`); empty: this build's own. The sanitizer stage of scripts/test.sh names the ci stage's
# program, so that its unit tests do not need the whole program built under the sanitizers for
# a few generated headers.
set(BICOPTER_CODEGEN_PROGRAM "" CACHE FILEPATH
    "A built bicopter program for the build-time code generation (empty: this build's own)")
if(BICOPTER_CODEGEN_PROGRAM)
  set(BICOPTER_CODEGEN "${BICOPTER_CODEGEN_PROGRAM}")
else()
  set(BICOPTER_CODEGEN bicopter)
endif()

# Library unit tests, one file per behaviour.
set(TSK_UNIT_TESTS
  tsk/test_membership.cpp
  tsk/test_engine.cpp
  tsk/test_mamdani.cpp
  tsk/test_partition.cpp
  tsk/test_grid.cpp
  tsk/test_precision.cpp
  tsk/test_fixed.cpp
  tsk/test_fixed_wide.cpp)

add_executable(tsk_unit_tests ${TSK_UNIT_TESTS})
target_link_libraries(tsk_unit_tests PRIVATE tsk::tsk project_warnings GTest::gtest_main)
target_include_directories(tsk_unit_tests PRIVATE support)
bicopter_unit_tests(tsk_unit_tests)

# The same tests built the way firmware builds: no exceptions, no RTTI.
add_executable(tsk_unit_tests_noexcept ${TSK_UNIT_TESTS})
target_link_libraries(tsk_unit_tests_noexcept PRIVATE tsk::tsk project_warnings GTest::gtest_main)
target_include_directories(tsk_unit_tests_noexcept PRIVATE support)
target_compile_options(tsk_unit_tests_noexcept PRIVATE -fno-exceptions -fno-rtti)
bicopter_unit_tests(tsk_unit_tests_noexcept TEST_PREFIX "noexcept.")

# Allocation counting (replaces the global allocator, so it is its own executable).
add_executable(tsk_no_alloc_test tsk/test_no_alloc.cpp)
target_link_libraries(tsk_no_alloc_test PRIVATE tsk::tsk project_warnings GTest::gtest)
target_include_directories(tsk_no_alloc_test PRIVATE support)
bicopter_unit_tests(tsk_no_alloc_test)

add_subdirectory(fuzzylite)  # cross-check against fuzzylite 6.0 (tests only)
add_subdirectory(cross)      # Cortex-M4F, RV32IMC and Cortex-M0 cross-compiles and checks
add_subdirectory(sim)        # simulator
add_subdirectory(firmware)   # rig firmware
add_subdirectory(interop)    # FLL, FIS, FLD and codegen
add_subdirectory(design)     # control-curve design tool
add_subdirectory(baselines)  # PID, LQR and pole-placement baselines
add_subdirectory(fit)        # the fitting layer (NLopt, Eigen)
if(TARGET bicopter::fw_sil)
  add_subdirectory(identify) # bicopter identify: the round trip on SIL-flown rigs
endif()
add_subdirectory(tune)       # bicopter tune (NLopt)
add_subdirectory(infer)      # bicopter infer: the bench from the paper's figures
add_subdirectory(learn)      # bicopter learn: TSK models from data (hybrid learning)
add_subdirectory(report)     # reproduce and compare
add_subdirectory(output)     # the output layer, destinations and signals
add_subdirectory(station)    # bicopter station, the ground station in the browser

# The Arduino examples, compiled on the host against a small Arduino stand-in.
add_executable(tsk_sketch_tests arduino/test_sketches.cpp)
target_link_libraries(tsk_sketch_tests PRIVATE tsk::tsk project_warnings GTest::gtest_main)
target_include_directories(tsk_sketch_tests PRIVATE arduino
  ${PROJECT_SOURCE_DIR}/examples/PaperController)
bicopter_unit_tests(tsk_sketch_tests)
add_executable(tsk_fixed_point_sketch_tests arduino/test_fixed_point_sketch.cpp)
target_link_libraries(tsk_fixed_point_sketch_tests PRIVATE tsk::tsk project_warnings
  GTest::gtest_main)
target_include_directories(tsk_fixed_point_sketch_tests PRIVATE arduino
  ${PROJECT_SOURCE_DIR}/examples/FixedPointController)
bicopter_unit_tests(tsk_fixed_point_sketch_tests)

add_test(NAME manifests.version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
          ${CMAKE_CURRENT_SOURCE_DIR}/check_manifests.cmake)
set_tests_properties(manifests.version PROPERTIES LABELS unit)

# Code, docs and data cite only the repository and public sources, never the issue tracker.
add_test(NAME docs.self_contained
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
          ${CMAKE_CURRENT_SOURCE_DIR}/check_self_contained.cmake)
set_tests_properties(docs.self_contained PROPERTIES LABELS unit)

# Production code never includes tests/; the firmware's drivers sit below its core.
add_test(NAME layering.includes
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
          ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(layering.includes PROPERTIES LABELS unit)

# find_package(tsk) from an install, as a CMake user does it (the consumer is tests/find_package).
add_test(NAME find_package.tsk
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/find_package "-DGENERATOR=${CMAKE_GENERATOR}"
          -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/find_package/run.cmake)
set_tests_properties(find_package.tsk PROPERTIES LABELS integration)

bicopter_precompile_gtest(${CMAKE_CURRENT_SOURCE_DIR})  # cmake/PrecompiledHeaders.cmake

# unit_tests holds every executable a unit-labelled test runs (see bicopter_unit_tests above).
get_property(_unit_targets TARGET unit_tests PROPERTY MANUALLY_ADDED_DEPENDENCIES)
list(TRANSFORM _unit_targets REPLACE "^(.+)$" "$<TARGET_FILE:\\1>")
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/unit_test_executables.txt"
     CONTENT "$<JOIN:${_unit_targets},\n>\n")
add_test(NAME unit_tests.complete
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DEXECUTABLES=${CMAKE_CURRENT_BINARY_DIR}/unit_test_executables.txt
          -DCMAKE=${CMAKE_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_unit_tests.cmake)
set_tests_properties(unit_tests.complete PROPERTIES LABELS unit)
