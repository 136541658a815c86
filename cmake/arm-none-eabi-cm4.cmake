# Toolchain: bare-metal Cortex-M4F (ARMv7E-M, single-precision FPU, hard-float ABI) with
# arm-none-eabi-gcc and newlib-nano. Used by the arm-cm4 preset and tests/cross/check_cm4.sh.
#   cmake -S . -B build/arm-cm4 -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi-cm4.cmake
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(_cm4_prefix arm-none-eabi-)
find_program(CMAKE_C_COMPILER ${_cm4_prefix}gcc)
find_program(CMAKE_CXX_COMPILER ${_cm4_prefix}g++)
if(NOT CMAKE_CXX_COMPILER)
  message(FATAL_ERROR "arm-none-eabi-g++ not found: install gcc-arm-none-eabi, "
                      "libnewlib-arm-none-eabi and libstdc++-arm-none-eabi-newlib")
endif()
set(CMAKE_ASM_COMPILER ${CMAKE_C_COMPILER})
find_program(CMAKE_OBJCOPY ${_cm4_prefix}objcopy)
find_program(CMAKE_SIZE ${_cm4_prefix}size)
find_program(CMAKE_NM ${_cm4_prefix}nm)

# Compiler checks build a static library: a bare-metal executable needs startup code first.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(_cm4_arch "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(_cm4_common "${_cm4_arch} -ffunction-sections -fdata-sections")
set(CMAKE_C_FLAGS_INIT "${_cm4_common}")
set(CMAKE_CXX_FLAGS_INIT "${_cm4_common} -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${_cm4_arch}")
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "${_cm4_arch} --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections")

# Search headers and libraries in the target environment only, programs on the host.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
