# simulator library: plant, rotors/ESCs, MPU6050, estimator, trajectories, metrics,
# disturbances, controllers, the closed loop, scenarios (TOML), Monte Carlo and outputs.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # linear baselines: c2d, Riccati, Ackermann

add_library(bicopter_sim STATIC
  src/issue.cpp
  src/rng.cpp
  src/plant.cpp
  src/rotor.cpp
  src/esc.cpp
  src/imu.cpp
  src/estimator.cpp
  src/calibration.cpp
  src/trajectory.cpp
  src/metrics.cpp
  src/metric_fields.cpp
  src/disturbance.cpp
  src/pid_controller.cpp
  src/adaptive_tsk_controller.cpp
  src/mamdani_controller.cpp
  src/linear_design.cpp
  src/observer_feedback.cpp
  src/lqr_controller.cpp
  src/state_feedback_controller.cpp
  src/pdc_controller.cpp
  src/shaped_controller.cpp
  src/tsk_controller.cpp
  src/tsk_feedforward.cpp
  src/tsk_tuning.cpp
  src/tsk2_controller.cpp
  src/config.cpp
  src/trace.cpp
  src/bench_stepper.cpp
  src/loop.cpp
  src/fields.cpp
  src/config_fields.cpp
  src/scenario.cpp
  src/bench_file.cpp
  src/toml_file.cpp
  src/tsk_model_io.cpp
  src/fuzzy_model.cpp
  src/randomise.cpp
  src/montecarlo.cpp
  src/output.cpp)
add_library(bicopter::sim ALIAS bicopter_sim)
target_include_directories(bicopter_sim PUBLIC include)
target_compile_features(bicopter_sim PUBLIC cxx_std_17)
target_link_libraries(bicopter_sim
  PUBLIC tsk::tsk bicopter::control bicopter::interop bicopter::diagnostic bicopter::output tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json Threads::Threads
    Eigen3::Eigen
  PRIVATE bicopter::input_file project_warnings)
target_compile_definitions(bicopter_sim PRIVATE BICOPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# GCC's -Wnull-dereference misfires inside inlined Eigen allocations (dynamic-size matrices that
# are never empty here); only the files that do the matrix algebra opt out of that one warning.
set_source_files_properties(src/linear_design.cpp src/observer_feedback.cpp src/lqr_controller.cpp
  src/state_feedback_controller.cpp src/pdc_controller.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
