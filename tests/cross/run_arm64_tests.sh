#!/usr/bin/env bash
# The arm64 build (docs/deploy.md, "Cross-compiling for arm64"): makes the arm64 sysroot, configures and builds the
# cross tree in build/arm64 (preset arm64) with the programs of the Debian package (target leash_onboard) and the
# firmware's and hal's unit tests, checks the arm64 package (tests/package/check_package.sh, which runs its programs
# under qemu-user), then runs the tests under qemu-user. Prints how long each phase took.
# usage: run_arm64_tests.sh <source-dir>
set -euo pipefail
cd "${1:?usage: $0 <source-dir>}"
sysroot=build/arm64-sysroot
build=build/arm64
# Catch2 executables of tests/unit: the firmware's (common, model, vision, control, memory) and hal's (hal, the
# webcam's conversion and the gamepad, which link OpenCV and evdev code, can, can_drivers),
# each with a Catch2 test spec after a '|' (empty: all its test cases). test_fixed_memory's 10,000 controller steps
# take 7 s here and 201 s under qemu, so only its allocation counter runs in CI; by hand:
#   qemu-aarch64 -L build/arm64-sysroot build/arm64/tests/unit/control/test_fixed_memory
tests=(
  "common/test_common|" "model/test_model|" "vision/test_vision|" "control/test_control|"
  "control/test_fixed_memory|the allocation counter does count allocations"
  "memory/test_memory|" "hal/test_hal|" "hal/test_v4l2_camera|" "hal/test_evdev_gamepad|" "can/test_can_codec|"
  "can_drivers/test_can_drivers|"
)
targets=()
for test in "${tests[@]}"; do
  path=${test%%|*}
  targets+=("${path##*/}")
done
phase_start_s=$(date +%s)
phase_done() {
  local now_s
  now_s=$(date +%s)
  echo "arm64: $1 took $((now_s - phase_start_s)) s"
  phase_start_s=$now_s
}

for tool in aarch64-linux-gnu-g++ qemu-aarch64; do
  command -v "$tool" > /dev/null || { echo "arm64: $tool is missing; scripts/setup.sh installs it" >&2; exit 1; }
done

host/deploy/cross/make-arm64-sysroot.sh "$sysroot"
phase_done "the sysroot"
timeout 300 cmake --preset arm64 > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
phase_done "configuring"
# qemu-user as the toolchain file sets it up (CMAKE_CROSSCOMPILING_EMULATOR), from the build.
read -ra qemu <<< "$(sed -n 's/^emulator //p' "$build/leash-package-expected.txt")"
timeout 3000 cmake --build "$build" -j2 --target leash_onboard "${targets[@]}" > "$build.build.log" 2>&1 ||
  { tail -50 "$build.build.log"; exit 1; }
phase_done "building"

failures=0
# The arm64 Debian package, checked as the native one is (tests/package).
if tests/package/check_package.sh "$build" > "$build.package.log" 2>&1; then
  echo "ok: the arm64 package: $(grep -E '^(package|Depends):' "$build.package.log" | paste -sd' ')"
else
  echo "FAIL: the arm64 package"
  grep -E '^FAIL' "$build.package.log"
  failures=$((failures + 1))
fi
phase_done "the arm64 package"

for test in "${tests[@]}"; do
  path=${test%%|*}
  spec=${test#*|}
  binary="$build/tests/unit/$path"
  # A test that ran on the build machine's own architecture would prove nothing.
  machine=$(readelf -h "$binary" | awk -F: '/Machine:/ {gsub(/^ +/, "", $2); print $2}')
  if [ "$machine" != AArch64 ]; then
    echo "FAIL: $binary is for '$machine', not AArch64"
    failures=$((failures + 1))
    continue
  fi
  start_s=$(date +%s)
  if timeout 600 "${qemu[@]}" "$binary" ${spec:+"$spec"} > "$binary.qemu.log" 2>&1; then
    echo "ok: ${path##*/}${spec:+ ($spec)} under qemu-aarch64, $(( $(date +%s) - start_s )) s:" \
      "$(grep -E '^(All tests passed|test cases:)' "$binary.qemu.log")"
  else
    echo "FAIL: ${path##*/} under qemu-aarch64 (log: $binary.qemu.log)"
    tail -30 "$binary.qemu.log"
    failures=$((failures + 1))
  fi
done
phase_done "the tests under qemu"
echo "arm64: $failures failures"
[ "$failures" -eq 0 ]
