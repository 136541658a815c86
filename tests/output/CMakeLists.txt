# The output layer (output/): destinations, tools, text, and every command that writes run
# against hostile destinations, names and signals.
add_executable(output_unit_tests test_destinations.cpp test_tool.cpp test_text.cpp)
target_link_libraries(output_unit_tests PRIVATE bicopter::output project_warnings GTest::gtest_main)
bicopter_unit_tests(output_unit_tests TEST_PREFIX "output.")

add_executable(output_integration_tests test_command_destinations.cpp test_injection.cpp
                                        test_signals.cpp)
target_link_libraries(output_integration_tests PRIVATE project_warnings GTest::gtest_main)
target_compile_definitions(output_integration_tests PRIVATE
  BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BICOPTER_EXE="$<TARGET_FILE:bicopter>")
add_dependencies(output_integration_tests bicopter)
target_include_directories(output_integration_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
gtest_discover_tests(output_integration_tests TEST_PREFIX "output." PROPERTIES LABELS integration)
