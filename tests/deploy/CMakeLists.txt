# Boards over ssh: --host parsing and quoting, `slamperf sysroot pull` against a throwaway sshd.
add_library(slamperf_sshd_fixture STATIC sshd_fixture.cpp)
target_include_directories(slamperf_sshd_fixture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamperf_sshd_fixture PUBLIC slamperf_test_support GTest::gtest)
slamperf_target_defaults(slamperf_sshd_fixture)

slamperf_add_test(test_remote_target SOURCES test_remote_target.cpp test_process.cpp LIBS slamperf::deploy)
slamperf_add_test(test_sysroot_pull SOURCES test_sysroot_pull.cpp LIBS slamperf::deploy slamperf_sshd_fixture
                  TIMEOUT 120)
add_dependencies(test_sysroot_pull slamperf)
# deploy + remote end to end (a host bundle here; scripts/deploy-e2e-tests.sh runs it again
# with the aarch64 build and an older-glibc root). Labelled so that script can pick it.
# The board is played by this machine, so the test belongs to the host build (a cross build's
# bundle is deployed by the host build's runner: SLAMPERF_DEPLOY_BUILD_DIR).
if(NOT CMAKE_CROSSCOMPILING)
  slamperf_add_test(test_deploy_e2e SOURCES test_deploy_e2e.cpp LIBS slamperf_sshd_fixture nlohmann_json::nlohmann_json
                    TIMEOUT 600 LABELS deploy-e2e)
  add_dependencies(test_deploy_e2e slamperf bundle-contents)
endif()
slamperf_add_test(test_bundle_parts SOURCES test_bundle_parts.cpp LIBS slamperf::deploy)
target_compile_definitions(test_bundle_parts PRIVATE SLAMPERF_TEST_TRIPLET="${CMAKE_LIBRARY_ARCHITECTURE}"
                           SLAMPERF_TEST_SYSROOT="${CMAKE_SYSROOT}"
                           SLAMPERF_TEST_STATIC_DEPS=$<BOOL:${SLAMPERF_STATIC_DEPS}>)
add_dependencies(test_bundle_parts slamperf test-noop)
