# slamperf_dataset: the .spseq sequence container (reader, writer, validation) and the
# `info`, `validate` and `export-gt` commands. Format: FORMAT.md.
add_library(slamperf_dataset STATIC
  codec.cpp
  crc32.cpp
  file_source.cpp
  format.cpp
  frame_record.cpp
  little_endian.cpp
  payload_layout.cpp
  reader.cpp
  sensor.cpp
  sensor_table.cpp
  tum_time.cpp
  validate.cpp
  writer.cpp)
add_library(slamperf::dataset ALIAS slamperf_dataset)
target_link_libraries(slamperf_dataset PUBLIC slamperf::common PRIVATE PkgConfig::LZ4 PkgConfig::ZSTD)
slamperf_target_defaults(slamperf_dataset)

target_sources(slamperf PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/cmd_info.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cmd_validate.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cmd_export_gt.cpp)
target_link_libraries(slamperf PRIVATE slamperf::dataset slamperf::cloud nlohmann_json::nlohmann_json)

# Deterministic sample containers for tests, the fuzz seed corpus and the benchmark.
add_library(slamperf_dataset_samples STATIC testing/sample_sequence.cpp)
add_library(slamperf::dataset_samples ALIAS slamperf_dataset_samples)
target_link_libraries(slamperf_dataset_samples PUBLIC slamperf::dataset)
slamperf_target_defaults(slamperf_dataset_samples)

if(SLAMPERF_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
