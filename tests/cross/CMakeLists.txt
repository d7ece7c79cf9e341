# The arm64 cross build and the firmware's and hal's unit tests under qemu-user (tests/cross/run_arm64_tests.sh,
# docs/deploy.md). In the default run, so .ci/run runs it. A first run makes the sysroot (about 100 s) and builds the
# cross tree from scratch on 2 cores; later runs reuse both (build/arm64-sysroot, build/arm64).
add_test(NAME arm64 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_arm64_tests.sh ${LEASH_SOURCE_ROOT})
set_tests_properties(arm64 PROPERTIES LABELS cross TIMEOUT 3600)
