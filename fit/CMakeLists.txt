# bicopter_fit: the one fitting layer. Parameters searched on [0, 1] over their prior ranges by
# NLopt (the tuner, bench identification), least squares over a residual vector (NLopt, or
# Levenberg–Marquardt when the residuals are smooth: the learner), linear least squares, and the
# uncertainties and identifiability from the Jacobian at the optimum (Eigen). NLopt comes
# through pkg-config: Debian ships two CMake packages both named NLopt (C and C++ library).
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(bicopter_fit STATIC
  src/parameter.cpp
  src/minimise.cpp
  src/least_squares.cpp
  src/uncertainty.cpp
  src/linear_least_squares.cpp
  src/levenberg_marquardt.cpp)
add_library(bicopter::fit ALIAS bicopter_fit)
target_include_directories(bicopter_fit PUBLIC include)
target_link_libraries(bicopter_fit PRIVATE PkgConfig::NLOPT Eigen3::Eigen project_warnings)
