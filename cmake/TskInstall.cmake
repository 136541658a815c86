# Installs the header-only library as the CMake package `tsk`: headers under include/tsk (and
# include/tsk.hpp), the exported target tsk::tsk, tskConfig.cmake and tskConfigVersion.cmake.
# Consumers: find_package(tsk 0.1 REQUIRED) then target_link_libraries(app PRIVATE tsk::tsk).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TSK_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/tsk" CACHE STRING
    "Where tskConfig.cmake is installed, relative to the prefix")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/src/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
        COMPONENT tsk FILES_MATCHING PATTERN "*.hpp")
install(TARGETS tsk EXPORT tskTargets COMPONENT tsk INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(EXPORT tskTargets NAMESPACE tsk:: DESTINATION "${TSK_INSTALL_CMAKEDIR}" COMPONENT tsk)

configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/tskConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/tskConfig.cmake" INSTALL_DESTINATION "${TSK_INSTALL_CMAKEDIR}")
# A header-only library fits any architecture, so the version file does not check the pointer size.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/tskConfigVersion.cmake"
  VERSION "${TSK_VERSION}" COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/tskConfig.cmake" "${PROJECT_BINARY_DIR}/tskConfigVersion.cmake"
        DESTINATION "${TSK_INSTALL_CMAKEDIR}" COMPONENT tsk)
