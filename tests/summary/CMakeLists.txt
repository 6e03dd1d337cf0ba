slamperf_add_test(test_summary_table SOURCES test_summary_table.cpp LIBS slamperf::summary)
add_dependencies(test_summary_table slamperf)
