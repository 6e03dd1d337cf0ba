# The plugin SDK: a C ABI header and a header-only C++ helper. Closed-source plugins build
# against this alone (installed, with find_package(slamperf) or pkg-config slamperf).
add_library(slamperf_sdk INTERFACE)
add_library(slamperf::sdk ALIAS slamperf_sdk)
set_target_properties(slamperf_sdk PROPERTIES EXPORT_NAME sdk)
target_include_directories(slamperf_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(slamperf_sdk INTERFACE cxx_std_20)
install(DIRECTORY slamperf DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS slamperf_sdk EXPORT slamperfTargets)

# slamperf_add_plugin(<name> SOURCES ... [LIBS ...]): a plugin shared library named
# lib<name>.so in the plugin directory, exporting only slamperf_plugin_entry.
function(slamperf_add_plugin name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} MODULE ${P_SOURCES})
  slamperf_target_defaults(${name})
  target_link_libraries(${name} PRIVATE slamperf::sdk ${P_LIBS})
  set_target_properties(${name} PROPERTIES
    PREFIX "lib" OUTPUT_NAME "${name}"
    LIBRARY_OUTPUT_DIRECTORY "${SLAMPERF_PLUGIN_OUTPUT_DIR}"
    C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(${name} PRIVATE
    "-Wl,--version-script=${PROJECT_SOURCE_DIR}/include/slamperf/plugin.version")
  if(NOT SLAMPERF_SANITIZE)
    target_link_options(${name} PRIVATE "-Wl,-z,defs")
  endif()
  install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/slamperf/plugins)
  # The algorithms (not the runner's test plugins) go into deploy bundles (cmake/SlamperfBundle.cmake).
  if(CMAKE_CURRENT_SOURCE_DIR MATCHES "^${PROJECT_SOURCE_DIR}/algorithms/")
    set_property(GLOBAL APPEND PROPERTY SLAMPERF_BUNDLE_PLUGINS ${name})
  endif()
endfunction()
