# Compiler tuning per board family, chosen with -DSLAMPERF_BOARD_FAMILY=<family> (or a preset).
#   generic      Debian's baseline for the architecture (armv8-a / armv7-a+vfpv3-d16)
#   cortex-a15   ODROID-XU3/XU4 (Exynos 5422, Cortex-A15 + A7, NEON-VFPv4), armhf only
#   cortex-a57   Jetson TX1/Nano/TX2, aarch64
#   carmel       Jetson AGX Xavier / Xavier NX (NVIDIA Carmel, ARMv8.2), aarch64
#   cortex-a78ae Jetson AGX Orin / Orin NX / Orin Nano, aarch64
set(SLAMPERF_BOARD_FAMILY "generic" CACHE STRING "CPU tuning: generic, cortex-a15, cortex-a57, carmel, cortex-a78ae")
set_property(CACHE SLAMPERF_BOARD_FAMILY PROPERTY STRINGS generic cortex-a15 cortex-a57 carmel cortex-a78ae)

set(_slamperf_families_aarch64 generic cortex-a57 carmel cortex-a78ae)
set(_slamperf_families_arm generic cortex-a15)
if(NOT SLAMPERF_BOARD_FAMILY IN_LIST _slamperf_families_${CMAKE_SYSTEM_PROCESSOR})
  message(FATAL_ERROR "slamperf: SLAMPERF_BOARD_FAMILY=${SLAMPERF_BOARD_FAMILY} is not a ${CMAKE_SYSTEM_PROCESSOR} "
                      "family (choose one of: ${_slamperf_families_${CMAKE_SYSTEM_PROCESSOR}})")
endif()

set(_slamperf_tuning_generic "")
set(_slamperf_tuning_cortex-a15 "-mcpu=cortex-a15.cortex-a7 -mfpu=neon-vfpv4 -mfloat-abi=hard")
set(_slamperf_tuning_cortex-a57 "-mcpu=cortex-a57")
set(_slamperf_tuning_carmel "-mcpu=carmel")
set(_slamperf_tuning_cortex-a78ae "-mcpu=cortex-a78ae")
set(SLAMPERF_TUNING_FLAGS "${_slamperf_tuning_${SLAMPERF_BOARD_FAMILY}}")
set(CMAKE_C_FLAGS_INIT "${SLAMPERF_TUNING_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${SLAMPERF_TUNING_FLAGS}")
