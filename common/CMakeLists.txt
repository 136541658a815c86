# bicopter::input_file: the bounded reader of input files, header-only, shared by the
# simulator and the interop libraries (neither depends on the other).
add_library(bicopter_input_file INTERFACE)
add_library(bicopter::input_file ALIAS bicopter_input_file)
target_include_directories(bicopter_input_file INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(bicopter_input_file INTERFACE cxx_std_17)
