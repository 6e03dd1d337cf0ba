slamperf_add_test(test_metrics
  SOURCES test_statistics.cpp test_association.cpp test_umeyama.cpp test_evo_reference.cpp
          test_rpe.cpp test_kitti_segments.cpp test_evaluate.cpp test_bulk_heap.cpp
  LIBS slamperf::metrics)
target_include_directories(test_metrics PRIVATE ${PROJECT_SOURCE_DIR})

slamperf_add_test(test_eval_cli SOURCES test_eval_cli.cpp LIBS slamperf::trajectory)
add_dependencies(test_eval_cli slamperf)

slamperf_add_test(test_cloud_metrics SOURCES test_cloud_metrics.cpp LIBS slamperf::metrics slamperf::cloud)

slamperf_add_test(test_eval_cloud_cli SOURCES test_eval_cloud_cli.cpp LIBS slamperf::cloud nlohmann_json::nlohmann_json)
add_dependencies(test_eval_cloud_cli slamperf)
