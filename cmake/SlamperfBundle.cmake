# What `slamperf deploy` puts into a board bundle (runner/deploy/bundle_assembler.cpp): the
# runner and the algorithm plugins of this build, plus where the target's libraries live.
# `cmake --build <dir> --target bundle-contents` builds just those; <dir>/slamperf-bundle.txt
# tells the assembler where they are (one key=value per line).
get_property(_bundle_plugins GLOBAL PROPERTY SLAMPERF_BUNDLE_PLUGINS)
add_custom_target(bundle-contents DEPENDS slamperf ${_bundle_plugins})
set(_bundle_lines "triplet=${CMAKE_LIBRARY_ARCHITECTURE}\nsysroot=${CMAKE_SYSROOT}\nrunner=$<TARGET_FILE:slamperf>\n")
foreach(p IN LISTS _bundle_plugins)
  string(APPEND _bundle_lines "plugin=$<TARGET_FILE:${p}>\n")
endforeach()
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/slamperf-bundle.txt CONTENT "${_bundle_lines}")
