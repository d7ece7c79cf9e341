# leash_runtime's config (docs/runtime.md lists every key, its default and its range). The systemd unit runs
#   /usr/bin/leash_runtime run --config /etc/leash/robot.yaml
# Check it on the robot with: leash_runtime check --config /etc/leash/robot.yaml
version: 1

# can: the robot's CAN bus; in_memory: devices that answer ok and never move (tests, benchmarks).
devices: can

can:
  interface: can0
  left_axis_node: 0     # the left wheel's ODrive axis (axis.config.can.node_id)
  right_axis_node: 1
  io_node: 8            # the IO node (compass, pan servo, ultrasonic, gripper, joystick)

camera:
  source: v4l2          # v4l2, shared_frame (the CAN bridge's frame file) or synthetic
  device: /dev/video0

joystick:
  source: can           # the IO node's; evdev: a host gamepad, then give device (and optionally the codes below)
  # source: evdev
  # device: /dev/input/by-id/usb-Logitech_Gamepad-event-joystick
  # turn_axis_code: 0   # ABS_X
  # invert_turn: true   # stick left turns counter-clockwise
  # button_codes: [304, 305, 307]   # buttons 0, 1, 2 (close small, close big, open): BTN_SOUTH, BTN_EAST, BTN_NORTH
  # reopen_after_s: 1   # an unplugged pad is looked for again this often
  # source: remote      # remote teaching over DDS Security (docs/runtime.md), then:
  # credentials: /etc/leash/credentials   # what host/telemetry/security/make-credentials.sh made
  # domain_id: 8        # its own, not telemetry's
  # cyclone_config: /etc/leash/cyclonedds.xml

control:
  rate_hz: 20
  realtime_priority: 50 # SCHED_FIFO; 0: do not ask
  lock_memory: true
  check_timeout_s: 3
  stall_after_s: 0.15   # a loop this late: the watchdog stops the motors, the supervisor latches until SIGUSR2
  recover_after_s: 0.5  # sensors good this long before driving again
  teaching: false       # true while a teacher teaches: losing the joystick then stops the robot

controller:
  cruise_speed_mps: 0.15
  turn_gain_radps: 1.5
  max_turn_rate_radps: 0.6
  full_rate_turn_around: true  # true: beyond a quarter turn of error turn on the spot, at the clip near pi
  slow_down_range_m: 0.6
  stop_range_m: 0.2
  obstacle_range_m: 0.5
  place_recruitment_floor: 0.4
  panorama_weight: 0.5    # PC^R <- w * the new panorama's recognition + (1 - w) * PC^R
  steering_blend: 0.25    # steer by the couples within this much PC^I of the winner (0: the winner alone)
  steering_window_rad: 1.0  # ...whose orientation is within this of the winner's
  model: leash  # ours; paper: Sec. II as written; +switch / -switch to change one (docs/model.md)
  joystick_dead_zone: 0.15
  joystick_turn_rate_radps: 1.0
  wheel_radius_m: 0.035
  track_width_m: 0.2
  max_wheel_speed_radps: 12

memory:
  file: /var/lib/leash/memory.leash
  autosave_period_s: 60

log:
  level: info           # error, warning, notice, info or debug (every supervisor transition); docs/runtime.md#logging

telemetry:
  enabled: false
  domain_id: 0
  # cyclone_config: /etc/leash/cyclonedds.xml
