# The fitting layer: recovery of known parameters, uncertainties that cover them, identifiability,
# errors, the grid scans and the multi-start from their basins, ill-conditioned problems with
# known solutions, the linear solve's ridge.
add_executable(fit_unit_tests test_least_squares.cpp test_fit_errors.cpp test_marquardt.cpp
                              test_scan.cpp test_multistart.cpp test_ill_conditioned.cpp
                              test_ridge.cpp)
target_link_libraries(fit_unit_tests PRIVATE bicopter::fit project_warnings GTest::gtest_main)
bicopter_unit_tests(fit_unit_tests TEST_PREFIX "fit.")
