# kfusion-opencl: the OpenCL 1.2 back-end. Linked through the ICD loader only, so it also
# builds for boards without an OpenCL implementation in the sysroot.
if(NOT SLAMPERF_HAVE_OPENCL)
  message(STATUS "slamperf: kfusion-opencl skipped (OpenCL not found: install ocl-icd-opencl-dev opencl-c-headers)")
  return()
endif()
# The kernel source is embedded as a string so nothing is read from disk at run time.
set(kernel_cl ${CMAKE_CURRENT_SOURCE_DIR}/kfusion_kernels.cl)
set(kernel_h ${CMAKE_CURRENT_BINARY_DIR}/generated/kfusion_kernels_source.h)
add_custom_command(OUTPUT ${kernel_h}
  COMMAND ${CMAKE_COMMAND} -DIN=${kernel_cl} -DOUT=${kernel_h} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_kernels.cmake
  DEPENDS ${kernel_cl} ${CMAKE_CURRENT_SOURCE_DIR}/embed_kernels.cmake
  COMMENT "Embedding kfusion_kernels.cl")
add_library(kfusion_opencl_backend STATIC opencl_backend.cpp ${kernel_h})
target_include_directories(kfusion_opencl_backend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(kfusion_opencl_backend PUBLIC CL_TARGET_OPENCL_VERSION=120)
target_link_libraries(kfusion_opencl_backend PUBLIC kfusion_core slamperf_cl_runtime)
slamperf_target_defaults(kfusion_opencl_backend)
set_target_properties(kfusion_opencl_backend PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
slamperf_add_plugin(kfusion-opencl SOURCES kfusion_opencl_plugin.cpp LIBS kfusion_opencl_backend)
