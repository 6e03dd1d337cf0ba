# slamperf sweep: the plan (unit), and the engines end to end — local, GNU parallel over two
# throwaway sshd boards, a real slurmctld + slurmd on this machine — each with a kill-and-resume
# test. The engine tests play the boards with this machine (like tests/deploy's e2e test), so
# they belong to the host build, not to the emulated cross stage.
slamperf_add_test(test_sweep_plan SOURCES test_sweep_plan.cpp LIBS slamperf::sweep)
if(NOT CMAKE_CROSSCOMPILING)
  slamperf_add_test(test_sweep_engines SOURCES test_sweep_engines.cpp slurm_fixture.cpp
                    LIBS slamperf::sweep slamperf_sshd_fixture nlohmann_json::nlohmann_json TIMEOUT 300)
  add_dependencies(test_sweep_engines slamperf test-noop)
endif()
