# `bicopter station` on input it cannot use: the exit code and the message of each case.
#   cmake -DEXE=bicopter -DDIR=scratch -P station_bad_input.cmake
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}/empty_run")
file(WRITE "${DIR}/not_a_dir" "")
set(cases
  "2|${DIR}/missing|${DIR}/missing:1:1: error: no such run or CSV file"
  "2|${DIR}/empty_run|${DIR}/empty_run:1:1: error: no trace.csv in this run directory"
  "2|--record-dir=${DIR}/not_a_dir|not_a_dir:1:1: error: the recording directory is not a directory"
  "1|--port=/nonexistent/bicopter-port|cannot open /nonexistent/bicopter-port: No such file or directory"
  "1|--sil,--sil-program=/nonexistent/bicopter-sil|cannot run /nonexistent/bicopter-sil")
foreach(c IN LISTS cases)
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 want)
  list(GET parts 1 args)
  list(GET parts 2 text)
  string(REPLACE "," ";" args "${args}")
  execute_process(COMMAND "${EXE}" station --http-port 0 ${args}
                  RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 20)
  if(NOT code EQUAL want)
    message(FATAL_ERROR "station ${args}: exit code ${code}, expected ${want} (stderr: ${err})")
  endif()
  string(FIND "${err}" "${text}" at)
  if(at LESS 0)
    message(FATAL_ERROR "station ${args}: expected \"${text}\" on stderr, got: ${err}")
  endif()
  if(out MATCHES "token")
    message(FATAL_ERROR "station ${args}: started serving (${out})")
  endif()
endforeach()
file(REMOVE_RECURSE "${DIR}")
