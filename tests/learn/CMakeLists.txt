# bicopter learn: the hybrid learner recovers known TSKs, generalises, stops early; the command.
add_executable(learn_unit_tests test_recovery.cpp)
target_link_libraries(learn_unit_tests PRIVATE bicopter::learn project_warnings GTest::gtest_main)
gtest_discover_tests(learn_unit_tests TEST_PREFIX "learn." PROPERTIES LABELS unit)
