# Device selection by index or name, program build with its log, error names, owning handles.
add_library(slamperf_cl_runtime STATIC cl_runtime.cpp)
target_include_directories(slamperf_cl_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(slamperf_cl_runtime PUBLIC CL_TARGET_OPENCL_VERSION=120)
target_link_libraries(slamperf_cl_runtime PUBLIC OpenCL::OpenCL)
slamperf_target_defaults(slamperf_cl_runtime)
set_target_properties(slamperf_cl_runtime PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
