# `bicopter design` end to end: writes the model and the figures; bad input exits 2, prints
# file:line:col and leaves an existing model untouched.
include("${CMAKE_CURRENT_LIST_DIR}/../cmake/expect_run.cmake")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(model "${WORK_DIR}/paper.toml")

expect_run(EXIT 0 COMMAND "${BICOPTER}" design "${SOURCE_DIR}/models/paper_tsk.design.toml"
                          --out "${model}" --figures "${WORK_DIR}/fig")
if(NOT expect_run_out MATCHES "least squares +RMS gap")
  message(FATAL_ERROR "no gap report in: ${expect_run_out}")
endif()
foreach(f membership.svg membership.png curve_rotor1.svg curve_rotor2.svg curves.csv)
  if(NOT EXISTS "${WORK_DIR}/fig/${f}")
    message(FATAL_ERROR "figure ${f} missing")
  endif()
endforeach()
file(READ "${model}" good)
file(READ "${SOURCE_DIR}/models/paper_tsk.toml" shipped)
string(REPLACE "${SOURCE_DIR}/" "" good_rel "${good}")
if(NOT good_rel STREQUAL shipped)
  message(FATAL_ERROR "models/paper_tsk.toml differs from the design tool's output: "
                      "run bicopter design models/paper_tsk.design.toml --out models/paper_tsk.toml")
endif()

file(WRITE "${WORK_DIR}/bad.toml" "[[term]]\nname = \"N\"\nshape = \"left_shoulder\"\n"
     "points_deg = [-1.0, 0.0]\n[rotor1]\ncurve = [[1.0, 0.0], [0.5, 1.0]]\n")
expect_run(EXIT 2 STDERR "bad.toml:6:22: error: curve: error_deg must increase"
           COMMAND "${BICOPTER}" design "${WORK_DIR}/bad.toml" --out "${model}")
file(READ "${model}" after)
if(NOT after STREQUAL good)
  message(FATAL_ERROR "a failed design changed the existing model")
endif()

# The firmware's default model is generated from the same design, in floating and fixed point:
# the shipped headers must be what the design tool writes.
function(expect_shipped_header name)  # ARGN: extra design options
  set(shipped "firmware/core/models/${name}")
  expect_run(EXIT 0 WORKING_DIRECTORY "${SOURCE_DIR}"
             COMMAND "${BICOPTER}" design models/paper_tsk.design.toml
                     --out "${WORK_DIR}/${name}.toml" --firmware-header "${WORK_DIR}/${name}" ${ARGN})
  file(READ "${WORK_DIR}/${name}" header)
  string(REPLACE "${WORK_DIR}/${name}" "${shipped}" header "${header}")
  file(READ "${SOURCE_DIR}/${shipped}" shipped_header)
  if(NOT header STREQUAL shipped_header)
    string(JOIN " " options ${ARGN})
    message(FATAL_ERROR "${shipped} is stale: regenerate it with bicopter design "
                        "models/paper_tsk.design.toml --out models/paper_tsk.toml "
                        "--firmware-header ${shipped} ${options}")
  endif()
endfunction()
expect_shipped_header(paper_tsk_model.hpp)
expect_shipped_header(paper_tsk_q16_model.hpp --scalar q16_16)

# The two-input design writes its FLL model and its profile; the shipped ones must be its output
# (run where the shipped paths are the same relative paths).
file(MAKE_DIRECTORY "${WORK_DIR}/tsk2/models" "${WORK_DIR}/tsk2/controllers")
file(COPY "${SOURCE_DIR}/models/tsk2.design.toml" DESTINATION "${WORK_DIR}/tsk2/models")
expect_run(EXIT 0 WORKING_DIRECTORY "${WORK_DIR}/tsk2"
           COMMAND "${BICOPTER}" design models/tsk2.design.toml --out models/tsk2.fll
                   --profile controllers/tsk2.toml)
if(NOT expect_run_out MATCHES "7 x 5 terms on e and de")
  message(FATAL_ERROR "no two-input report in: ${expect_run_out}")
endif()
foreach(f models/tsk2.fll controllers/tsk2.toml)
  file(READ "${WORK_DIR}/tsk2/${f}" written)
  file(READ "${SOURCE_DIR}/${f}" shipped)
  if(NOT written STREQUAL shipped)
    message(FATAL_ERROR "${f} is stale: regenerate it with bicopter design "
                        "models/tsk2.design.toml --out models/tsk2.fll --profile controllers/tsk2.toml")
  endif()
endforeach()
expect_run(EXIT 2 STDERR "a two-input design writes an FLL or FIS model"
           COMMAND "${BICOPTER}" design "${SOURCE_DIR}/models/tsk2.design.toml"
                   --out "${WORK_DIR}/tsk2/m.toml")
