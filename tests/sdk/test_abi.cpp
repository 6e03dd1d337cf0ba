// The ABI's compatibility rule and struct layout guarantees.
#include <gtest/gtest.h>
#include <slamperf/plugin.h>

#include <cstddef>

extern "C" int slamperf_sdk_c_abi_ok(void);
int slamperf_sdk_cxx_abi_ok();

TEST(SdkAbi, HeadersCompileAsCAndCxx) {
  EXPECT_EQ(slamperf_sdk_c_abi_ok(), 1);
  EXPECT_EQ(slamperf_sdk_cxx_abi_ok(), 1);
}

TEST(SdkAbi, CompatibilityRule) {
  const slamperf_abi_version runner{1, 3};
  EXPECT_TRUE(slamperf_abi_is_compatible(runner, {1, 0}));
  EXPECT_TRUE(slamperf_abi_is_compatible(runner, {1, 3}));
  EXPECT_FALSE(slamperf_abi_is_compatible(runner, {1, 4}));  // plugin needs newer runner
  EXPECT_FALSE(slamperf_abi_is_compatible(runner, {2, 0}));
  EXPECT_FALSE(slamperf_abi_is_compatible(runner, {0, 9}));
}

TEST(SdkAbi, VersionIsTheFirstDescriptorField) {
  // The runner reads `abi` before anything else, so it must stay at offset 0 forever.
  EXPECT_EQ(offsetof(slamperf_plugin_descriptor, abi), 0u);
  EXPECT_EQ(offsetof(slamperf_abi_version, major), 0u);
}

TEST(SdkAbi, PayloadStructsHaveFixedSizes) {
  EXPECT_EQ(sizeof(slamperf_imu_sample), 48u);
  EXPECT_EQ(sizeof(slamperf_accel_sample), 24u);
  EXPECT_EQ(sizeof(slamperf_abi_version), 8u);
}

TEST(SdkAbi, SensorTypesOnlyGrow) {
  // Codes are stored in files and sets: a new kind takes the next code, old ones never move.
  EXPECT_EQ(SLAMPERF_SENSOR_IMU, 3);
  EXPECT_EQ(SLAMPERF_SENSOR_GT_POINTCLOUD, 5);
  EXPECT_EQ(SLAMPERF_SENSOR_ACCELEROMETER, 6);  // since ABI 1.1
  EXPECT_EQ(SLAMPERF_SENSOR_TYPE_COUNT, 7);
  EXPECT_GE(SLAMPERF_ABI_VERSION_MINOR, 1u);
  EXPECT_LT(SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_ACCELEROMETER), SLAMPERF_SENSOR_BIT_STEREO);
}

TEST(SdkAbi, HostFieldsOfAMinorVersionAreAppended) {
  // ABI 1.2's concurrent phase calls come after every 1.1 field, so a 1.1 host's struct_size
  // ends before them and SLAMPERF_HOST_HAS() says they are missing.
  EXPECT_GT(offsetof(slamperf_host, concurrent_phase_begin), offsetof(slamperf_host, output_dir));
  EXPECT_GT(offsetof(slamperf_host, concurrent_phase_end), offsetof(slamperf_host, concurrent_phase_begin));
  slamperf_host host{};
  host.concurrent_phase_begin = [](const slamperf_host*, int32_t) -> int32_t { return 0; };
  host.struct_size = static_cast<uint32_t>(offsetof(slamperf_host, concurrent_phase_begin));
  EXPECT_FALSE(SLAMPERF_HOST_HAS(&host, concurrent_phase_begin));
  host.struct_size = sizeof host;
  EXPECT_TRUE(SLAMPERF_HOST_HAS(&host, concurrent_phase_begin));
  EXPECT_FALSE(SLAMPERF_HOST_HAS(&host, concurrent_phase_end)) << "NULL";
}
