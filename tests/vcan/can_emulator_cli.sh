#!/bin/sh
# leash_can_emulator as a program on vcan0, watched and driven with can-utils: a missing interface is refused with a
# message naming it and exit code 2; on vcan0 it sends both axes' heartbeats (with firmware 0.5.2's bit 31) and
# estimates and the IO node's frames; Set_Controller_Mode, Set_Axis_State and Set_Input_Vel from cansend put axis 0
# in closed loop; SIGTERM ends it with exit code 0 and its transport's counters. Every wait is bounded (candump -T,
# --duration-s): the emulator's 30 s is a cap for a guest starved by a loaded host, not the test's length.
emulator=
fail() {
  echo "FAIL: $*"
  [ -n "$emulator" ] && kill -KILL "$emulator" 2> /dev/null  # its frames must not reach the next test
  exit 1
}

leash_can_emulator --interface can7 --duration-s 1 > /tmp/emulator_missing.txt 2>&1
rc=$?
[ "$rc" = 2 ] || fail "missing interface: exit code $rc, expected 2"
missing=$(cat /tmp/emulator_missing.txt)
echo "$missing" | grep -q "can7" || fail "missing interface: no message naming it: $missing"
echo "missing interface: $missing"

leash_can_emulator --interface vcan0 --duration-s 30 > /tmp/emulator_out.txt 2>&1 &
emulator=$!
sleep 1
candump -n 300 -T 2000 vcan0 > /tmp/dump_idle.txt
expect() {
  grep -Eq "vcan0 +$2" "$1" || fail "$3: no line like '$2' in $1: $(head -5 "$1")"
}
expect /tmp/dump_idle.txt "001 +\[8\] +00 00 00 00 01 00 00 80" "axis 0 heartbeat, idle, bit 31 set"
expect /tmp/dump_idle.txt "029 +\[8\]" "axis 1 encoder estimates"
expect /tmp/dump_idle.txt "101 +\[8\]" "IO node heartbeat"
expect /tmp/dump_idle.txt "105 +\[8\]" "compass"
expect /tmp/dump_idle.txt "108 +\[8\]" "joystick"

cansend vcan0 00B#0200000001000000  # velocity control, passthrough
cansend vcan0 007#0800000000000000  # closed-loop control
cansend vcan0 00D#0000803F00000000  # 1.0 rev/s
candump -n 150 -T 2000 vcan0 > /tmp/dump_closed.txt
expect /tmp/dump_closed.txt "001 +\[8\] +00 00 00 00 08 00 00 80" "axis 0 heartbeat, closed loop"

kill -TERM "$emulator"
wait "$emulator"
rc=$?
[ "$rc" = 0 ] || fail "emulator exit code $rc: $(cat /tmp/emulator_out.txt)"
grep -q "rx frames 3 dispatched 3 " /tmp/emulator_out.txt || fail "emulator counters: $(cat /tmp/emulator_out.txt)"
cat /tmp/emulator_out.txt
echo "can_emulator_cli: ok"
