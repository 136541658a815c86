# bicopter::input_file: the bounded reader of input files, header-only, shared by the
# simulator and the interop libraries (neither depends on the other).
add_library(bicopter_input_file INTERFACE)
add_library(bicopter::input_file ALIAS bicopter_input_file)
target_include_directories(bicopter_input_file INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(bicopter_input_file INTERFACE cxx_std_17)

# bicopter::diagnostic: the one diagnostic type (file:line:col + message), its capped list and
# the InputError every reader throws.
add_library(bicopter_diagnostic STATIC src/diagnostic.cpp)
add_library(bicopter::diagnostic ALIAS bicopter_diagnostic)
target_include_directories(bicopter_diagnostic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(bicopter_diagnostic PUBLIC cxx_std_17)
target_link_libraries(bicopter_diagnostic PRIVATE project_warnings)
