# Shared target settings: warnings (errors only for our own code), sanitizers, test registration.

# Where runtime modules (runner/common/runtime_module.h) are built, under the build folder, and
# installed: the same path relative to bin/'s parent.
set(SLAMPERF_RUNTIME_MODULE_DIR ${CMAKE_INSTALL_LIBDIR}/slamperf)

function(slamperf_target_defaults target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
      -Woverloaded-virtual -Wformat=2 -Wimplicit-fallthrough -Wcast-align>
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Wpedantic -Wshadow -Wformat=2>)
  if(SLAMPERF_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(SLAMPERF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# slamperf_add_test(<name> [OPENCL] SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>] [TIMEOUT s])
# Test names are prefixed with the executable's name (ctest -R '^test_metrics\.').
# A GoogleTest executable registered with CTest, test by test (gtest_discover_tests), run from
# the build tree. SLAMPERF_SHARED_DATA, SLAMPERF_BINARY_DIR, SLAMPERF_SOURCE_DIR,
# SLAMPERF_PLUGIN_PATH and POCL_CACHE_DIR are set in the environment of every test unless the
# caller set them (tests/support/test_main.cpp).
set(SLAMPERF_EMULATED_SLOW_TIMEOUT_FACTOR 4 CACHE STRING
    "Cross builds: TIMEOUT of `slow`-labelled tests is multiplied by this under qemu-user")
function(slamperf_add_test name)
  cmake_parse_arguments(T "OPENCL" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  slamperf_target_defaults(${name})
  # slamperf_test_support provides main(), which sets the test environment (test_main.cpp).
  target_link_libraries(${name} PRIVATE ${T_LIBS} slamperf_test_support GTest::gtest GTest::gmock)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  # `tests-not-slow` builds every test executable without the `slow` label (and through their
  # dependencies the runner and plugins they start): what `ctest -LE slow` needs, which is what
  # the emulated CI stages run (scripts/run-cross-tests.sh).
  if(NOT TARGET tests-not-slow)
    add_custom_target(tests-not-slow)
  endif()
  if(NOT "slow" IN_LIST T_LABELS)
    add_dependencies(tests-not-slow ${name})
  elseif(CMAKE_CROSSCOMPILING_EMULATOR)
    # Under qemu-user optimised numeric code runs several times slower than natively.
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * ${SLAMPERF_EMULATED_SLOW_TIMEOUT_FACTOR}")
  endif()
  # OPENCL: every test of the executable uses an OpenCL device. Under qemu-user PoCL compiles
  # each program inside the emulator (a minute or more), once into its kernel cache: these tests
  # take turns, so that two of them do not compile the same program side by side. (Executables
  # that mix CPU and OpenCL tests are not marked: their CPU tests would wait for no reason.)
  set(lock "")
  if(T_OPENCL AND CMAKE_CROSSCOMPILING_EMULATOR)
    set(lock RESOURCE_LOCK pocl-kernel-cache)
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 120
    DISCOVERY_MODE PRE_TEST
    TEST_PREFIX "${name}."
    PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}" ${lock})
endfunction()
