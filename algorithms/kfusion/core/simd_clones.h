// Function multi-versioning for kfusion's vectorised loops (kfusion-cpp's, and block_reach.cpp's):
// on x86-64 with GCC, a function marked with one of these is compiled once per listed
// instruction set and the CPU's best is picked at load time (GCC's target_clones). Clang and
// ASan builds get the plain function.
// No clone may fuse a multiply-add, so that every clone gives the same bits: the avx512f target
// has FMA, so a file with KFUSION_SIMD_CLONES is built with -ffp-contract=off
// (algorithms/kfusion/CMakeLists.txt); the avx2 target has none.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
// AVX-512, AVX2 and the baseline.
#define KFUSION_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
// AVX2 and the baseline, for a loop whose AVX-512 form is written by hand elsewhere.
#define KFUSION_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define KFUSION_SIMD_CLONES
#define KFUSION_AVX2_CLONES
#endif
