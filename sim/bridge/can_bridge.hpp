#pragma once
// The Bullet robot on a CAN bus: the simulated devices of SimRobot answer as the real ones do, through the device
// side of hal/can/emulator (two ODrive axes, the IO node), so a controller on the other end of the bus, with its
// real CAN drivers, cannot tell it from the robot. The simulated teacher (sim/teacher) of the circuit or of
// pick-and-place holds the joystick, so that controller is taught as in SIL; the camera's frames go out through a
// frame file
// (shared_frame.hpp), as the robot's webcam is not on CAN either.
//
// Time: the physics runs in real time on CLOCK_MONOTONIC, sim time t maps to start_s + t, and each step() catches
// up with the ticks due by now. When the host cannot keep up (a tick costs more than it simulates), the world
// does not race to catch up: past max_lag_s it skips the lost time, counts it in slipped_s, and goes on from now,
// so frames and camera stamps stay on the wall clock the controller's side reads.
//
//   SocketCanTransport bus;  CanBridge bridge(bus, world, {}, clock.now_s(), &frames);  bus.open("vcan0");
//   for (;;) { const double now_s = clock.now_s(); bus.poll(now_s); bridge.step(now_s); sleep 1 ms; }

#include <cstdint>
#include <vector>

#include "firmware/control/teaching.hpp"
#include "hal/can/codec/node_ids.hpp"
#include "hal/can/emulator/io_node_device.hpp"
#include "hal/can/emulator/odrive_axis_device.hpp"
#include "hal/can/transport/can_bus.hpp"
#include "hal/linux/shared_frame.hpp"
#include "sim/runner/sil_scenario.hpp"
#include "sim/runner/sim_robot.hpp"
#include "sim/teacher/circuit_task.hpp"
#include "sim/teacher/heading_teacher.hpp"
#include "sim/teacher/standing_still.hpp"
#include "sim/teacher/pick_and_place_task.hpp"

namespace leash::sim::bridge {

struct CanBridgeParameters {
  ScenarioKind kind = ScenarioKind::circuit;
  hal::can::CanNodeIds ids;        ///< the drivers' defaults: axes 0 and 1, IO node 8
  SimRobotParameters robot;
  double physics_tick_s = 0.005;   ///< 200 Hz, as in SIL
  double teacher_period_s = 0.05;  ///< the teacher looks and moves the pad at the controller's 20 Hz
  double max_lag_s = 0.1;          ///< behind real time by more than this: skip the lost time (see above)
  /// How long the teacher holds a gripper button. In SIL a press lasts one step, read in lockstep; over the bus the
  /// controller samples Joystick frames on its own clock and would miss so short a press, so it is held as long as
  /// a hand would hold it, for several control steps (the controller acts on the press's first step only).
  double button_hold_s = 0.15;
  /// The joystick buttons the controller reads (its TeachingParameters): pick-and-place presses them.
  TeachingParameters teaching;
  HeadingTeacherParameters teacher;
  /// The circuit of SilScenarioParameters: a counter-clockwise loop of 1.2 m around the room's centre.
  CircuitTaskParameters circuit{3.0F, 3.0F, 1.2F};
  PickAndPlaceParameters pick_and_place;
};

/// One completed round: a lap of the circuit, or a pick-and-place round (fetch at P, drop, back to P).
struct BridgeRound {
  const char* object = "none";    ///< "none" (circuit), "small", "big"
  std::uint32_t corrections = 0;  ///< the teacher's corrections during the lap
  double sim_time_s = 0.0;        ///< at its end
};

struct BridgeCounters {
  std::uint64_t ticks = 0;
  double slipped_s = 0.0;               ///< real time the physics skipped because the host was too slow
  std::uint64_t pan_commands = 0;       ///< Pan_Command frames applied to the servo
  std::uint64_t gripper_commands = 0;   ///< Gripper_Command frames applied to the gripper
  std::uint64_t wheel_commands = 0;     ///< step() calls where an axis was in closed loop with a non-zero set point
};

class CanBridge {
 public:
  /// Subscribes the devices to the bus (throws std::runtime_error when it refuses) and builds the world (throws
  /// when a wall picture cannot be read or pick-and-place lacks its blocks, std::invalid_argument when physics_tick_s, teacher_period_s or max_lag_s
  /// is not positive and finite). `frames` may be nullptr (no camera consumer); it must outlive the bridge.
  CanBridge(hal::can::CanBus& bus, const WorldDescription& world, const CanBridgeParameters& parameters,
            double start_s, hal::SharedFrameWriter* frames);

  /// Applies the commands the bus's poll() delivered, moves the world on to now_s, and sends the frames due.
  void step(double now_s);

  const std::vector<BridgeRound>& rounds() const noexcept { return rounds_; }
  std::uint32_t corrections() const noexcept { return teacher_.corrections(); }
  double sim_time_s() const noexcept { return robot_.time_s(); }
  const BridgeCounters& counters() const noexcept { return counters_; }
  /// Ground truth, for the report and the tests.
  Pose2D pose() const noexcept { return robot_.pose(); }
  const hal::can::emulator::IoNodeDevice& io_node() const noexcept { return io_node_; }
  const hal::can::emulator::OdriveAxisDevice& axis(WheelSide side) const noexcept {
    return side == WheelSide::left ? left_ : right_;
  }

 private:
  void apply_commands();
  void tick();
  Guidance guide();
  void teach();
  void update_readings();

  CanBridgeParameters parameters_;
  SimRobot robot_;
  hal::can::emulator::OdriveAxisDevice left_;
  hal::can::emulator::OdriveAxisDevice right_;
  hal::can::emulator::IoNodeDevice io_node_;
  hal::SharedFrameWriter* frames_;
  HeadingTeacher teacher_;
  StandingStill standing_still_;
  CircuitTask circuit_;
  PickAndPlaceTask pick_and_place_;
  double clock_offset_s_;  ///< CLOCK_MONOTONIC time = sim time + this
  std::uint64_t ticks_per_teach_;
  std::uint64_t pan_commands_seen_ = 0;
  std::uint64_t gripper_commands_seen_ = 0;
  std::uint32_t corrections_at_round_start_ = 0;
  GripperAction held_press_ = GripperAction::hold_current;
  double press_released_s_ = 0.0;
  std::vector<BridgeRound> rounds_;
  BridgeCounters counters_;
};

}  // namespace leash::sim::bridge
