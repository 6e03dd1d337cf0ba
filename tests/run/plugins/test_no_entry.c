/* Test plugin without the entry symbol: a shared library that is not a slamperf plugin. */
int slamperf_test_not_a_plugin(void);
int slamperf_test_not_a_plugin(void) { return 42; }
