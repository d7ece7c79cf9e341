#pragma once
// The physics and every simulated device but the camera, stepped in lockstep at 200 Hz as the platform runs them;
// the encoders read the wheels' turn exactly.

#include <cmath>
#include <cstdint>

#include "sim/devices/sim_clock.hpp"
#include "sim/devices/sim_compass.hpp"
#include "sim/devices/sim_gripper.hpp"
#include "sim/devices/sim_pan_servo.hpp"
#include "sim/devices/sim_ultrasonic.hpp"
#include "sim/devices/sim_wheel_motors.hpp"
#include "sim/physics/sim_physics.hpp"

namespace leash::sim::test {

inline constexpr float kPhysicsStep_s = 0.005F;  ///< 200 Hz, docs/design.md's suggested physics rate

struct SimRig {
  explicit SimRig(const WorldDescription& world, std::uint64_t seed = 1, const SimCompassParameters& compass_parameters = {})
      : physics(world),
        wheels(physics.robot(), clock, 1, SimWheelMotorsParameters{.odometry_scale_sigma = 0.0F}),
        compass(physics.robot(), clock, seed, compass_parameters),
        ultrasonic(physics.scene(), physics.robot(), clock),
        pan_servo(clock),
        gripper(clock) {}

  void step() {
    physics.step(kPhysicsStep_s);
    pan_servo.step(kPhysicsStep_s);
    gripper.step(kPhysicsStep_s);
    clock.advance(kPhysicsStep_s);
  }

  /// Steps for duration_s, calling after_step() after each step.
  template <class AfterStep>
  void run_for(float duration_s, AfterStep&& after_step) {
    const long steps = std::lround(duration_s / kPhysicsStep_s);
    for (long i = 0; i < steps; ++i) {
      step();
      after_step();
    }
  }
  void run_for(float duration_s) {
    run_for(duration_s, [] {});
  }

  const RobotBody& robot() const { return physics.robot(); }

  SimPhysics physics;
  SimClock clock;
  SimWheelMotors wheels;
  SimCompass compass;
  SimUltrasonic ultrasonic;
  SimPanServo pan_servo;
  SimGripper gripper;
};

/// A scripted drive that roams the Fig. 4-like room, bumping into walls and blocks: a new turn every 0.5 s taken
/// from the step count alone, so every run gets the same inputs. Call it before each step.
inline void wander(SimRig& rig, long step) {
  constexpr long kStepsPerTurn = 100;
  if (step % kStepsPerTurn != 0) return;
  const float turn = std::sin(0.37F * static_cast<float>(step / kStepsPerTurn));
  rig.wheels.command(10.0F - 6.0F * turn, 10.0F + 6.0F * turn);
}

}  // namespace leash::sim::test
