# Every unit-labelled test runs an executable of the target unit_tests (tests/CMakeLists.txt) or
# cmake itself: the asan stage builds only unit_tests, so an executable registered without
# bicopter_unit_tests() would silently lose its sanitizer run.
#   cmake -DCTEST=ctest -DBUILD_DIR=build/ci -DEXECUTABLES=unit_test_executables.txt \
#         -DCMAKE=cmake -P check_unit_tests.cmake
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND "${CTEST}" --test-dir "${BUILD_DIR}" -N -V -L unit
                OUTPUT_VARIABLE listing RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "ctest -N -L unit failed (${result})")
endif()
file(STRINGS "${EXECUTABLES}" registered)
list(APPEND registered "${CMAKE}")

string(REGEX MATCHALL "Test command: [^ \n]+" commands "${listing}")
list(REMOVE_DUPLICATES commands)
list(LENGTH commands count)
if(count EQUAL 0)
  message(FATAL_ERROR "no unit test listed")
endif()
set(missing "")
foreach(command IN LISTS commands)
  string(REPLACE "Test command: " "" program "${command}")
  if(NOT program IN_LIST registered)
    list(APPEND missing "${program}")
  endif()
endforeach()
if(missing)
  list(JOIN missing "\n  " missing)
  message(FATAL_ERROR "unit tests run executables outside the target unit_tests (register them "
                      "with bicopter_unit_tests() in their CMakeLists.txt):\n  ${missing}")
endif()
message(STATUS "${count} programs run by unit tests, all registered")
