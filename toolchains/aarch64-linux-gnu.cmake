# Cross toolchain for 64-bit ARM boards (Jetson TX1/Nano/TX2/Xavier/Orin), Debian 12's
# aarch64-linux-gnu-g++. Usage: cmake --preset aarch64 (or -DCMAKE_TOOLCHAIN_FILE=this file).
set(SLAMPERF_TARGET_TRIPLET aarch64-linux-gnu)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(SLAMPERF_QEMU_ARCH aarch64)
set(SLAMPERF_DEBIAN_ARCH arm64)
include(${CMAKE_CURRENT_LIST_DIR}/linux-gnu-cross.cmake)
