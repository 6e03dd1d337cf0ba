# Power back-ends, energy attribution, sampler, PAPI, pinning, GPIO import.
slamperf_add_test(test_power_attribution SOURCES test_attribution.cpp LIBS slamperf::power)
slamperf_add_test(test_power_readers SOURCES test_readers.cpp LIBS slamperf::power)
# Every back-end of the table against the board fixtures and the profiles' rules.
slamperf_add_test(test_power_backends SOURCES test_power_backends.cpp LIBS slamperf::boards)
slamperf_add_test(test_power_sampler SOURCES test_sampler.cpp LIBS slamperf::power)
slamperf_add_test(test_power_papi SOURCES test_papi.cpp LIBS slamperf::power)
if(TARGET slamperf_papi)
  add_dependencies(test_power_papi slamperf_papi)  # make_system_papi() loads it
endif()
slamperf_add_test(test_power_pinning SOURCES test_pinning.cpp LIBS slamperf::power)
slamperf_add_test(test_power_import SOURCES test_import.cpp LIBS slamperf::power)
add_dependencies(test_power_import slamperf)

# The measurement providers inside `slamperf run` (need the runner and its test plugins).
if(TARGET slamperf_run_providers AND TARGET slamperf_generate)
  slamperf_add_test(test_power_run SOURCES test_power_run.cpp ../run/run_test_data.cpp
    LIBS slamperf_run_providers slamperf_generate)
  add_dependencies(test_power_run slamperf test-noop)
endif()
