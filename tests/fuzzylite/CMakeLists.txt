# Cross-check of tsk against fuzzylite 6.0, the reference its formulas follow. fuzzylite is
# linked by this test only; the library never depends on it.
#
find_package(Fuzzylite)
if(NOT Fuzzylite_FOUND)
  message(FATAL_ERROR "fuzzylite 6.0 not found (needed by tests/fuzzylite): install "
                      "libfuzzylite-dev, or set Fuzzylite_INCLUDE_DIR and Fuzzylite_LIBRARY.")
endif()

add_executable(tsk_fuzzylite_crosscheck
  test_membership.cpp
  test_paper_shaped.cpp
  test_random_engines.cpp)
target_link_libraries(tsk_fuzzylite_crosscheck PRIVATE
  tsk::tsk project_warnings GTest::gtest_main fuzzylite::fuzzylite)
target_include_directories(tsk_fuzzylite_crosscheck PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
gtest_discover_tests(tsk_fuzzylite_crosscheck NO_PRETTY_VALUES PROPERTIES LABELS integration)

# tsk::MamdaniEngine, and the simulator's 9×9 Mamdani controller, against fuzzylite's Mamdani
# inference and Centroid (its own executable: it also links the simulator).
add_executable(mamdani_fuzzylite_crosscheck test_mamdani.cpp)
target_link_libraries(mamdani_fuzzylite_crosscheck PRIVATE
  tsk::tsk bicopter::sim bicopter::interop project_warnings GTest::gtest_main fuzzylite::fuzzylite)
target_include_directories(mamdani_fuzzylite_crosscheck PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
gtest_discover_tests(mamdani_fuzzylite_crosscheck NO_PRETTY_VALUES PROPERTIES LABELS integration)
