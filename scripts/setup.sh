#!/usr/bin/env bash
# Installs every system package leash's build and tests need, on a fresh Debian 12, as root.
# Idempotent: packages already present are left alone, and apt-get update runs only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev
  catch2
  libbullet-dev
  libyaml-cpp-dev
  nlohmann-json3-dev
  libcli11-dev
  python3 python3-matplotlib python3-numpy
  # The vcan VM (tests/vcan/vm, docs/vcan.md): the emulator, the guest's userland, can-utils for the guest and
  # for debugging, cpio to read the initramfs back in the harness's tests. The kernel itself is fetched by the
  # harness with apt-get download, into the build folder.
  qemu-system-x86 busybox-static cpio can-utils
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages: ${missing[*]}; run this script as root (or install them) first" >&2
  exit 1
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
