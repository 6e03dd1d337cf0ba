# Cross toolchain for 32-bit ARM hard-float boards (ODROID-XU3/XU4 with an armhf userland),
# Debian 12's arm-linux-gnueabihf-g++. Usage: cmake --preset armhf.
set(SLAMPERF_TARGET_TRIPLET arm-linux-gnueabihf)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(SLAMPERF_QEMU_ARCH arm)
set(SLAMPERF_DEBIAN_ARCH armhf)
include(${CMAKE_CURRENT_LIST_DIR}/linux-gnu-cross.cmake)
