#!/bin/busybox sh
# PID 1 of the vcan VM: loads the modules (CAN, and evdev and uinput), creates vcan0 and vcan1, runs every test in /leash/tests.list
# in turn and powers off. The host reads the "leash-vcan:" lines on the serial console (run_vcan_vm.py):
#   leash-vcan: ready uptime_s=U          modules loaded, buses up, tests about to start
#   leash-vcan: begin NAME                a test starts; its output follows
#   leash-vcan: end NAME rc=N seconds=S   it ended with exit code N (143: killed by its timeout)
#   leash-vcan: result rc=N uptime_s=U    the last line: 0 when every test passed, 1 when one failed, 2 when setup
#                                         failed and no test ran

/bin/busybox --install -s
export PATH=/usr/bin:/bin:/usr/sbin:/sbin
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
mkdir -p /tmp

test_timeout_s=60
shell=0
for word in $(cat /proc/cmdline); do
  case "$word" in
    leash.test_timeout_s=*) test_timeout_s="${word#*=}" ;;
    leash.shell=1) shell=1 ;;
  esac
done

uptime_s() { cut -d' ' -f1 /proc/uptime; }

finish() {
  echo "leash-vcan: result rc=$1 uptime_s=$(uptime_s)"
  if [ "$shell" = 1 ]; then
    echo "leash-vcan: debug shell (exit it to power off)"
    setsid cttyhack sh
  fi
  poweroff -f
}

setup_failed() {
  echo "leash-vcan: setup failed: $*"
  finish 2
}

while read -r module; do
  insmod "/leash/modules/$module" || setup_failed "insmod $module"
done < /leash/modules.order

# MTU 72 (CANFD_MTU) before the link comes up, so CAN FD frames pass as well as classic ones.
for bus in vcan0 vcan1; do
  ip link add dev "$bus" type vcan || setup_failed "ip link add $bus"
  ip link set dev "$bus" mtu 72 || setup_failed "mtu 72 on $bus"
  ip link set dev "$bus" up || setup_failed "link up $bus"
done
echo "leash-vcan: ready uptime_s=$(uptime_s)"

rc=0
cd /tmp
while read -r name arguments; do
  echo "leash-vcan: begin $name"
  start_s=$(uptime_s)
  # shellcheck disable=SC2086 # the arguments are words, split on purpose
  timeout "$test_timeout_s" "/leash/tests/$name" $arguments < /dev/null
  test_rc=$?
  echo "leash-vcan: end $name rc=$test_rc seconds=$(awk "BEGIN { print $(uptime_s) - $start_s }")"
  [ "$test_rc" = 0 ] || rc=1
done < /leash/tests.list
finish "$rc"
