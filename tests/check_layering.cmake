# The include layering of the production code, checked on the sources:
#   * no production file includes anything from tests/ (the test support headers included);
#   * control/ and src/tsk include no firmware, simulator or desktop code;
#   * firmware/link includes neither firmware/drivers nor firmware/core, and firmware/drivers
#     does not include firmware/core (the core composes the drivers, not the other way round).
# Run as: cmake -DSOURCE_DIR=<repo> -P check_layering.cmake
set(test_headers "")
file(GLOB support RELATIVE "${SOURCE_DIR}/tests/support" "${SOURCE_DIR}/tests/support/*.hpp")
foreach(h ${support})
  string(REPLACE "." "\\." h "${h}")
  list(APPEND test_headers "${h}")
endforeach()
list(JOIN test_headers "|" test_headers)

# Each rule: folders (relative to the repository), a forbidden include pattern, the reason.
set(rules
  "apps:common:control:design:firmware:interop:learn:output:report:sim:src:tune"
  "#include \"([^\"]*/)?(tests/[^\"]*|${test_headers})\""
  "production code includes a test file"
  "control:src"
  "#include \"(\\.\\./)*(core|drivers|link|sil|sim|interop|design|tune|report|bicopter)/"
  "the embedded libraries include application code"
  "firmware/link"
  "#include \"(\\.\\./)*(core|drivers)/"
  "the link codec includes the layers above it"
  "firmware/drivers"
  "#include \"(\\.\\./)*core/"
  "a driver includes the core")

set(found "")
list(LENGTH rules count)
set(i 0)
while(i LESS count)
  list(GET rules ${i} dirs)
  math(EXPR j "${i} + 1")
  math(EXPR k "${i} + 2")
  list(GET rules ${j} pattern)
  list(GET rules ${k} meaning)
  string(REPLACE ":" ";" dirs "${dirs}")
  foreach(dir ${dirs})
    file(GLOB_RECURSE files LIST_DIRECTORIES false "${SOURCE_DIR}/${dir}/*.hpp"
         "${SOURCE_DIR}/${dir}/*.cpp" "${SOURCE_DIR}/${dir}/*.h")
    foreach(file ${files})
      file(STRINGS "${file}" lines REGEX "${pattern}")
      foreach(line IN LISTS lines)
        file(RELATIVE_PATH rel "${SOURCE_DIR}" "${file}")
        string(APPEND found "\n${rel}: ${meaning}: ${line}")
      endforeach()
    endforeach()
  endforeach()
  math(EXPR i "${i} + 3")
endwhile()

if(found)
  message(FATAL_ERROR "layering broken:${found}")
endif()
