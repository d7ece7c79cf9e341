// The receive and transmit paths allocate nothing: with every driver and the emulated devices on vcan0, half a
// second of polling, dispatching, reading and commanding (20 ms of frames from 9 periodic messages, a command to
// every actuator each 50 ms step) makes no heap allocation on either side of the bus.
#include <cstddef>

#include <catch2/catch.hpp>

#include "hal/can/drivers/can_compass.hpp"
#include "hal/can/drivers/can_gripper.hpp"
#include "hal/can/drivers/can_joystick.hpp"
#include "hal/can/drivers/can_pan_servo.hpp"
#include "hal/can/drivers/can_ultrasonic.hpp"
#include "hal/can/drivers/can_wheel_motors.hpp"
#include "hal/can/drivers/io_node_heartbeat.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/vcan/can_rig.hpp"

namespace can = leash::hal::can;
using leash::vcan_test::CanRig;

TEST_CASE("vcan fixed memory: polling, dispatching, reading and commanding allocate nothing") {
  CanRig rig;
  can::CanWheelMotors wheels(rig.leash_bus, rig.clock);
  can::CanPanServo pan(rig.leash_bus, rig.clock);
  can::CanCompass compass(rig.leash_bus, rig.clock);
  can::CanUltrasonic ultrasonic(rig.leash_bus, rig.clock);
  can::CanGripper gripper(rig.leash_bus, rig.clock);
  can::CanJoystick joystick(rig.leash_bus, rig.clock);
  can::IoNodeHeartbeat node(rig.leash_bus);
  rig.open();
  wheels.start();
  rig.run(0.3);

  int ok_reads = 0;
  const std::uint64_t dispatched_before = rig.leash_bus.counters().rx.dispatched;
  const double start_s = rig.clock.now_s();
  double next_control_s = start_s;
  leash::test::start_counting_allocations();
  while (rig.clock.now_s() - start_s < 0.5) {
    rig.step();
    if (rig.clock.now_s() >= next_control_s) {
      next_control_s += 0.05;
      wheels.command(1.0F, -1.0F);
      pan.command(0.3F, 6.0F);
      gripper.command({leash::GripperAction::close_big, 0.06F});
      ok_reads += wheels.read().ok() + pan.read().ok() + compass.read().ok() + ultrasonic.read().ok() +
                  gripper.read().ok() + joystick.read().ok();
    }
    leash::vcan_test::sleep_s(0.0005);
  }
  const std::size_t allocations = leash::test::stop_counting_allocations();
  CHECK(allocations == 0);
  CHECK(ok_reads > 0);
  CHECK(rig.leash_bus.counters().rx.dispatched - dispatched_before > 100);
  CHECK(rig.devices.io_node()->commands().gripper_commands > 5);
}
