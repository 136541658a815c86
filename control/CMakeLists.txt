# The control library: header-only, heap-free, no exceptions and no I/O, templated on the scalar
# (double in the simulator, float on the firmware). Both the simulator's controllers and the
# firmware's control cycle are built from it, so what is simulated is what flies.
add_library(bicopter_control INTERFACE)
add_library(bicopter::control ALIAS bicopter_control)
target_include_directories(bicopter_control INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_features(bicopter_control INTERFACE cxx_std_17)
target_link_libraries(bicopter_control INTERFACE tsk::tsk)
