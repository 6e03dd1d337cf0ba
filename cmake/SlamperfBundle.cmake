# What `slamperf deploy` puts into a board bundle (runner/deploy/bundle_assembler.cpp): the
# runner and the algorithm plugins of this build, plus where the target's libraries live.
# `cmake --build <dir> --target bundle-contents` builds just those; <dir>/slamperf-bundle.txt
# tells the assembler where they are (one key=value per line).
# Runtime modules (runner/common/runtime_module.h) the bundle carries go to module_dir, the
# place the runner looks for them relative to its folder's parent.
get_property(_bundle_plugins GLOBAL PROPERTY SLAMPERF_BUNDLE_PLUGINS)
get_property(_bundle_modules GLOBAL PROPERTY SLAMPERF_BUNDLE_MODULES)
add_custom_target(bundle-contents DEPENDS slamperf ${_bundle_plugins} ${_bundle_modules})
set(_bundle_lines "triplet=${CMAKE_LIBRARY_ARCHITECTURE}\nsysroot=${CMAKE_SYSROOT}\nrunner=$<TARGET_FILE:slamperf>\n")
string(APPEND _bundle_lines "module_dir=${SLAMPERF_RUNTIME_MODULE_DIR}\n")
foreach(p IN LISTS _bundle_plugins)
  string(APPEND _bundle_lines "plugin=$<TARGET_FILE:${p}>\n")
endforeach()
foreach(m IN LISTS _bundle_modules)
  string(APPEND _bundle_lines "module=$<TARGET_FILE:${m}>\n")
endforeach()
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/slamperf-bundle.txt CONTENT "${_bundle_lines}")
