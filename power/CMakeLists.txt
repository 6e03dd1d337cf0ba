# Power, counters and pinning. One folder per sensor back-end; slamperf_power is the
# library. The `power` command goes into the slamperf executable; the measurement providers of
# `slamperf run` that use this library live in runner/run/providers.
add_library(slamperf_power STATIC
  sysfs/sysfs_file.cpp
  sensor/rail_sensor.cpp
  sensor/discovery.cpp
  sensor/sensor_backends.cpp
  ina231/ina231_sensor.cpp
  ina231/ina231_vendor.cpp
  ina231/ina231_hwmon.cpp
  hwmon/generic_hwmon.cpp
  ina3221/ina3221x_iio.cpp
  ina3221/ina3221_hwmon.cpp
  rapl/powercap.cpp
  attribution/energy_curve.cpp
  attribution/frame_energy.cpp
  attribution/energy_report.cpp
  sampler/power_sampler.cpp
  papi/system_papi.cpp
  papi/frame_counters.cpp
  pinning/cpu_topology.cpp
  gpio/gpiod_frame_marker.cpp
  gpio/trace_import.cpp
  gpumem/nvmap.cpp)
add_library(slamperf::power ALIAS slamperf_power)
target_include_directories(slamperf_power PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamperf_power PUBLIC slamperf::common nlohmann_json::nlohmann_json Threads::Threads)
# Optional libraries degrade to a clear message at run time, so one build serves every board.
foreach(opt PAPI GPIOD HWLOC)
  target_compile_definitions(slamperf_power PRIVATE SLAMPERF_HAVE_${opt}=${SLAMPERF_HAVE_${opt}})
  if(SLAMPERF_HAVE_${opt} AND NOT opt STREQUAL "PAPI")
    target_link_libraries(slamperf_power PRIVATE PkgConfig::${opt})
  endif()
endforeach()
slamperf_target_defaults(slamperf_power)

# libpapi lives in a runtime module loaded only by `run --papi` (papi/system_papi.cpp); bundles
# carry it (cmake/SlamperfBundle.cmake).
if(SLAMPERF_HAVE_PAPI)
  add_library(slamperf_papi MODULE papi/papi_module.cpp)
  target_include_directories(slamperf_papi PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(slamperf_papi PRIVATE PkgConfig::PAPI)
  set_target_properties(slamperf_papi PROPERTIES
    CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${SLAMPERF_RUNTIME_MODULE_DIR})
  slamperf_target_defaults(slamperf_papi)
  install(TARGETS slamperf_papi LIBRARY DESTINATION ${SLAMPERF_RUNTIME_MODULE_DIR})
  add_dependencies(slamperf slamperf_papi)
  set_property(GLOBAL APPEND PROPERTY SLAMPERF_BUNDLE_MODULES slamperf_papi)
endif()

target_sources(slamperf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_power.cpp)
target_link_libraries(slamperf PRIVATE slamperf::power)
