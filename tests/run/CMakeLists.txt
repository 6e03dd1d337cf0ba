# Tests of the benchmark runner (slamperf run / list / params) and its test plugins.
add_subdirectory(plugins)

slamperf_add_test(test_run_params SOURCES test_param_store.cpp test_hostile_inputs.cpp test_plugin_host_concurrent.cpp
  LIBS slamperf_run)
slamperf_add_test(test_run_reconstruction SOURCES test_run_reconstruction.cpp
  LIBS slamperf_run slamperf::dataset_samples)

slamperf_add_test(test_run_cli
  SOURCES run_test_data.cpp test_run_results.cpp test_run_isolation.cpp test_run_options.cpp
          test_run_plugins.cpp test_run_heap.cpp test_run_signals.cpp test_run_read_errors.cpp
          test_run_preload.cpp test_run_output_dir.cpp test_run_write_faults.cpp
          test_run_hostile.cpp test_run_sensors.cpp test_run_concurrent.cpp
  LIBS slamperf_run slamperf_generate slamperf::dataset_samples)
add_dependencies(test_run_cli slamperf ${SLAMPERF_RUN_TEST_PLUGINS})
