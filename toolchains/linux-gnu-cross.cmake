# Shared part of the Linux cross toolchains (included by <triplet>.cmake after it set
# SLAMPERF_TARGET_TRIPLET, SLAMPERF_DEBIAN_ARCH,
# CMAKE_SYSTEM_PROCESSOR and SLAMPERF_QEMU_ARCH).
#
# Headers and libraries come from a sysroot: Debian 12's packages for the target unpacked by
# qemu/make-sysroot.sh, or -DSLAMPERF_SYSROOT=DIR for a board's own root (`slamperf sysroot pull`). Tests run under qemu-user through
# CMAKE_CROSSCOMPILING_EMULATOR (qemu/emulator.sh), so `ctest` works as on the host.
# Tuning: -DSLAMPERF_BOARD_FAMILY=<family> (see toolchains/board-families.cmake).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_LIBRARY_ARCHITECTURE ${SLAMPERF_TARGET_TRIPLET})

# try_compile() projects re-read this file: hand them our choices.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES SLAMPERF_SYSROOT SLAMPERF_BOARD_FAMILY)

find_program(SLAMPERF_CROSS_CC ${SLAMPERF_TARGET_TRIPLET}-gcc)
find_program(SLAMPERF_CROSS_CXX ${SLAMPERF_TARGET_TRIPLET}-g++)
if(NOT SLAMPERF_CROSS_CC OR NOT SLAMPERF_CROSS_CXX)
  message(FATAL_ERROR "slamperf: ${SLAMPERF_TARGET_TRIPLET}-g++ not found; run scripts/install-cross-deps.sh")
endif()
set(CMAKE_C_COMPILER ${SLAMPERF_CROSS_CC})
set(CMAKE_CXX_COMPILER ${SLAMPERF_CROSS_CXX})

set(SLAMPERF_SYSROOT "" CACHE PATH
    "Root file system to build against: a board's (slamperf sysroot pull) or empty for Debian 12's (qemu/make-sysroot.sh)")
if(SLAMPERF_SYSROOT)
  set(_slamperf_root ${SLAMPERF_SYSROOT})
else()
  # Debian 12's libraries for the target, unpacked into a folder of their own by
  # qemu/make-sysroot.sh (scripts/run-cross-tests.sh creates it; kept between runs).
  if(DEFINED ENV{SLAMPERF_SYSROOT_CACHE})
    set(_slamperf_cache $ENV{SLAMPERF_SYSROOT_CACHE})
  else()
    set(_slamperf_cache $ENV{HOME}/.cache/slamperf/sysroots)
  endif()
  set(_slamperf_root ${_slamperf_cache}/debian-bookworm-${SLAMPERF_DEBIAN_ARCH})
endif()
if(NOT EXISTS "${_slamperf_root}/usr/lib/${SLAMPERF_TARGET_TRIPLET}")
  message(FATAL_ERROR "slamperf: sysroot ${_slamperf_root} has no usr/lib/${SLAMPERF_TARGET_TRIPLET}; create it with "
                      "`qemu/make-sysroot.sh ${SLAMPERF_DEBIAN_ARCH}` (or `slamperf sysroot pull` from a board)")
endif()
set(CMAKE_SYSROOT ${_slamperf_root})
set(CMAKE_FIND_ROOT_PATH ${_slamperf_root})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Only the target's .pc files, never the host's (x86 libraries would link and then fail).
set(ENV{PKG_CONFIG_SYSROOT_DIR} ${_slamperf_root})
set(ENV{PKG_CONFIG_LIBDIR}
    "${_slamperf_root}/usr/lib/${SLAMPERF_TARGET_TRIPLET}/pkgconfig:${_slamperf_root}/usr/lib/pkgconfig:${_slamperf_root}/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_PATH} "")
# Debian ships OpenCVConfig.cmake only in the heavy libopencv-dev meta package.
if(NOT EXISTS "${_slamperf_root}/usr/lib/${SLAMPERF_TARGET_TRIPLET}/cmake/opencv4/OpenCVConfig.cmake")
  set(OpenCV_DIR ${CMAKE_CURRENT_LIST_DIR}/compat/OpenCV CACHE PATH "" FORCE)
endif()
set(SLAMPERF_QEMU_LD_PREFIX ${_slamperf_root})

set(CMAKE_CROSSCOMPILING_EMULATOR
    "${CMAKE_CURRENT_LIST_DIR}/../qemu/emulator.sh;${SLAMPERF_QEMU_ARCH};${SLAMPERF_QEMU_LD_PREFIX}")

include(${CMAKE_CURRENT_LIST_DIR}/board-families.cmake)
