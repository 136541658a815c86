# `bicopter firmware PROFILE --out DIR` end to end: a profile the firmware flies is written as
# its data, on its tuned bench and over the model `reproduce` flies there; one it cannot fly
# exits 2 with file:line:col at the key that makes it so and writes nothing; a directory the
# program did not write is never replaced.
include("${CMAKE_CURRENT_LIST_DIR}/../cmake/expect_run.cmake")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

expect_run(EXIT 0 COMMAND "${BICOPTER}" firmware "${SOURCE_DIR}/controllers/tsk_tuned.toml"
                          --out "${WORK_DIR}/tuned" --quiet)
foreach(f tsk_tuned_model.hpp tsk_tuned_profile.hpp firmware_profile.hpp)
  if(NOT EXISTS "${WORK_DIR}/tuned/${f}")
    message(FATAL_ERROR "bicopter firmware wrote no ${f}")
  endif()
endforeach()
file(READ "${WORK_DIR}/tuned/tsk_tuned_profile.hpp" profile)
if(NOT profile MATCHES "\\{\"ctrl\", 0\\.0f\\}")
  message(FATAL_ERROR "the tuned TSK's profile does not select the TSK law:\n${profile}")
endif()
if(profile MATCHES "tsk_ff_")
  message(FATAL_ERROR "a profile without a feedforward wrote its weights:\n${profile}")
endif()
# A profile with the reference feedforward: its weights, drawn on the bench given, as the
# firmware's tsk_ff_* parameters (positive rate and acceleration weights on paper_rig).
expect_run(EXIT 0 COMMAND "${BICOPTER}" firmware "${SOURCE_DIR}/controllers/paper_rig/improved_tsk.toml"
                          --bench "${SOURCE_DIR}/benches/paper_rig.toml" --out "${WORK_DIR}/ff" --quiet)
file(READ "${WORK_DIR}/ff/improved_tsk_profile.hpp" ff)
foreach(name tsk_ff_angle tsk_ff_rate tsk_ff_accel)
  if(NOT ff MATCHES "\\{\"${name}\", 0\\.[0-9]+f\\}")
    message(FATAL_ERROR "the feedforward profile has no positive ${name}:\n${ff}")
  endif()
endforeach()
if(NOT ff MATCHES "--bench")
  message(FATAL_ERROR "the profile's provenance does not name the bench:\n${ff}")
endif()
# The bench defaults to the one the profile's `bicopter tune` header records: without --bench,
# the paper_rig profile is written as with it (the same data; only the command lines differ).
expect_run(EXIT 0 COMMAND "${BICOPTER}" firmware "${SOURCE_DIR}/controllers/paper_rig/improved_tsk.toml"
                          --out "${WORK_DIR}/ff_default" --quiet)
foreach(f improved_tsk_model.hpp improved_tsk_profile.hpp)
  file(STRINGS "${WORK_DIR}/ff/${f}" given REGEX "^[^/]")
  file(STRINGS "${WORK_DIR}/ff_default/${f}" defaulted REGEX "^[^/]")
  if(NOT given STREQUAL defaulted)
    message(FATAL_ERROR "without --bench, ${f} is not the one for the bench the profile was tuned on")
  endif()
endforeach()
file(READ "${WORK_DIR}/ff_default/improved_tsk_profile.hpp" ff_default)
if(NOT ff_default MATCHES "on the paper_rig bench \\([^)]*benches/paper_rig\\.toml\\)"
   OR NOT ff_default MATCHES "as designed for the paper_rig bench [^\n]* from [^\n]*models/paper_tsk\\.design\\.toml")
  message(FATAL_ERROR "the profile's provenance does not name its bench and model design:\n${ff_default}")
endif()

# What the firmware flies is what `reproduce` flies: a profile tuned over the model designed
# for its bench (`[tune] design_for_bench`) is written over that model. The same profile over
# the model file `reproduce` writes for the bench must give the same consequents, bit for bit.
expect_run(EXIT 0 COMMAND "${BICOPTER}" reproduce --root "${SOURCE_DIR}"
                          --controller "${SOURCE_DIR}/controllers/improved_tsk.toml"
                          --bench "${SOURCE_DIR}/benches/paper_rig.toml" --experiments step_10
                          --out "${WORK_DIR}/reproduced" --quiet)
file(READ "${SOURCE_DIR}/controllers/paper_rig/improved_tsk.toml" body)
string(REGEX REPLACE "#[^\n]*" "" body "${body}")  # its header: a profile no tuning wrote
string(REPLACE "../../models/paper_tsk.toml" "${WORK_DIR}/reproduced/models/paper_rig_improved_tsk.toml"
       over_reproduced "${body}")
if(over_reproduced STREQUAL body)
  message(FATAL_ERROR "the paper_rig profile no longer names models/paper_tsk.toml")
endif()
file(WRITE "${WORK_DIR}/over_reproduced/improved_tsk.toml" "${over_reproduced}")
expect_run(EXIT 0 COMMAND "${BICOPTER}" firmware "${WORK_DIR}/over_reproduced/improved_tsk.toml"
                          --bench "${SOURCE_DIR}/benches/paper_rig.toml"
                          --out "${WORK_DIR}/ff_reproduced" --quiet)
file(STRINGS "${WORK_DIR}/ff_default/improved_tsk_model.hpp" exported REGEX "\\{\\{")
file(STRINGS "${WORK_DIR}/ff_reproduced/improved_tsk_model.hpp" reproduced REGEX "\\{\\{")
list(LENGTH exported rules)
if(NOT rules EQUAL 15 OR NOT exported STREQUAL reproduced)
  message(FATAL_ERROR "the exported consequents are not those of the model `reproduce` flies on "
                      "paper_rig:\n${exported}\nreproduce:\n${reproduced}")
endif()

# A bench given that is not the one the profile was tuned on is flown as told, with a note.
expect_run(EXIT 0 STDERR "improved_tsk.toml was tuned on benches/paper_rig.toml; its tuned terms are that bench's, flown on the reference bench"
           COMMAND "${BICOPTER}" firmware "${SOURCE_DIR}/controllers/paper_rig/improved_tsk.toml"
                   --bench "${SOURCE_DIR}/benches/reference.toml" --out "${WORK_DIR}/ff_elsewhere" --quiet)
file(STRINGS "${WORK_DIR}/ff_elsewhere/improved_tsk_model.hpp" elsewhere REGEX "\\{\\{")
if(elsewhere STREQUAL exported)
  message(FATAL_ERROR "on the reference bench the profile flies paper_rig's model design")
endif()

# Its own output is replaced.
expect_run(EXIT 0 COMMAND "${BICOPTER}" firmware "${SOURCE_DIR}/controllers/pid.toml"
                          --out "${WORK_DIR}/tuned" --quiet)
if(EXISTS "${WORK_DIR}/tuned/tsk_tuned_model.hpp" OR NOT EXISTS "${WORK_DIR}/tuned/pid_profile.hpp")
  message(FATAL_ERROR "the second export did not replace the first")
endif()

# WORK_DIR/NAME is refused with MESSAGE on stderr, exit code 2, and nothing is written.
function(expect_refused name message)
  expect_run(EXIT 2 STDERR "${message}"
             COMMAND "${BICOPTER}" firmware "${WORK_DIR}/${name}" --out "${WORK_DIR}/refused")
  if(EXISTS "${WORK_DIR}/refused")
    message(FATAL_ERROR "a refused profile (${name}) wrote ${WORK_DIR}/refused")
  endif()
endfunction()

# Profiles the firmware cannot fly: (file name, profile text, expected message).
file(WRITE "${WORK_DIR}/three_terms.toml"
     "[model]\nname = \"three\"\ninput_range_deg = [-30.0, 30.0]\n"
     "[[rule]]\nname = \"N\"\nshape = \"left_shoulder\"\npoints_deg = [-1.0, 0.0]\n"
     "rotor1 = { offset_pct = 40, error_pct_per_deg = 5 }\n"
     "rotor2 = { offset_pct = 60, error_pct_per_deg = -5 }\n"
     "[[rule]]\nname = \"Z\"\nshape = \"triangle\"\npoints_deg = [-1.0, 0.0, 1.0]\n"
     "rotor1 = { offset_pct = 50, error_pct_per_deg = 5 }\n"
     "rotor2 = { offset_pct = 50, error_pct_per_deg = -5 }\n"
     "[[rule]]\nname = \"P\"\nshape = \"right_shoulder\"\npoints_deg = [0.0, 1.0]\n"
     "rotor1 = { offset_pct = 60, error_pct_per_deg = 5 }\n"
     "rotor2 = { offset_pct = 40, error_pct_per_deg = -5 }\n")
set(cases
    "lqr.toml|[controller]\nkind = \"lqr\"\n|lqr.toml:2:8: error: controller.kind = \"lqr\": the firmware's state-feedback law"
    "few_terms.toml|[controller]\nkind = \"tsk\"\nmodel = \"three_terms.toml\"\n|few_terms.toml:3:9: error: controller.model is not in the firmware's layout"
    "hot_pid.toml|[controller]\nkind = \"pid\"\n[controller.pid]\nkp_us_per_deg = 150.0\n|hot_pid.toml:2:8: error: controller.kind gives the firmware's parameter kp 150, outside its range [0, 100]")
foreach(c IN LISTS cases)
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 name)
  list(GET parts 1 text)
  list(GET parts 2 message)
  string(REPLACE "\\n" "\n" text "${text}")
  file(WRITE "${WORK_DIR}/${name}" "${text}")
  expect_refused("${name}" "${message}")
endforeach()
# A tuned bench that cannot be found: an error at the header's bench line.
file(READ "${SOURCE_DIR}/controllers/paper_rig/improved_tsk.toml" lost)
string(REPLACE "# bench:     benches/paper_rig.toml" "# bench:     benches/lost_rig.toml" lost "${lost}")
file(WRITE "${WORK_DIR}/lost_bench.toml" "${lost}")
expect_refused(lost_bench.toml "lost_bench.toml:5:1: error: the profile was tuned on the bench benches/lost_rig.toml, which is neither in the working directory nor above the profile; name it with --bench")

# A directory the program did not write is left as it is.
file(WRITE "${WORK_DIR}/mine/notes.txt" "my notes\n")
expect_run(EXIT 2 COMMAND "${BICOPTER}" firmware "${SOURCE_DIR}/controllers/pid.toml"
                          --out "${WORK_DIR}/mine")
file(READ "${WORK_DIR}/mine/notes.txt" notes)
if(NOT notes STREQUAL "my notes\n" OR EXISTS "${WORK_DIR}/mine/pid_profile.hpp")
  message(FATAL_ERROR "bicopter firmware touched a directory it did not write")
endif()
