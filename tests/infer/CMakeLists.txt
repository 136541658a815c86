# Bench inference, one file per behaviour: the recovery of a known bench, the figures' split and
# residuals, the paper's controller per candidate, the committed paper_rig bench, and the
# command line (which runs the built program).
add_executable(infer_tests test_recovery.cpp test_figures.cpp test_paper_controller.cpp
                           test_paper_rig.cpp test_infer_cli.cpp)
target_link_libraries(infer_tests PRIVATE bicopter::infer project_warnings GTest::gtest_main)
target_include_directories(infer_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(infer_tests PRIVATE BICOPTER_EXE="$<TARGET_FILE:bicopter>"
                                               BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(infer_tests bicopter)
gtest_discover_tests(infer_tests TEST_PREFIX "infer." PROPERTIES LABELS integration)
