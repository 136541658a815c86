# Strict warnings, as errors, for the project's own targets only (never for dependencies).
add_library(project_warnings INTERFACE)
target_compile_options(project_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Werror
  -Wshadow -Wconversion -Wdouble-promotion -Wold-style-cast -Wcast-align
  -Wnon-virtual-dtor -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)
# clang's -Wconversion also checks signedness, which gcc's does not in C++: clang holds the code to
# gcc's set, except targets with BICOPTER_SIGN_CONVERSION (fuzz/CMakeLists.txt: what the fuzz
# targets compile, which clang has always built with the check).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(project_warnings INTERFACE
    $<$<NOT:$<BOOL:$<TARGET_PROPERTY:BICOPTER_SIGN_CONVERSION>>>:-Wno-sign-conversion>)
endif()
