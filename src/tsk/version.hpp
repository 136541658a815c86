// tsk/version.hpp — the library version; CMake and the manifests read it from here.
#ifndef TSK_VERSION_HPP
#define TSK_VERSION_HPP

#define TSK_VERSION_MAJOR 0
#define TSK_VERSION_MINOR 1
#define TSK_VERSION_PATCH 0
#define TSK_VERSION_STRING "0.1.0"

#endif  // TSK_VERSION_HPP
