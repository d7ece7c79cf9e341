#!/bin/sh
# The onboard controller with its CAN drivers, against the Bullet robot behind leash_sim_bridge on vcan0, is taught
# one lap of the circuit by the simulated teacher (docs/can/bridge.md). The bridge counts laps and corrections; the
# controller side reports what it learned and what crossed the bus. Every wait is bounded: the bridge stops after
# one lap or --max-s, the controller after --duration-s (and is sent SIGTERM when the bridge is done).
#
# The circuit's radius is 0.6 m here (1.2 m in SIL) so one lap fits in the guest's per-test cap at real time.
fail() {
  echo "FAIL: $*"
  echo "--- bridge"; cat /tmp/bridge_out.txt
  echo "--- controller"; cat /tmp/controller_out.txt
  exit 1
}
value() {  # value FILE KEY: the number after KEY= in FILE
  sed -n "s/^$2=//p" "$1" | head -1
}
at_least() {  # at_least FILE KEY MIN
  v=$(value "$1" "$2")
  [ -n "$v" ] || fail "$2 missing from $1"
  awk -v v="$v" -v m="$3" 'BEGIN { exit !(v + 0 >= m + 0) }' || fail "$2=$v, expected at least $3"
}

# A missing interface: both programs name it and exit 2.
for program in leash_sim_bridge leash_bridge_controller; do
  $program --interface can7 --frames /tmp/unused-frames > /tmp/missing.txt 2>&1
  rc=$?
  [ "$rc" = 2 ] || fail "$program on a missing interface: exit code $rc, expected 2"
  grep -q "can7" /tmp/missing.txt || fail "$program on a missing interface: $(cat /tmp/missing.txt)"
  echo "missing interface: $(cat /tmp/missing.txt)"
done

frames=/tmp/leash-camera
leash_sim_bridge --interface vcan0 --frames "$frames" --rounds 1 --radius-m 0.6 --max-s 50 \
  --report /tmp/bridge_report.txt > /tmp/bridge_out.txt 2>&1 &
bridge=$!
leash_bridge_controller --interface vcan0 --frames "$frames" --duration-s 55 > /tmp/controller_out.txt 2>&1 &
controller=$!
wait "$bridge"
bridge_rc=$?
kill -TERM "$controller" 2> /dev/null
wait "$controller"
controller_rc=$?
cat /tmp/bridge_out.txt
cat /tmp/controller_out.txt
[ "$controller_rc" = 0 ] || fail "controller exit code $controller_rc"
[ "$bridge_rc" = 0 ] || fail "bridge exit code $bridge_rc: no lap completed within --max-s"

# One lap completed and taught: the teacher corrected the robot, and the controller recruited place cells.
at_least /tmp/bridge_report.txt rounds_completed 1
at_least /tmp/bridge_report.txt corrections 1
at_least /tmp/controller_out.txt place_cells 1
at_least /tmp/controller_out.txt taught_steps 1
at_least /tmp/controller_out.txt moving_steps 1
# Every device's frames crossed: the axes took the wheel commands and sent estimates, the IO node's periodic
# frames went out, the pan servo was commanded, the camera's frames arrived.
at_least /tmp/bridge_report.txt left_axis_commands 1
at_least /tmp/bridge_report.txt right_axis_commands 1
at_least /tmp/bridge_report.txt wheel_command_steps 1
at_least /tmp/bridge_report.txt pan_commands 1
for frame in io_heartbeats compass_frames ultrasonic_frames pan_status_frames gripper_status_frames joystick_frames; do
  at_least /tmp/bridge_report.txt $frame 1
done
at_least /tmp/controller_out.txt camera_frames 1
[ "$(value /tmp/controller_out.txt bus_rx_decode_errors)" = 0 ] || fail "the controller refused frames"
[ "$(value /tmp/bridge_report.txt bus_rx_decode_errors)" = 0 ] || fail "the bridge refused frames"
echo "sim_bridge_round: ok"
