# An algorithm plugin built outside the slamperf tree, against the installed SDK alone:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<slamperf prefix> && cmake --build build
cmake_minimum_required(VERSION 3.16)
project(out_of_tree_plugins C CXX)
find_package(slamperf 0.1 REQUIRED)

# A plugin in plain C.
add_library(oot-c-plugin MODULE c_plugin.c)
target_link_libraries(oot-c-plugin PRIVATE slamperf::sdk)
set_target_properties(oot-c-plugin PROPERTIES PREFIX "lib" C_VISIBILITY_PRESET hidden)
target_link_options(oot-c-plugin PRIVATE "-Wl,--version-script=${SLAMPERF_PLUGIN_VERSION_SCRIPT}" "-Wl,-z,defs")

# A plugin written as a C++ class with the header-only helper.
add_library(oot-cxx-plugin MODULE cxx_plugin.cpp)
target_link_libraries(oot-cxx-plugin PRIVATE slamperf::sdk)
set_target_properties(oot-cxx-plugin PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
target_link_options(oot-cxx-plugin PRIVATE "-Wl,--version-script=${SLAMPERF_PLUGIN_VERSION_SCRIPT}" "-Wl,-z,defs")
