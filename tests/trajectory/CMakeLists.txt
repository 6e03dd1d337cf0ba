slamperf_add_test(test_trajectory SOURCES test_readers.cpp test_writers.cpp LIBS slamperf::trajectory)
