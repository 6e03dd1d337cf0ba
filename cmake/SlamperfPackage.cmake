# Install the SDK so out-of-tree plugins build with find_package(slamperf) or pkg-config.
include(CMakePackageConfigHelpers)
set(SLAMPERF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/slamperf)
install(EXPORT slamperfTargets NAMESPACE slamperf:: DESTINATION ${SLAMPERF_CMAKE_DIR})
configure_package_config_file(cmake/slamperfConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/slamperfConfig.cmake INSTALL_DESTINATION ${SLAMPERF_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/slamperfConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/slamperfConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/slamperfConfigVersion.cmake
              include/slamperf/plugin.version
        DESTINATION ${SLAMPERF_CMAKE_DIR})
configure_file(cmake/slamperf.pc.in ${CMAKE_CURRENT_BINARY_DIR}/slamperf.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/slamperf.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
