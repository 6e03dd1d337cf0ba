# Sourced by run-tests.sh and run-cross-tests.sh: the core test executables that the sanitizer
# stage builds and runs (and the emulated stage with SLAMPERF_CROSS_SUITE=core) — the dataset
# container, trajectory formats, metrics (k-d tree distances included), power attribution/readers/sampler/PAPI/pinning, the
# remote-target layer, the SDK, kfusion-cpp's TSDF row kernels (masked vector loads, stores
# and gathers), its depth filter (reads around a padded image), its ICP rows (reads at
# computed reference pixels), its 16-ray raycast (gathers) and its work sharing (atomics), the
# PNG/JPEG decoders (files from users), sparse-orb's vectorised FAST grid and descriptor (masked
# loads near image borders), its stereo matcher (patches read around a match), its extractor and
# motion-only BA: the code whose correctness
# depends on memory safety, word size, endianness and alignment. (The host stage runs everything; the emulated stage by default
# everything but the `slow` tests.) Set SLAMPERF_FULL_STAGES=1 to build and run all tests in the
# asan and cross stages too.
CORE_TESTS=(test_dataset_container test_dataset_corruption test_trajectory test_metrics test_cloud_metrics
            test_power_attribution test_power_readers test_power_sampler test_power_papi
            test_power_pinning test_remote_target test_sdk test_kfusion_integration
            test_kfusion_depth_filter test_kfusion_icp test_kfusion_raycast test_kfusion_run_split
            test_image_decoder test_sparse_orb_fast_grid test_sparse_orb_extractor test_sparse_orb_stereo
            test_sparse_orb_pose)
# ctest -R pattern matching the tests of those executables (names are <exe>.<suite>.<test>).
core_tests_regex() { local IFS='|'; echo "^(${CORE_TESTS[*]})\\."; }
