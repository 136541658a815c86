# report and comparison tests, one file per behaviour.
find_package(nlohmann_json 3 REQUIRED)
add_executable(report_unit_tests test_targets.cpp test_paper_results.cpp test_report_parts.cpp
                                 test_estimator_section.cpp test_reproduction_checks.cpp
                                 test_tuning_ranking.cpp test_goals_section.cpp)
target_link_libraries(report_unit_tests PRIVATE bicopter::report project_warnings GTest::gtest_main)
target_compile_definitions(report_unit_tests PRIVATE BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bicopter_unit_tests(report_unit_tests TEST_PREFIX "report.")

add_executable(report_integration_tests test_reproduce_cli.cpp test_reproduce_bench_models.cpp
                                        test_reproduce_bench_tuning.cpp
                                        test_compare_bench_profiles.cpp)
target_link_libraries(report_integration_tests PRIVATE nlohmann_json::nlohmann_json
                                                       project_warnings GTest::gtest_main)
target_compile_definitions(report_integration_tests PRIVATE
  BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BICOPTER_EXE="$<TARGET_FILE:bicopter>")
add_dependencies(report_integration_tests bicopter)
target_include_directories(report_integration_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
gtest_discover_tests(report_integration_tests TEST_PREFIX "report." PROPERTIES LABELS integration)

# The HTML report renders in headless Chromium with every figure drawn.
find_program(CHROMIUM_EXECUTABLE NAMES chromium chromium-browser)
if(CHROMIUM_EXECUTABLE)
  add_test(NAME report.html_renders_in_chromium
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_report_html.sh $<TARGET_FILE:bicopter>
            ${PROJECT_SOURCE_DIR} ${CHROMIUM_EXECUTABLE})
  set_tests_properties(report.html_renders_in_chromium PROPERTIES LABELS integration TIMEOUT 120)
else()
  message(WARNING "chromium not found: report.html_renders_in_chromium is not built "
                  "(scripts/install-deps.sh installs it)")
endif()
