# Headers that many files of one target include, parsed once per target instead of once per file:
# GoogleTest in the test executables, CLI11 in the program. Compilation is most of CI's time.
# Off under a compiler cache by default: ccache does not cache a compilation that uses a
# precompiled header (unless told to with sloppiness=pch_defines,time_macros), and its warm cache
# saves more than the header does.
set(_pch_default ON)
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(_pch_default OFF)
endif()
option(BICOPTER_PCH "Precompile the headers shared by the files of large targets" ${_pch_default})

# Below this many sources, building the header costs about what it saves (gcc -O2: GoogleTest's
# takes 4.2 s of CPU to precompile and saves 1.1 s in each file; CLI11's 6.7 s and 1.5 s).
set(BICOPTER_PCH_MIN_SOURCES 5)

# bicopter_precompile(target header...): the headers, precompiled for target when it is large.
function(bicopter_precompile target)
  get_target_property(_sources ${target} SOURCES)
  list(FILTER _sources INCLUDE REGEX "\\.cpp$")
  list(LENGTH _sources _count)
  if(BICOPTER_PCH AND _count GREATER_EQUAL BICOPTER_PCH_MIN_SOURCES)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# bicopter_precompile_gtest(dir): GoogleTest for every executable below dir that links it.
function(bicopter_precompile_gtest dir)
  get_property(_targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(_t IN LISTS _targets)
    get_target_property(_type ${_t} TYPE)
    get_target_property(_links ${_t} LINK_LIBRARIES)
    if(_type STREQUAL "EXECUTABLE" AND _links MATCHES "GTest::")
      bicopter_precompile(${_t} <gtest/gtest.h>)
    endif()
  endforeach()
  get_property(_subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(_d IN LISTS _subdirs)
    bicopter_precompile_gtest(${_d})
  endforeach()
endfunction()
