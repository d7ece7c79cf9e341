#!/usr/bin/env bash
# Installs every system package leash's build and tests need, on a fresh Debian 12, as root, then the pinned PyPI
# packages of scripts/requirements-python.txt into the venv build/venv (never into the system Python).
# Idempotent: packages already present are left alone, apt-get update runs only when something is missing, and the
# venv is remade only when the requirements change.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev
  catch2
  libbullet-dev
  libyaml-cpp-dev
  nlohmann-json3-dev
  libcli11-dev
  # The runtime's webcam (hal/linux/v4l2_camera.hpp): OpenCV's V4L2 capture and its image conversion.
  libopencv-core-dev libopencv-imgproc-dev libopencv-videoio-dev
  # The runtime's log (host/runtime/log/): sd-journal's structured logging with a priority per line, so
  # `journalctl -p` filters the service's log by level (docs/runtime.md#logging).
  libsystemd-dev
  # The teaching gamepad (hal/linux/evdev_gamepad.hpp): libevdev reads the device and resynchronises after the
  # kernel drops events (SYN_DROPPED).
  libevdev-dev
  # Telemetry (host/telemetry, docs/telemetry.md): Cyclone DDS's C library and its IDL compiler idlc.
  cyclonedds-dev cyclonedds-tools
  # MCAP recordings (host/tools/telemetry/mcap_writer.cpp): zlib's CRC-32, the one the MCAP format uses.
  zlib1g-dev
  # Remote teaching over DDS Security: libddsc0debian holds Cyclone's authentication, access-control and crypto
  # plugins (libdds_security_*.so; cyclonedds-dev depends on it, named here because we load them); openssl makes
  # the credentials (host/telemetry/security/make-credentials.sh).
  libddsc0debian openssl
  # The figures (host/plots): matplotlib and numpy; yaml for the world file when plotting from a recording.
  python3 python3-matplotlib python3-numpy python3-venv python3-yaml
  # The vcan VM (tests/vcan/vm, docs/vcan.md): the emulator, the guest's userland, can-utils for the guest and
  # for debugging, cpio to read the initramfs back in the harness's tests. The kernel itself is fetched by the
  # harness with apt-get download, into the build folder.
  qemu-system-x86 busybox-static cpio can-utils
  # The fuzz targets (tests/fuzz, docs/can/fuzzing.md): clang, and the compiler-rt runtimes behind
  # -fsanitize=fuzzer,address,undefined (libclang_rt.fuzzer, .asan, .ubsan_standalone). Not libfuzzer-14-dev: its
  # libFuzzer.a is for linking by hand, and clang's driver takes libFuzzer from libclang-rt-14-dev.
  clang-14 libclang-rt-14-dev
  # The Debian package (host/deploy, tests/package, docs/deploy.md): cpack's DEB generator computes Depends with
  # dpkg-shlibdeps (dpkg-dev); the test verifies the units with systemd-analyze (systemd).
  dpkg-dev systemd
  # The arm64 cross build and its tests under qemu-user (tests/cross, docs/deploy.md). The arm64 libraries are not
  # installed here: host/deploy/cross/make-arm64-sysroot.sh unpacks them into build/arm64-sysroot.
  g++-aarch64-linux-gnu qemu-user
)

# Two set-ups at once (run-main.sh and run-tests.sh from two clones, say) take turns: the second waits here, then
# finds the packages the first installed (apt-get does not inherit the lock, so no daemon a package starts can keep
# it). apt-get itself waits for a lock held by any other apt process.
exec 9> "${TMPDIR:-/tmp}/leash-setup.lock"
flock -w 1800 9 || { echo "setup: another set-up held ${TMPDIR:-/tmp}/leash-setup.lock for 30 min" >&2; exit 1; }

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
elif [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages: ${missing[*]}; run this script as root (or install them) first" >&2
  exit 1
else
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  timeout 900 apt-get -o DPkg::Lock::Timeout=600 update -qq 9>&-
  timeout 1800 apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}" 9>&-
fi

# The venv is stamped with the requirements and the options it was made from; other ones make a new one. It sees
# Debian's Python packages too (--system-site-packages: matplotlib, numpy, yaml), so leash_plot runs in it when it
# reads an MCAP recording with PyPI's mcap.
venv=build/venv
requirements=scripts/requirements-python.txt
venv_options="--system-site-packages"
stamp="$venv/requirements.sha256"
wanted="$(sha256sum "$requirements" | cut -d' ' -f1) $venv_options"
if [ -x "$venv/bin/python" ] && [ "$(cat "$stamp" 2>/dev/null)" = "$wanted" ]; then
  echo "setup: $venv up to date"
else
  echo "setup: making $venv from $requirements"
  rm -rf "$venv"
  mkdir -p build
  timeout 300 /usr/bin/python3 -m venv $venv_options "$venv"
  timeout 900 "$venv/bin/pip" install --quiet --disable-pip-version-check --no-cache-dir -r "$requirements"
  echo "$wanted" > "$stamp"
fi
