# The PLY writer of kfusion's surface and sparse-orb's map.
add_library(slamperf_plugin_ply STATIC point_cloud_ply.cpp)
target_include_directories(slamperf_plugin_ply PUBLIC ${PROJECT_SOURCE_DIR})
slamperf_target_defaults(slamperf_plugin_ply)
set_target_properties(slamperf_plugin_ply PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
