cmake_minimum_required(VERSION 3.25)

# ESP-IDF: the repository root is an IDF component exporting the header-only library.
if(ESP_PLATFORM)
  idf_component_register(INCLUDE_DIRS "src")
  return()
endif()

# The version lives in src/tsk/version.hpp; read it instead of repeating it.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/src/tsk/version.hpp" _tsk_version_line
     REGEX "#define TSK_VERSION_STRING")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" TSK_VERSION "${_tsk_version_line}")

# Release at -O2: GCC 12 at -O3 reports false "maybe-uninitialized" warnings inside std::string
# (GCC PR 105562), which -Werror turns into errors. Set before project() so it is the default.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags for Release builds")

project(bicopter-tsk VERSION ${TSK_VERSION} LANGUAGES CXX)

set(BICOPTER_TOP_LEVEL OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(BICOPTER_TOP_LEVEL ON)
endif()

option(BICOPTER_BUILD_TESTS "Build the test suite" ${BICOPTER_TOP_LEVEL})
option(BICOPTER_BUILD_BENCH "Build the benchmarks in bench/" ${BICOPTER_TOP_LEVEL})
option(BICOPTER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Only the header-only library and its install rules: configures with no dependency installed.
option(BICOPTER_LIBRARY_ONLY "Configure only the tsk library (no simulator, tools or tests)" OFF)
# As fmt does: a project that adds this one as a subdirectory does not inherit its install rules.
option(TSK_INSTALL "Install the tsk headers and its CMake package (find_package(tsk))"
       ${BICOPTER_TOP_LEVEL})

# ---- the embedded library: header-only, usable as tsk::tsk ---------------------------------
add_library(tsk INTERFACE)
add_library(tsk::tsk ALIAS tsk)
target_include_directories(tsk INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>)
target_compile_features(tsk INTERFACE cxx_std_17)
if(TSK_INSTALL)
  include(cmake/TskInstall.cmake)
endif()

if(NOT BICOPTER_TOP_LEVEL OR BICOPTER_LIBRARY_ONLY)
  return()
endif()

# Cross builds (the arm-cm4 preset) compile only the embedded checks.
if(CMAKE_CROSSCOMPILING)
  add_subdirectory(tests/cross)
  return()
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ProjectWarnings)
include(PrecompiledHeaders)
include(Linker)

if(BICOPTER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The revision is read once at configure time, for the program and the reports it writes
# (re-run cmake to refresh it).
execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE BICOPTER_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE _git_result)
if(NOT _git_result EQUAL 0 OR BICOPTER_GIT_REVISION STREQUAL "")
  set(BICOPTER_GIT_REVISION "unknown")
endif()

add_subdirectory(common)
add_subdirectory(control)
add_subdirectory(output)
add_subdirectory(sim)
add_subdirectory(interop)
add_subdirectory(design)
add_subdirectory(fit)
add_subdirectory(identify)
add_subdirectory(tune)
add_subdirectory(learn)
add_subdirectory(report)
add_subdirectory(infer)
add_subdirectory(apps/bicopter)
add_subdirectory(firmware)

if(BICOPTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
if(BICOPTER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
