# The user's path to find_package(tsk): configure the repository with only the library (no
# dependencies needed), install it into a fresh prefix, then configure, build and run the
# consumer project in this folder against that prefix alone.
# Run as: cmake -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -DGENERATOR=<generator>
#               -DCXX_COMPILER=<compiler> -P run.cmake
foreach(var SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run.cmake needs -D${var}=...")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
set(compiler "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")

execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/library"
                        -G "${GENERATOR}" "${compiler}" -DBICOPTER_LIBRARY_ONLY=ON
                        COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${WORK_DIR}/library" --prefix "${prefix}"
                COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/tests/find_package"
                        -B "${WORK_DIR}/consumer" -G "${GENERATOR}" "${compiler}"
                        -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}"
                        COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}/consumer"
                COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${WORK_DIR}/consumer/tsk_consumer" COMMAND_ERROR_IS_FATAL ANY)
