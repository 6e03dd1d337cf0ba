# Code shared by several plugins (not a plugin itself): the OpenCL plumbing of kfusion-opencl
# and sparse-orb-opencl, the PLY writer of kfusion and sparse-orb. Plugins include it as
# "algorithms/common/...".
if(SLAMPERF_HAVE_OPENCL)
  add_subdirectory(opencl)
endif()
add_subdirectory(ply)
