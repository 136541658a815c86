# Simulator benchmarks: one closed-loop trial vs real time, Monte Carlo thread scaling.
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE bicopter::sim benchmark::benchmark project_warnings)
target_compile_definitions(bench_sim PRIVATE BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
