# The .spseq container: round trips, corruption, the info/validate/export-gt commands.
slamperf_add_test(test_dataset_container
  SOURCES test_roundtrip.cpp test_codec_crc.cpp
  LIBS slamperf::dataset slamperf::dataset_samples)
slamperf_add_test(test_dataset_corruption
  SOURCES test_corruption.cpp test_writer_errors.cpp
  LIBS slamperf::dataset slamperf::dataset_samples)
slamperf_add_test(test_dataset_commands
  SOURCES test_commands.cpp test_hostile_strings.cpp
  LIBS slamperf::dataset slamperf::dataset_samples slamperf::cloud)
add_dependencies(test_dataset_commands slamperf)
