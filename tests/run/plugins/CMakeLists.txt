# Test plugins of the runner's tests (tests/run): each exercises one behaviour of the loader or
# the frame loop. Built into <build>/plugins like real plugins.
slamperf_add_plugin(test-noop SOURCES test_noop.cpp)
slamperf_add_plugin(test-misbehave SOURCES test_misbehave.cpp)
slamperf_add_plugin(test-alloc SOURCES test_alloc.cpp)
slamperf_add_plugin(test-params SOURCES test_params.cpp)
slamperf_add_plugin(test-stereo-imu SOURCES test_stereo_imu.cpp)
slamperf_add_plugin(test-wrong-abi SOURCES test_wrong_abi.c)
slamperf_add_plugin(test-no-entry SOURCES test_no_entry.c)
slamperf_add_plugin(test-lost SOURCES test_lost.cpp)
slamperf_add_plugin(test-sensor-echo SOURCES test_sensor_echo.cpp)
slamperf_add_plugin(test-concurrent SOURCES test_concurrent.cpp)
slamperf_add_plugin(test-abi-1-1 SOURCES test_abi_1_1.c)
set(SLAMPERF_RUN_TEST_PLUGINS test-noop test-misbehave test-alloc test-params test-stereo-imu
    test-wrong-abi test-no-entry test-lost test-sensor-echo test-concurrent test-abi-1-1 PARENT_SCOPE)
