# Every unit-labelled test runs an executable of the target unit_tests (tests/CMakeLists.txt) or
# cmake itself: the sanitizer stage builds only unit_tests, so an executable registered without
# bicopter_unit_tests() would silently lose its sanitizer run.
#   cmake -DBUILD_DIR=build/ci -DEXECUTABLES=unit_test_executables.txt -DCMAKE=cmake \
#         -P check_unit_tests.cmake
# The build's CTestTestfile.cmake files are read here with add_test, set_tests_properties and
# subdirs standing in for CTest's (running `ctest -N` would rewrite the log of the run this
# check is part of).
cmake_minimum_required(VERSION 3.25)

function(add_test name program)
  set_property(GLOBAL PROPERTY "program_${name}" "${program}")
endfunction()
function(set_tests_properties name)
  list(FIND ARGN LABELS at)
  if(at GREATER_EQUAL 0)
    math(EXPR at "${at} + 1")
    list(GET ARGN ${at} labels)
    if(labels STREQUAL "unit")
      set_property(GLOBAL APPEND PROPERTY unit_tests "${name}")
    endif()
  endif()
endfunction()
macro(subdirs)
  foreach(dir ${ARGN})
    include("${CMAKE_CURRENT_LIST_DIR}/${dir}/CTestTestfile.cmake" OPTIONAL)
  endforeach()
endmacro()
include("${BUILD_DIR}/CTestTestfile.cmake")

file(STRINGS "${EXECUTABLES}" registered)
list(APPEND registered "${CMAKE}")
get_property(tests GLOBAL PROPERTY unit_tests)
list(LENGTH tests count)
if(count EQUAL 0)
  message(FATAL_ERROR "no unit test found under ${BUILD_DIR}")
endif()
set(missing "")
foreach(test IN LISTS tests)
  get_property(program GLOBAL PROPERTY "program_${test}")
  if(NOT program IN_LIST registered)
    list(APPEND missing "${program}")
  endif()
endforeach()
if(missing)
  list(REMOVE_DUPLICATES missing)
  list(JOIN missing "\n  " missing)
  message(FATAL_ERROR "unit tests run executables outside the target unit_tests (register them "
                      "with bicopter_unit_tests() in their CMakeLists.txt):\n  ${missing}")
endif()
message(STATUS "${count} unit tests, all run by executables of unit_tests")
