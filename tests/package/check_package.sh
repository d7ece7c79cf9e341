#!/usr/bin/env bash
# Builds the Debian package of a build folder with cpack and checks it with dpkg-deb (docs/deploy.md): the control
# fields and the computed Depends, the files and their modes, the conffiles, the systemd units' key lines, the
# maintainer scripts; runs leash-can-link with a recording `ip`; and verifies the units with systemd-analyze.
# usage: check_package.sh <build-dir>. The expected programs and conffiles come from the build
# (<build-dir>/leash-package-expected.txt, written by host/deploy/CMakeLists.txt).
set -euo pipefail
build_dir=$(realpath "${1:?usage: $0 <build-dir>}")
expected="$build_dir/leash-package-expected.txt"
out="$build_dir/package-test"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
expect_line() {  # <file> <exact line>
  if grep -qxF -- "$2" "$1"; then pass "$(basename "$1"): $2"; else fail "$(basename "$1") lacks the line '$2'"; fi
}

rm -rf "$out"
mkdir -p "$out"
start_ns=$(date +%s%N)
timeout 300 cpack --config "$build_dir/CPackConfig.cmake" -B "$out" > "$out/cpack.log" 2>&1 ||
  { cat "$out/cpack.log"; echo "FAIL: cpack"; exit 1; }
debs=("$out"/leash_*.deb)
[ ${#debs[@]} -eq 1 ] && [ -f "${debs[0]}" ] || { ls -l "$out"; echo "FAIL: expected one leash_*.deb"; exit 1; }
deb=${debs[0]}
echo "package: $(basename "$deb"), $(stat -c %s "$deb") bytes, cpack $(( ($(date +%s%N) - start_ns) / 1000000 )) ms"

# Control fields.
[ "$(dpkg-deb -f "$deb" Package)" = leash ] && pass "Package leash" || fail "Package is $(dpkg-deb -f "$deb" Package)"
# The build's architecture: the machine's own, or the cross build's (arm64), whose programs run under its emulator.
native_arch=$(dpkg --print-architecture)
arch=$(awk '$1 == "architecture" {print $2}' "$expected")
arch=${arch:-$native_arch}
read -ra emulator <<< "$(sed -n 's/^emulator //p' "$expected")"
[ "$(dpkg-deb -f "$deb" Architecture)" = "$arch" ] && pass "Architecture $arch" ||
  fail "Architecture is $(dpkg-deb -f "$deb" Architecture), not $arch"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
has_runtime=$(awk '$1 == "has_runtime" {print $2}' "$expected")
# dpkg-shlibdeps' share (every program links libc6 and libstdc++6, leash_telemetry Cyclone DDS and, for teach's
# gamepad, libevdev) and the hand-written one; the runtime adds yaml-cpp, OpenCV's video capture and sd-journal (its
# log).
wanted_depends=(libc6 libstdc++6 libgcc-s1 libddsc0debian libevdev2 iproute2 systemd)
[ "$has_runtime" = ON ] && wanted_depends+=(libyaml-cpp0.7 libopencv-videoio406 libsystemd0)
for package in "${wanted_depends[@]}"; do
  echo "$depends" | tr ',' '\n' | sed 's/^ *//; s/ .*//' | grep -qxF "$package" && pass "Depends on $package" ||
    fail "Depends lacks $package"
done

# Files: extracted, and listed with their modes.
dpkg-deb -x "$deb" "$out/root"
dpkg-deb -e "$deb" "$out/control"
dpkg-deb -c "$deb" > "$out/contents.txt"
mode_of() { awk -v path="./${1#/}" '$6 == path {print $1}' "$out/contents.txt"; }
check_file() {  # <absolute path> <mode as in tar -tv>
  local mode
  mode=$(mode_of "$1")
  [ "$mode" = "$2" ] && pass "$1 $2" || fail "$1: mode '${mode:-missing}', expected $2"
}
while read -r kind value; do
  [ "$kind" = program ] || continue
  check_file "/usr/bin/$value" -rwxr-xr-x
  # A program must start: --help exits 0.
  timeout 60 "${emulator[@]}" "$out/root/usr/bin/$value" --help > /dev/null && pass "$value --help runs" ||
    fail "$value --help"
done < "$expected"
while read -r kind value; do
  [ "$kind" = module ] || continue
  check_file "/usr/lib/leash/$value" -rw-r--r--
done < "$expected"
if [ "$has_runtime" = ON ]; then
  # The runtime finds its modules through its RUNPATH: /usr/bin/../lib/leash.
  runpath=$(readelf -d "$out/root/usr/bin/leash_runtime" | sed -n 's/.*(RUNPATH).*\[\(.*\)\]/\1/p')
  [ "$runpath" = '$ORIGIN/../lib/leash' ] && pass "leash_runtime RUNPATH $runpath" ||
    fail "leash_runtime RUNPATH is '$runpath', not \$ORIGIN/../lib/leash"
fi
if [ "$has_runtime" = ON ]; then
  # The packaged runtime with the packaged config, its devices in memory and a camera that does not exist: check
  # must load the webcam module from /usr/lib/leash and then name the missing device (exit 1), not fail to load it.
  sed -e 's/^devices: can$/devices: in_memory/' -e "s#^  device: /dev/video0\$#  device: $out/no-video-device#" \
    -e "s#^  file: /var/lib/leash/memory.leash\$#  file: $out/memory.leash#" \
    -e 's/^  check_timeout_s: 3$/  check_timeout_s: 0.5/' "$out/root/etc/leash/robot.yaml" > "$out/check.yaml"
  status=0
  timeout 60 "${emulator[@]}" "$out/root/usr/bin/leash_runtime" check --config "$out/check.yaml" > "$out/check.log" 2>&1 ||
    status=$?
  if [ "$status" = 1 ] && grep -qF "camera $out/no-video-device: no such device" "$out/check.log"; then
    pass "leash_runtime check loads the packaged camera module and names the missing camera"
  else
    fail "leash_runtime check with the packaged config: exit $status, $(tr '\n' ' ' < "$out/check.log")"
  fi
fi
check_file /usr/libexec/leash/leash-can-link -rwxr-xr-x
check_file /lib/systemd/system/leash-can@.service -rw-r--r--
check_file /usr/lib/sysusers.d/leash.conf -rw-r--r--
check_file /etc/leash/can.conf -rw-r--r--
check_file /usr/share/doc/leash/deploy.md -rw-r--r--
if [ "$has_runtime" = ON ]; then
  check_file /lib/systemd/system/leash@.service -rw-r--r--
  check_file /etc/leash/robot.yaml -rw-r--r--
else
  # Without the runtime there is no unit to run it and no config for it.
  [ -z "$(mode_of /lib/systemd/system/leash@.service)" ] && pass "no leash@.service without leash_runtime" ||
    fail "leash@.service shipped without leash_runtime"
  [ -z "$(mode_of /etc/leash/robot.yaml)" ] && pass "no robot.yaml without leash_runtime" ||
    fail "robot.yaml shipped without leash_runtime"
fi

# Conffiles: exactly the expected ones, each in the package.
awk '$1 == "conffile" {print $2}' "$expected" | sort > "$out/conffiles.expected"
sort "$out/control/conffiles" > "$out/conffiles.actual"
diff -u "$out/conffiles.expected" "$out/conffiles.actual" > /dev/null && pass "conffiles: $(paste -sd' ' "$out/conffiles.actual")" ||
  fail "conffiles differ: $(diff "$out/conffiles.expected" "$out/conffiles.actual" | tr '\n' ' ')"
expect_line "$out/root/etc/leash/can.conf" LEASH_CAN_BITRATE=1000000

# Maintainer scripts.
for script in postinst prerm postrm; do
  [ "$(stat -c %a "$out/control/$script" 2>/dev/null)" = 755 ] && pass "$script 755" || fail "$script missing or not 755"
  sh -n "$out/control/$script" || fail "$script: sh syntax"
done
grep -q '^  systemd-sysusers /usr/lib/sysusers.d/leash.conf$' "$out/control/postinst" &&
  pass "postinst makes the leash user" || fail "postinst does not run systemd-sysusers"
expect_line "$out/root/usr/lib/sysusers.d/leash.conf" 'u leash - "leash onboard runtime" /var/lib/leash'
# What postinst makes, made in an empty root: the user, and its membership of video and input.
if command -v systemd-sysusers > /dev/null; then
  mkdir -p "$out/users/etc"
  timeout 20 systemd-sysusers --root="$out/users" "$out/root/usr/lib/sysusers.d/leash.conf" > /dev/null 2>&1 ||
    fail "systemd-sysusers refused leash.conf"
  grep -qE '^leash:x:[0-9]+:[0-9]+:leash onboard runtime:/var/lib/leash:/usr/sbin/nologin$' "$out/users/etc/passwd" &&
    pass "systemd-sysusers makes the user leash" || fail "no user leash: $(cat "$out/users/etc/passwd" 2>&1)"
  for group in video input; do
    grep -qE "^$group:x:[0-9]+:leash$" "$out/users/etc/group" && pass "leash is in $group" || fail "leash not in $group"
  done
fi

# The units' key lines.
can_unit="$out/root/lib/systemd/system/leash-can@.service"
expect_line "$can_unit" BindsTo=sys-subsystem-net-devices-%i.device
expect_line "$can_unit" After=sys-subsystem-net-devices-%i.device
expect_line "$can_unit" Type=oneshot
expect_line "$can_unit" EnvironmentFile=/etc/leash/can.conf
expect_line "$can_unit" "ExecStart=/usr/libexec/leash/leash-can-link up %I"
units=(leash-can@.service)
if [ "$has_runtime" = ON ]; then
  units+=(leash@.service)
  runtime_unit="$out/root/lib/systemd/system/leash@.service"
  expect_line "$runtime_unit" "ExecStart=/usr/bin/leash_runtime run --config /etc/leash/robot.yaml"
  expect_line "$runtime_unit" Restart=on-failure
  expect_line "$runtime_unit" BindsTo=sys-subsystem-net-devices-%i.device
  expect_line "$runtime_unit" Requires=leash-can@%i.service
  expect_line "$runtime_unit" "After=sys-subsystem-net-devices-%i.device leash-can@%i.service"
  expect_line "$runtime_unit" StateDirectory=leash
  expect_line "$runtime_unit" WantedBy=sys-subsystem-net-devices-%i.device
fi

# leash-can-link against a recording `ip`: the calls it makes for a CAN and a virtual interface.
mkdir -p "$out/fake-ip"
cat > "$out/fake-ip/ip" <<'FAKE'
#!/bin/sh
echo "ip $*" >> "$IP_CALLS"
if [ "$1 $2" = "-details link" ]; then echo "    $FAKE_LINK_KIND"; fi
FAKE
chmod +x "$out/fake-ip/ip"
run_link() {  # <link kind line> <args...>: prints the recorded calls
  local calls="$out/fake-ip/calls"
  rm -f "$calls"
  IP_CALLS=$calls FAKE_LINK_KIND=$1 PATH="$out/fake-ip:$PATH" LEASH_CAN_BITRATE=1000000 LEASH_CAN_RESTART_MS=100 \
    sh "$out/root/usr/libexec/leash/leash-can-link" "${@:2}" > /dev/null
  cat "$calls"
}
can_calls=$(run_link "can state STOPPED restart-ms 0" up can0 | paste -sd'|')
[ "$can_calls" = "ip link set can0 down|ip -details link show can0|ip link set can0 type can bitrate 1000000 restart-ms 100|ip link set can0 up" ] &&
  pass "leash-can-link up can0 sets 1 Mbit/s" || fail "leash-can-link up can0 ran: $can_calls"
vcan_calls=$(run_link "vcan numtxqueues 1" up vcan0 | paste -sd'|')
[ "$vcan_calls" = "ip link set vcan0 down|ip -details link show vcan0|ip link set vcan0 up" ] &&
  pass "leash-can-link up vcan0 sets no bit rate" || fail "leash-can-link up vcan0 ran: $vcan_calls"
down_calls=$(run_link "can state ERROR-ACTIVE" down can0 | paste -sd'|')
[ "$down_calls" = "ip link show can0|ip link set can0 down" ] && pass "leash-can-link down can0" ||
  fail "leash-can-link down can0 ran: $down_calls"
if sh "$out/root/usr/libexec/leash/leash-can-link" sideways can0 2> /dev/null; then
  fail "leash-can-link accepted the action 'sideways'"
else
  pass "leash-can-link refuses an unknown action"
fi

# systemd-analyze verify, offline (systemd need not be PID 1): the units of the package, their /usr and /etc paths
# moved into the extracted tree so the programs it checks are the package's own.
if command -v systemd-analyze > /dev/null; then
  mkdir -p "$out/units"
  for unit in "${units[@]}"; do
    sed -e "s#=/usr/#=$out/root/usr/#; s# /usr/# $out/root/usr/#g; s#=/etc/leash/#=$out/root/etc/leash/#" \
      "$out/root/lib/systemd/system/$unit" > "$out/units/$unit"
    instance="$out/units/${unit/@/@can0}"
    report=$(timeout 60 systemd-analyze verify "$instance" 2>&1) && [ -z "$report" ] &&
      pass "systemd-analyze verify ${unit/@/@can0}" || fail "systemd-analyze verify ${unit/@/@can0}: $report"
  done
else
  echo "systemd-analyze not installed: the units were not verified"
fi

echo "$failures failures"
[ "$failures" -eq 0 ]
