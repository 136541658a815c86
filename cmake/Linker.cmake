# The linker: mold when the compiler can use it (scripts/install-deps.sh installs it), else the
# system's. The test executables each link GoogleTest and most of the project's libraries; GNU
# ld spends seconds of CPU on each of them, mold a fraction of that.
include(CheckLinkerFlag)
set(BICOPTER_LINKER "auto" CACHE STRING "Linker for -fuse-ld= (auto: mold if usable; empty: the default)")
if(BICOPTER_LINKER STREQUAL "auto")
  check_linker_flag(CXX "-fuse-ld=mold" BICOPTER_HAVE_MOLD)
  if(BICOPTER_HAVE_MOLD)
    add_link_options(-fuse-ld=mold)
  endif()
elseif(BICOPTER_LINKER)
  add_link_options(-fuse-ld=${BICOPTER_LINKER})
endif()
