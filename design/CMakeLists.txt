# control-curve design library: from a membership layout and desired control curves
# to a TSK model (local and least-squares consequent fits, curve gaps, figures).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(bicopter_design STATIC src/control_curve.cpp src/design_file.cpp src/fit.cpp
                                   src/figures.cpp src/bench_design.cpp src/model_text.cpp
                                   src/surface.cpp src/profile_model.cpp)
add_library(bicopter::design ALIAS bicopter_design)
target_include_directories(bicopter_design PUBLIC include)
target_link_libraries(bicopter_design PUBLIC bicopter::sim PRIVATE bicopter::fit Eigen3::Eigen project_warnings)
