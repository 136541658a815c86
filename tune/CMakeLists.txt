# bicopter_tune: tunes any controller's scenario keys by minimising a stated cost over
# scenarios, with the fitting layer's NLopt minimiser (bicopter::fit).
add_library(bicopter_tune STATIC
  src/spec.cpp
  src/evaluate.cpp
  src/optimise.cpp
  src/profile.cpp)
add_library(bicopter::tune ALIAS bicopter_tune)
target_include_directories(bicopter_tune PUBLIC include)
target_link_libraries(bicopter_tune PUBLIC bicopter::sim bicopter::fit PRIVATE bicopter::design
                                                                          project_warnings)
