#!/usr/bin/env bash
# Makes an arm64 sysroot for the cross build (docs/deploy.md, "Cross-compiling for arm64"): Debian 12's arm64 -dev
# packages of every library the host/ targets link, downloaded with a private apt (its own state and lists under
# the sysroot folder, arm64 only, the machine's own sources) and unpacked with dpkg-deb -x.
#
# Why not multiarch (dpkg --add-architecture arm64; apt-get install X:arm64): catch2 and libyaml-cpp-dev are not
# Multi-Arch: same, so their two architectures conflict and the arm64 one removes the amd64 one the native build
# needs; libopencv-imgcodecs-dev:arm64 needs libgdal32:arm64, which Conflicts with libgdal32; and
# every Multi-Arch: same library must then have one version on both architectures, which upgrades a hundred amd64
# packages (systemd, openssl) of a machine that is not fully up to date. The sysroot touches nothing outside it.
#
# The headers of the C library, libstdc++ and the kernel come from the cross toolchain (g++-aarch64-linux-gnu in
# /usr/aarch64-linux-gnu), so those -dev packages are downloaded (apt needs them for the closure) but not unpacked:
# a second copy of glibc's headers on an -isystem path breaks libstdc++'s #include_next. Their run-time libraries
# are unpacked, for dpkg-shlibdeps.
#
# DEBIAN/shlibs and DEBIAN/symbols at the sysroot's root are those of every unpacked package, one after the other:
# dpkg-shlibdeps takes a library's dependency information from the DEBIAN folder above it, so cpack in the arm64
# build computes the arm64 package's Depends from them (host/deploy/CMakeLists.txt).
#
# usage: make-arm64-sysroot.sh <sysroot-dir>. Idempotent: the sysroot is remade only when this script changes.
set -euo pipefail

sysroot=$(realpath -m "${1:?usage: $0 <sysroot-dir>}")
packages=(
  libeigen3-dev catch2 libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libbullet-dev
  cyclonedds-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-videoio-dev
  libsystemd-dev
  libevdev-dev
  zlib1g-dev
)
toolchain_provides='^(libc6-dev|libc-dev-bin|linux-libc-dev|libcrypt-dev|libgcc-12-dev|libstdc\+\+-12-dev|rpcsvc-proto|libnsl-dev|libtirpc-dev)_'

stamp="$sysroot/.packages"
wanted=$(sha256sum < "${BASH_SOURCE[0]}")
if [ -d "$sysroot/usr" ] && [ "$(cat "$stamp" 2>/dev/null)" = "$wanted" ]; then
  echo "sysroot: $sysroot up to date"
  exit 0
fi

apt_root="$sysroot.apt"
rm -rf "$sysroot" "$apt_root"
mkdir -p "$apt_root"/{lists/partial,archives/partial,state,preferences.d} "$sysroot"
touch "$apt_root/state/status"
cat > "$apt_root/apt.conf" <<CONF
APT::Architecture "arm64";
APT::Architectures { "arm64"; };
APT::Install-Recommends "false";
APT::Sandbox::User "root";
Dir::State "$apt_root/state";
Dir::State::Lists "$apt_root/lists";
Dir::State::status "$apt_root/state/status";
Dir::Cache "$apt_root/cache";
Dir::Cache::archives "$apt_root/archives";
Dir::Etc::sourcelist "/etc/apt/sources.list";
Dir::Etc::sourceparts "/etc/apt/sources.list.d";
Dir::Etc::preferences "$apt_root/preferences";
Dir::Etc::preferencesparts "$apt_root/preferences.d";
CONF
export APT_CONFIG="$apt_root/apt.conf"

start_s=$(date +%s)
timeout 600 apt-get update -qq
timeout 1200 apt-get install -y -qq --download-only "${packages[@]}"
downloaded_s=$(date +%s)

count=0
mkdir -p "$sysroot/DEBIAN" "$apt_root/control"
: > "$sysroot/DEBIAN/shlibs"
: > "$sysroot/DEBIAN/symbols"
for deb in "$apt_root"/archives/*.deb; do
  if basename "$deb" | grep -qE "$toolchain_provides"; then continue; fi
  dpkg-deb -x "$deb" "$sysroot"
  rm -rf "$apt_root/control"/*
  dpkg-deb -e "$deb" "$apt_root/control"
  for info in shlibs symbols; do
    if [ -f "$apt_root/control/$info" ]; then cat "$apt_root/control/$info" >> "$sysroot/DEBIAN/$info"; fi
  done
  count=$((count + 1))
done

# Absolute symbolic links (libfoo.so -> /lib/aarch64-linux-gnu/libfoo.so.1) would point into the build machine.
find "$sysroot" -type l -lname '/*' | while read -r link; do
  ln -sfn "$sysroot$(readlink "$link")" "$link"
done

# update-alternatives does not run in an unpacked sysroot: the links it makes for BLAS and LAPACK (OpenCV's core
# needs liblapack.so.3), by hand, so programs find them under qemu.
for alternative in blas lapack; do
  for lib in "$sysroot/usr/lib/aarch64-linux-gnu/$alternative"/lib*.so.3; do
    link="$sysroot/usr/lib/aarch64-linux-gnu/$(basename "$lib")"
    [ -e "$link" ] || ln -s "$alternative/$(basename "$lib")" "$link"
  done
done

echo "sysroot: $count packages unpacked into $sysroot ($(du -sm "$sysroot" | cut -f1) MiB, downloads $(du -sm "$apt_root/archives" | cut -f1) MiB)," \
  "apt $((downloaded_s - start_s)) s, unpacking $(( $(date +%s) - downloaded_s )) s"
echo "$wanted" > "$stamp"
