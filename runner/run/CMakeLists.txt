# slamperf_run: the benchmark runner behind `slamperf run`, `slamperf list`, `slamperf params`:
# plugin loading and parameters, the isolated frame loop, result files (docs/results-format.md).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of datasets and plugins (libssl-dev)
slamperf_prefer_static_archives(OpenSSL::Crypto)

add_library(slamperf_run STATIC
  param_store.cpp
  plugin_library.cpp
  plugin_search.cpp
  plugin_host.cpp
  heap_counters.cpp
  sensor_selection.cpp
  frame_schedule.cpp
  frame_feeder.cpp
  preload_budget.cpp
  child_protocol.cpp
  algorithm_child.cpp
  algorithm_result.cpp
  algorithm_supervisor.cpp
  parent_death.cpp
  child_program.cpp
  run_interrupt.cpp
  results_writer.cpp
  csv_cell.cpp
  run_plan.cpp
  run_accuracy.cpp
  final_cloud.cpp
  run_reconstruction.cpp
  run_session.cpp
  input_resolution.cpp
  file_hash.cpp
  host_info.cpp
  json_file.cpp)
add_library(slamperf::run ALIAS slamperf_run)
target_link_libraries(slamperf_run PUBLIC
  slamperf::common slamperf_cloud slamperf_dataset slamperf_metrics slamperf_trajectory slamperf_convert
  slamperf_summary
  Boost::program_options nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE OpenSSL::Crypto ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(slamperf_run PRIVATE SLAMPERF_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
slamperf_target_defaults(slamperf_run)

# The measurement providers of `run` (power, pinning, PAPI, GPIO marker, GPU memory) over one
# board context: the run layer above power/ and boards/.
add_library(slamperf_run_providers STATIC
  providers/board_context.cpp
  providers/frame_log.cpp
  providers/pin_measurement.cpp
  providers/power_measurement.cpp
  providers/papi_measurement.cpp
  providers/gpio_marker_measurement.cpp
  providers/gpu_memory_measurement.cpp
  providers/provider_table.cpp)
target_link_libraries(slamperf_run_providers PUBLIC slamperf_run slamperf_boards slamperf_power)
slamperf_target_defaults(slamperf_run_providers)

target_sources(slamperf PRIVATE cmd_run.cpp run_options.cpp cmd_list.cpp cmd_params.cpp)
# The allocator interposer must live in the executable; sanitizers bring their own malloc.
if(NOT SLAMPERF_SANITIZE)
  target_sources(slamperf PRIVATE heap_interpose.cpp)
endif()
target_link_libraries(slamperf PRIVATE slamperf_run slamperf_run_providers)
