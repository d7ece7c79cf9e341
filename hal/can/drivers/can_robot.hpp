#pragma once
// The onboard robot on one CAN bus: a driver per CAN device, bound with the clock and the camera (not a CAN
// device: V4L2 on the robot, the bridge's frame file in simulation) into the hal::RobotIo the control loop uses.
//
//   SocketCanTransport bus;  CanRobot robot(bus, clock, camera);  bus.open("can0");  robot.wheels.start();
//   for (;;) { bus.poll(clock.now_s()); robot.io.apply(controller.step(robot.io.read_snapshot())); }

#include "hal/camera.hpp"
#include "hal/can/codec/node_ids.hpp"
#include "hal/can/drivers/can_compass.hpp"
#include "hal/can/drivers/can_gripper.hpp"
#include "hal/can/drivers/can_joystick.hpp"
#include "hal/can/drivers/can_pan_servo.hpp"
#include "hal/can/drivers/can_ultrasonic.hpp"
#include "hal/can/drivers/can_wheel_motors.hpp"
#include "hal/can/drivers/io_node_heartbeat.hpp"
#include "hal/clock.hpp"
#include "hal/robot_io.hpp"

namespace leash::hal::can {

struct CanRobot {
  /// Subscribes every driver (throws std::runtime_error when the bus refuses); bus, clock (the one of the bus's
  /// poll()) and camera must outlive it.
  CanRobot(CanBus& bus, Clock& clock, Camera& camera, const CanNodeIds& ids = {})
      : wheels(bus, clock, {.left_node_id = ids.left_axis, .right_node_id = ids.right_axis}),
        compass(bus, clock, IoNodeLink{.node_id = ids.io_node}),
        pan_servo(bus, clock, {.link = {.node_id = ids.io_node}}),
        ultrasonic(bus, clock, {.link = {.node_id = ids.io_node}}),
        gripper(bus, clock, {.link = {.node_id = ids.io_node}}),
        joystick(bus, clock, IoNodeLink{.node_id = ids.io_node}),
        heartbeat(bus, IoNodeLink{.node_id = ids.io_node}),
        io{.clock = clock,
           .compass = compass,
           .pan_servo = pan_servo,
           .ultrasonic = ultrasonic,
           .gripper = gripper,
           .wheels = wheels,
           .joystick = joystick,
           .camera = camera} {}
  CanRobot(const CanRobot&) = delete;
  CanRobot& operator=(const CanRobot&) = delete;

  CanWheelMotors wheels;
  CanCompass compass;
  CanPanServo pan_servo;
  CanUltrasonic ultrasonic;
  CanGripper gripper;
  CanJoystick joystick;
  IoNodeHeartbeat heartbeat;
  RobotIo io;
};

}  // namespace leash::hal::can
