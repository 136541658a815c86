# `bicopter design` end to end: writes the model and the figures; bad input exits 2, prints
# file:line:col and leaves an existing model untouched.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(model "${WORK_DIR}/paper.toml")

execute_process(COMMAND "${BICOPTER}" design "${SOURCE_DIR}/models/paper_tsk.design.toml"
                        --out "${model}" --figures "${WORK_DIR}/fig"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "design failed (${rc}): ${out}${err}")
endif()
if(NOT out MATCHES "least squares +RMS gap")
  message(FATAL_ERROR "no gap report in: ${out}")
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
execute_process(COMMAND "${BICOPTER}" design "${WORK_DIR}/bad.toml" --out "${model}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "bad design: expected exit 2, got ${rc}")
endif()
if(NOT err MATCHES "bad.toml:6:22: error: curve: error_deg must increase")
  message(FATAL_ERROR "unexpected diagnostics: ${err}")
endif()
file(READ "${model}" after)
if(NOT after STREQUAL good)
  message(FATAL_ERROR "a failed design changed the existing model")
endif()

# The firmware's default model is generated from the same design.
execute_process(COMMAND "${BICOPTER}" design models/paper_tsk.design.toml
                        --out "${WORK_DIR}/again.toml"
                        --firmware-header "${WORK_DIR}/paper_tsk_model.hpp"
                WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "design --firmware-header failed (${rc}): ${err}")
endif()
file(READ "${WORK_DIR}/paper_tsk_model.hpp" header)
file(READ "${SOURCE_DIR}/firmware/core/models/paper_tsk_model.hpp" shipped_header)
string(REPLACE "${WORK_DIR}/paper_tsk_model.hpp" "firmware/core/models/paper_tsk_model.hpp"
       header "${header}")
if(NOT header STREQUAL shipped_header)
  message(FATAL_ERROR "firmware/core/models/paper_tsk_model.hpp is stale: regenerate it with "
                      "bicopter design models/paper_tsk.design.toml --out models/paper_tsk.toml "
                      "--firmware-header firmware/core/models/paper_tsk_model.hpp")
endif()

# ... and its fixed-point form, for targets without an FPU.
execute_process(COMMAND "${BICOPTER}" design models/paper_tsk.design.toml
                        --out "${WORK_DIR}/again_q16.toml"
                        --firmware-header "${WORK_DIR}/paper_tsk_q16_model.hpp" --scalar q16_16
                WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "design --firmware-header --scalar q16_16 failed (${rc}): ${err}")
endif()
file(READ "${WORK_DIR}/paper_tsk_q16_model.hpp" header)
file(READ "${SOURCE_DIR}/firmware/core/models/paper_tsk_q16_model.hpp" shipped_header)
string(REPLACE "${WORK_DIR}/paper_tsk_q16_model.hpp" "firmware/core/models/paper_tsk_q16_model.hpp"
       header "${header}")
if(NOT header STREQUAL shipped_header)
  message(FATAL_ERROR "firmware/core/models/paper_tsk_q16_model.hpp is stale: regenerate it "
                      "with bicopter design models/paper_tsk.design.toml --out "
                      "models/paper_tsk.toml --firmware-header "
                      "firmware/core/models/paper_tsk_q16_model.hpp --scalar q16_16")
endif()
