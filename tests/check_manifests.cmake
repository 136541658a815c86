# Every manifest (Arduino, PlatformIO, ESP-IDF) carries the version of src/tsk/version.hpp.
# Run as: cmake -DSOURCE_DIR=<repo> -P check_manifests.cmake
file(STRINGS "${SOURCE_DIR}/src/tsk/version.hpp" line REGEX "#define TSK_VERSION_STRING")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" version "${line}")

file(STRINGS "${SOURCE_DIR}/library.properties" arduino REGEX "^version=")
file(READ "${SOURCE_DIR}/library.json" platformio)
string(JSON platformio_version GET "${platformio}" version)
file(STRINGS "${SOURCE_DIR}/idf_component.yml" idf REGEX "^version:")

set(found "arduino=${arduino};platformio=${platformio_version};idf=${idf}")
if(NOT arduino STREQUAL "version=${version}" OR NOT platformio_version STREQUAL version
   OR NOT idf STREQUAL "version: \"${version}\"")
  message(FATAL_ERROR "manifest versions differ from version.hpp (${version}): ${found}")
endif()
message(STATUS "manifests at version ${version}")
