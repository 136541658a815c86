# bicopter_infer: the bench parameters the datasheets leave open, inferred from the paper's
# reported figures: candidate benches (prior ranges with sources), the paper's e-only controller
# designed for each by the control-curve method, the figures simulated on the estimate, fitted
# with the fitting layer, and the report.
add_library(bicopter_infer STATIC
  src/unknowns.cpp
  src/paper_controller.cpp
  src/figures.cpp
  src/infer.cpp
  src/report.cpp)
add_library(bicopter::infer ALIAS bicopter_infer)
target_include_directories(bicopter_infer PUBLIC include)
target_link_libraries(bicopter_infer PUBLIC bicopter::sim bicopter::fit bicopter::design
                                            bicopter::report PRIVATE project_warnings)
