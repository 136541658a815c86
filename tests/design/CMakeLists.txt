# control-curve design tests
add_executable(design_tests test_fit.cpp test_design_file.cpp test_surface.cpp
                            test_bench_design.cpp)
target_link_libraries(design_tests PRIVATE bicopter::design project_warnings GTest::gtest_main)
target_compile_definitions(design_tests PRIVATE BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bicopter_unit_tests(design_tests TEST_PREFIX "design.")

add_test(NAME design.cli COMMAND ${CMAKE_COMMAND} -DBICOPTER=$<TARGET_FILE:bicopter>
         -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set_tests_properties(design.cli PROPERTIES LABELS integration)
