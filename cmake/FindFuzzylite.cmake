# FindFuzzylite — fuzzylite 6.0 (Debian: libfuzzylite-dev), as the imported target
# fuzzylite::fuzzylite. Only tests and benchmarks use it: the tsk library never depends on it.
# pkg-config first, then a plain search; an imported target makes its include directories
# SYSTEM, so the project's -Werror warnings never fire on fuzzylite's headers.
include(FindPackageHandleStandardArgs)

find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PC_FUZZYLITE QUIET fuzzylite)
endif()
find_path(Fuzzylite_INCLUDE_DIR fl/Headers.h HINTS ${PC_FUZZYLITE_INCLUDE_DIRS})
find_library(Fuzzylite_LIBRARY fuzzylite HINTS ${PC_FUZZYLITE_LIBRARY_DIRS})
find_package_handle_standard_args(Fuzzylite REQUIRED_VARS Fuzzylite_LIBRARY Fuzzylite_INCLUDE_DIR)

if(Fuzzylite_FOUND AND NOT TARGET fuzzylite::fuzzylite)
  add_library(fuzzylite::fuzzylite UNKNOWN IMPORTED)
  set_target_properties(fuzzylite::fuzzylite PROPERTIES
    IMPORTED_LOCATION "${Fuzzylite_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${Fuzzylite_INCLUDE_DIR}")
endif()
