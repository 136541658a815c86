# Runs `bicopter rig --port <missing device>` and requires exit code 1 and a clear message.
execute_process(COMMAND "${EXE}" rig --port /nonexistent/bicopter-port --duration 1
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT code EQUAL 1)
  message(FATAL_ERROR "exit code ${code}, expected 1 (stderr: ${err})")
endif()
if(NOT err MATCHES "cannot open /nonexistent/bicopter-port: No such file or directory")
  message(FATAL_ERROR "unexpected message: ${err}")
endif()
