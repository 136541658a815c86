# bicopter_tune: tunes any controller's scenario keys by minimising a stated cost over
# scenarios with NLopt (Debian libnlopt-cxx-dev; found through pkg-config, because Debian ships
# two CMake packages both named NLopt, for the C and the C++ library).
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)

add_library(bicopter_tune STATIC
  src/spec.cpp
  src/evaluate.cpp
  src/optimise.cpp
  src/profile.cpp)
add_library(bicopter::tune ALIAS bicopter_tune)
target_include_directories(bicopter_tune PUBLIC include)
target_link_libraries(bicopter_tune PUBLIC bicopter::sim PRIVATE PkgConfig::NLOPT project_warnings)
