# Board profiles, detection over boards/fixtures, `slamperf boards`, the simulator.
slamperf_add_test(test_boards SOURCES test_boards.cpp LIBS slamperf::boards)
add_dependencies(test_boards slamperf)
