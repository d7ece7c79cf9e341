#!/bin/sh
# leash_runtime on vcan0 against leash_sim_bridge (docs/runtime.md), in two tests of the same boot, this one script
# registered twice (its name says which phase it is):
#   runtime_teach      the simulated teacher teaches one lap of the circuit; SIGTERM stops the motors (the
#                      bridge's axes are left idle at zero velocity as the runtime exits) and saves the memory
#   runtime_reproduce  leash_runtime restarts with the memory it saved, loads it, and the robot goes round the
#                      circuit again from it; the teacher still watches and corrects where the robot strays, and
#                      the corrections of both laps are printed
#   runtime_sil_memory leash_runtime starts from the memory leash_sil taught on the host (teach_in_sil.sh, in
#                      /leash/data) and the robot goes round the same circuit: the deployment of docs/deploy.md,
#                      with the bridge for the robot: a lap with no more corrections than leash_sil's own lap from
#                      that memory
# Two tests, not one: a lap is about 28 s at real time, and two do not fit in the guest's 60 s per test. Bounded:
# the bridge's --max-s 45, the waits below, the guest's cap.
dir=/tmp/runtime
frames=/tmp/leash-camera-runtime
mkdir -p "$dir"

fail() {
  echo "FAIL: $*"
  for file in "$dir"/bridge_out.txt "$dir"/runtime_out.txt; do
    [ -f "$file" ] && { echo "--- $file"; cat "$file"; }
  done
  [ -n "$runtime" ] && kill -KILL "$runtime" 2> /dev/null
  [ -n "$bridge" ] && kill -KILL "$bridge" 2> /dev/null
  echo "FAIL: $*"  # again, last: a log cut in its middle still says why
  exit 1
}
value() {  # value FILE KEY: the number after KEY= in FILE
  sed -n "s/^$2=//p" "$1" | head -1
}
expect() {  # expect FILE KEY VALUE
  v=$(value "$1" "$2")
  [ "$v" = "$3" ] || fail "$2=$v in $1, expected $3"
}
at_least() {  # at_least FILE KEY MIN
  v=$(value "$1" "$2")
  [ -n "$v" ] || fail "$2 missing from $1"
  awk -v v="$v" -v m="$3" 'BEGIN { exit !(v + 0 >= m + 0) }' || fail "$2=$v, expected at least $3"
}
wait_for() {  # wait_for FILE TEXT SECONDS PID: until TEXT is in FILE, the process PID ends, or SECONDS pass
  i=0
  while [ "$i" -lt $(($3 * 10)) ]; do
    grep -q "$2" "$1" 2> /dev/null && return 0
    kill -0 "$4" 2> /dev/null || return 1
    sleep 0.1
    i=$((i + 1))
  done
  return 1
}

# The robot's config, with the bridge's frame file for a camera. No SCHED_FIFO: the bridge (the robot's hardware
# here) must not wait behind the controller on the VM's two emulated vCPUs, which a loaded host slows down.
# stall_after_s 1.0 and recover_after_s 0.1 are margins for such a host (docs/runtime.md): with one vCPU the bridge's
# renderer held the runtime off for up to 0.4 s, and the default 0.5 s of good samples before driving again left
# the robot standing half the time.
cat > "$dir/robot.yaml" << EOF2
version: 1
devices: can
can:
  interface: vcan0
camera:
  source: shared_frame
  frame_file: $frames
control:
  rate_hz: 20
  realtime_priority: 0
  lock_memory: false
  check_timeout_s: 10
  stall_after_s: 1.0
  recover_after_s: 0.1
memory:
  file: $dir/memory.leash
  autosave_period_s: 5
EOF2

# start_pair LINGER_S: the bridge (one lap of the 0.6 m circuit, at most 45 s), then the runtime once the frame
# file is there.
start_pair() {
  # The last run's outputs go first: a background job truncates its file only once it runs, and the waits below
  # must not read the previous run's lines.
  rm -f "$frames" "$dir/bridge_out.txt" "$dir/runtime_out.txt" "$dir/bridge_report.txt"
  leash_sim_bridge --interface vcan0 --frames "$frames" --rounds 1 --radius-m 0.6 --max-s 45 --linger-s "$1" \
    --report "$dir/bridge_report.txt" > "$dir/bridge_out.txt" 2>&1 &
  bridge=$!
  wait_for "$dir/bridge_out.txt" "frames in" 10 "$bridge" || fail "the bridge did not start"
  leash_runtime run --config "$dir/robot.yaml" > "$dir/runtime_out.txt" 2>&1 &
  runtime=$!
  wait_for "$dir/runtime_out.txt" "running at" 15 "$runtime" || fail "the runtime did not start"
}

# stop_pair: SIGTERM to the runtime, which must exit 0; then to the bridge, whose report then shows what the
# runtime last told the axes.
stop_pair() {
  kill -TERM "$runtime"
  wait "$runtime"
  runtime_rc=$?
  runtime=
  kill -TERM "$bridge" 2> /dev/null
  wait "$bridge"
  bridge_rc=$?
  bridge=
  cat "$dir/bridge_out.txt" "$dir/runtime_out.txt"
  [ "$runtime_rc" = 0 ] || fail "runtime exit code $runtime_rc"
  [ "$bridge_rc" = 0 ] || fail "bridge exit code $bridge_rc: no lap within --max-s"
}

teach() {
  rm -f "$dir/memory.leash"

  # The bridge on a missing interface names it and exits 2.
  leash_sim_bridge --interface can7 --frames "$dir/unused-frames" > "$dir/missing_bridge.txt" 2>&1
  rc=$?
  [ "$rc" = 2 ] || fail "leash_sim_bridge on a missing interface: exit code $rc, expected 2"
  grep -q "can7" "$dir/missing_bridge.txt" || fail "bridge, missing interface: $(cat "$dir/missing_bridge.txt")"

  # A missing interface is named, and nothing starts.
  sed 's/interface: vcan0/interface: can7/' "$dir/robot.yaml" > "$dir/missing.yaml"
  leash_runtime run --config "$dir/missing.yaml" > "$dir/missing_out.txt" 2>&1
  rc=$?
  [ "$rc" = 1 ] || fail "leash_runtime on a missing interface: exit code $rc, expected 1"
  grep -q "configure: can can7" "$dir/missing_out.txt" || fail "missing interface: $(cat "$dir/missing_out.txt")"

  start_pair 20
  grep -q "starting with an empty memory" "$dir/runtime_out.txt" || fail "the runtime did not start empty"
  # check beside the running runtime (it only listens): every device of the bus and the camera ok. The table is one
  # probe at one instant, and in the VM the bridge's renderer can hold a wheel estimate (every 10 ms, stale after
  # 20) past its time (docs/can/bridge.md): a table with a device not ok is taken again, three at most.
  for attempt in 1 2 3; do
    leash_runtime check --config "$dir/robot.yaml" > "$dir/check_out.txt" 2>&1 || fail "check: $(cat "$dir/check_out.txt")"
    cat "$dir/check_out.txt"
    not_ok=""
    for device in io_node compass pan_servo ultrasonic gripper wheels joystick camera; do
      grep -q "^$device  *ok " "$dir/check_out.txt" || not_ok="$not_ok $device"
    done
    [ -z "$not_ok" ] && break
    echo "check, table $attempt of 3: not ok:$not_ok"
  done
  [ -z "$not_ok" ] || fail "check: not ok in three tables:$not_ok"
  wait_for "$dir/bridge_out.txt" "round 1 (object none) completed" 45 "$bridge" || fail "no lap within 45 s"
  stop_pair

  # The lap was taught, and the runtime's last word to both axes was zero velocity, then idle (AxisState 1).
  at_least "$dir/bridge_report.txt" rounds_completed 1
  at_least "$dir/bridge_report.txt" corrections 1
  for side in left right; do
    expect "$dir/bridge_report.txt" ${side}_axis_state 1
    expect "$dir/bridge_report.txt" ${side}_axis_setpoint_revps 0.000
  done
  at_least "$dir/runtime_out.txt" place_cells 1
  at_least "$dir/runtime_out.txt" taught_steps 1
  expect "$dir/runtime_out.txt" save_failures 0
  # Every device's frames crossed: the axes took the wheel commands, the IO node's periodic frames went out, the
  # pan servo was commanded, the camera's frames were published.
  for count in left_axis_commands right_axis_commands wheel_command_steps pan_commands io_heartbeats \
    compass_frames ultrasonic_frames pan_status_frames gripper_status_frames joystick_frames camera_frames; do
    at_least "$dir/bridge_report.txt" $count 1
  done
  [ "$(value "$dir/bridge_report.txt" bus_rx_decode_errors)" = 0 ] || fail "the bridge refused frames"
  [ "$(value "$dir/runtime_out.txt" bus_rx_decode_errors)" = 0 ] || fail "the runtime refused frames"
  stopped=$(grep -n "motors stopped (zero velocity, then idle)" "$dir/runtime_out.txt" | cut -d: -f1)
  saved=$(grep -n "memory: saved" "$dir/runtime_out.txt" | cut -d: -f1)
  [ -n "$stopped" ] && [ -n "$saved" ] && [ "$stopped" -lt "$saved" ] || fail "the motors were not stopped before the save"
  value "$dir/runtime_out.txt" place_cells > "$dir/taught_place_cells"
  value "$dir/bridge_report.txt" corrections > "$dir/taught_corrections"
  echo "runtime_teach: ok: $(cat "$dir/taught_place_cells") place cells, $(cat "$dir/taught_corrections") corrections"
}

reproduce() {
  [ -s "$dir/memory.leash" ] || fail "no memory saved by runtime_teach"
  taught=$(cat "$dir/taught_place_cells")

  start_pair 0
  grep -q "memory: loaded $dir/memory.leash: $taught place cells" "$dir/runtime_out.txt" ||
    fail "the runtime did not load the $taught place cells saved"
  wait_for "$dir/bridge_out.txt" "round 1 (object none) completed" 45 "$bridge" || fail "no lap within 45 s"
  stop_pair
  at_least "$dir/bridge_report.txt" rounds_completed 1
  at_least "$dir/runtime_out.txt" place_cells "$taught"
  echo "runtime_reproduce: ok: lap with $(value "$dir/bridge_report.txt" corrections) corrections" \
    "(teaching: $(cat "$dir/taught_corrections")), place cells $taught -> $(value "$dir/runtime_out.txt" place_cells)"
}

from_sil() {
  sil=/leash/data/sil-circuit
  [ -s "$sil.leash" ] || fail "no memory from leash_sil in $sil.leash"
  taught=$(value "$sil.txt" place_cells)
  sil_lap=$(value "$sil.txt" fresh_lap_corrections)
  sil_worst=$(value "$sil.txt" fresh_lap_corrections_worst)
  [ -n "$taught" ] && [ -n "$sil_lap" ] && [ -n "$sil_worst" ] || fail "$sil.txt: $(cat "$sil.txt")"
  cp "$sil.leash" "$dir/memory.leash"

  start_pair 0
  grep -q "memory: loaded $dir/memory.leash: $taught place cells" "$dir/runtime_out.txt" ||
    fail "the runtime did not load the $taught place cells leash_sil saved"
  wait_for "$dir/bridge_out.txt" "round 1 (object none) completed" 45 "$bridge" || fail "no lap within 45 s"
  stop_pair
  at_least "$dir/bridge_report.txt" rounds_completed 1
  corrections=$(value "$dir/bridge_report.txt" corrections)
  # At most one correction more than leash_sil's worst lap from the same memory, started the same way. One more:
  # leash_sil runs in lockstep, and here the runtime runs on the wall clock and, on a loaded host, misses its 50 ms
  # period and stops for late sensor frames, which leash_sil does not model. In 17 boots (2026-12-24, one vCPU:
  # 5-84 missed periods a lap) the bridge's lap needed 1 or 2 corrections 14 times and 3 once; twice more it failed
  # this test's old bound (leash_sil's seed-1 lap, 2) after a lap done in 21 s, so on its corrections (the count was
  # cut from those logs).
  awk -v c="$corrections" -v s="$sil_worst" 'BEGIN { exit !(c + 0 <= s + 1) }' ||
    fail "$corrections corrections on the bridge, at worst $sil_worst in leash_sil's laps from the same memory"
  echo "runtime_sil_memory: ok: lap with $corrections corrections from the memory leash_sil taught" \
    "(leash_sil's laps from it: $sil_lap for seed 1, $sil_worst at worst; its reproduction right after teaching:" \
    "$(value "$sil.txt" reproduction_corrections) in $(value "$sil.txt" reproduction_rounds) laps), place cells" \
    "$taught -> $(value "$dir/runtime_out.txt" place_cells), sensor_stop steps" \
    "$(value "$dir/runtime_out.txt" supervisor_sensor_stop_steps) of $(value "$dir/runtime_out.txt" steps)," \
    "overruns $(value "$dir/runtime_out.txt" overruns)"
}

case "$(basename "$0")" in
  runtime_teach) teach ;;
  runtime_reproduce) reproduce ;;
  runtime_sil_memory) from_sil ;;
  *) fail "run as runtime_teach, runtime_reproduce or runtime_sil_memory, not $0" ;;
esac
