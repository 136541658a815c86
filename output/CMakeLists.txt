# bicopter_output: how every command puts its results on disk (directories and files replaced in
# one atomic step, only over what the program wrote), how it runs tools (gnuplot) without a
# shell, and how SIGINT/SIGTERM/SIGHUP stop it without leaving temporaries. POSIX (Linux) only;
# the lowest desktop library, so interop, sim, design, tune and the apps all use it.
find_package(Threads REQUIRED)

add_library(bicopter_output STATIC
  src/interrupt.cpp
  src/location.cpp
  src/directory_output.cpp
  src/file_output.cpp
  src/tool.cpp
  src/gnuplot.cpp
  src/text.cpp)
add_library(bicopter::output ALIAS bicopter_output)
target_include_directories(bicopter_output PUBLIC include)
target_compile_features(bicopter_output PUBLIC cxx_std_17)
target_link_libraries(bicopter_output PUBLIC Threads::Threads PRIVATE project_warnings)
