# A project that uses an installed tsk the way a CMake user would: find_package and tsk::tsk.
# Configured and built by tests/find_package/run.cmake against a temporary install prefix.
cmake_minimum_required(VERSION 3.16)
project(tsk_consumer LANGUAGES CXX)

find_package(tsk 0.1 REQUIRED CONFIG)

add_executable(tsk_consumer main.cpp)
target_link_libraries(tsk_consumer PRIVATE tsk::tsk)
# The package's version (tskConfigVersion.cmake) must be the header's; main.cpp compares them.
target_compile_definitions(tsk_consumer PRIVATE TSK_PACKAGE_VERSION="${tsk_VERSION}")
