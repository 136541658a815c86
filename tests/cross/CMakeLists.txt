# Cross-compile checks: the Cortex-M4F float controller, and (host part, nofpu/) the RV32IMC
# and Cortex-M0 float against Q16.16 measurements.
#
# Included twice:
#  * cross build (the arm-cm4 preset, or check_cm4.sh; the root CMakeLists adds only this
#    directory): builds paper_controller_cm4.elf, the float paper-shaped controller linked as
#    bare-metal firmware;
#  * host build (from tests/): registers the CTest tests that drive that cross build.

if(CMAKE_CROSSCOMPILING)
  # The root returns before including the warnings module when cross-compiling.
  if(NOT TARGET project_warnings)
    include("${PROJECT_SOURCE_DIR}/cmake/ProjectWarnings.cmake")
  endif()

  add_executable(paper_controller_cm4 paper_controller_cm4.cpp)
  set_target_properties(paper_controller_cm4 PROPERTIES
    SUFFIX ".elf"
    CXX_STANDARD 17
    CXX_STANDARD_REQUIRED ON
    CXX_EXTENSIONS OFF)
  target_link_libraries(paper_controller_cm4 PRIVATE tsk::tsk project_warnings)
  target_include_directories(paper_controller_cm4 PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
  target_link_options(paper_controller_cm4 PRIVATE
    "-Wl,-Map=$<TARGET_FILE_DIR:paper_controller_cm4>/paper_controller_cm4.map")
  return()
endif()

# ---- host -----------------------------------------------------------------------------------

# Cross-compiles paper_controller_cm4 (MinSizeRel, like the arm-cm4 preset) into
# <build>/cm4 and fails on heap, exception or double-precision symbols in the image. Fails,
# rather than skips, when arm-none-eabi-g++ is not installed.
add_test(NAME cross.cm4_symbols
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_cm4.sh" "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/cm4")
set_tests_properties(cross.cm4_symbols PROPERTIES
  LABELS cross
  TIMEOUT 600
  ENVIRONMENT "CMAKE=${CMAKE_COMMAND}")

# The paper-shaped controller on FPU-less targets, soft-float float against tsk::q16_16
# (nofpu/measure.sh): builds for RV32IMC and Cortex-M0, runs both under QEMU, checks the
# outputs against double with check_outputs, the fixed-point image for floating-point symbols,
# and the instruction, code and RAM budgets. Each takes a few seconds.
add_executable(nofpu_check_outputs nofpu/check_outputs.cpp)
target_link_libraries(nofpu_check_outputs PRIVATE tsk::tsk project_warnings)
target_include_directories(nofpu_check_outputs PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
foreach(target rv32imc cm0)
  add_test(NAME cross.${target}_fixed_point
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/nofpu/measure.sh" ${target}
                   "${CMAKE_BINARY_DIR}/nofpu-${target}" $<TARGET_FILE:nofpu_check_outputs>)
  set_tests_properties(cross.${target}_fixed_point PROPERTIES LABELS cross TIMEOUT 300)
endforeach()
