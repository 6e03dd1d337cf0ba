# slamperf_generate: the synthetic scene generator and the `generate` command.
add_library(slamperf_generate STATIC
  frame_synthesis.cpp
  generator.cpp
  renderer.cpp
  scene.cpp
  sensor_models.cpp
  texture.cpp
  trajectory.cpp)
add_library(slamperf::generate ALIAS slamperf_generate)
target_link_libraries(slamperf_generate PUBLIC slamperf::common slamperf::dataset Eigen3::Eigen
                      PRIVATE Threads::Threads)
slamperf_target_defaults(slamperf_generate)

target_sources(slamperf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cmd_generate.cpp)
target_link_libraries(slamperf PRIVATE slamperf::generate Boost::program_options)
