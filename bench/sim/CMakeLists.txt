# Simulator benchmarks: one closed-loop trial vs real time (trace on and off), Monte Carlo thread
# scaling, one cost evaluation of the tuner.
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE bicopter::sim bicopter::tune benchmark::benchmark
                                        project_warnings)
target_compile_definitions(bench_sim PRIVATE BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Fixed workload for callgrind instruction counts of one trial (see trial_driver.cpp).
add_executable(trial_driver trial_driver.cpp)
target_link_libraries(trial_driver PRIVATE bicopter::sim project_warnings)
