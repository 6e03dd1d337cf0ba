# sparse-orb-opencl: ORB extraction as OpenCL 1.2 kernels, the tracking and mapping of core/.
# Linked through the ICD loader only, so it also builds for boards without an OpenCL driver.
if(NOT SLAMPERF_HAVE_OPENCL)
  message(STATUS "slamperf: sparse-orb-opencl skipped (OpenCL not found: install ocl-icd-opencl-dev opencl-c-headers)")
  return()
endif()
# The kernel source is embedded as a string so nothing is read from disk at run time.
set(kernel_cl ${CMAKE_CURRENT_SOURCE_DIR}/orb_kernels.cl)
set(kernel_h ${CMAKE_CURRENT_BINARY_DIR}/generated/orb_kernels_source.h)
add_custom_command(OUTPUT ${kernel_h}
  COMMAND ${CMAKE_COMMAND} -DIN=${kernel_cl} -DOUT=${kernel_h} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_kernels.cmake
  DEPENDS ${kernel_cl} ${CMAKE_CURRENT_SOURCE_DIR}/embed_kernels.cmake
  COMMENT "Embedding orb_kernels.cl")
add_library(sparse_orb_opencl STATIC opencl_extractor.cpp ${kernel_h})
target_include_directories(sparse_orb_opencl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(sparse_orb_opencl PUBLIC CL_TARGET_OPENCL_VERSION=120)
target_link_libraries(sparse_orb_opencl PUBLIC sparse_orb_cpu slamperf_cl_runtime)
slamperf_target_defaults(sparse_orb_opencl)
set_target_properties(sparse_orb_opencl PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
slamperf_add_plugin(sparse-orb-opencl SOURCES sparse_orb_opencl_plugin.cpp LIBS sparse_orb_opencl)
