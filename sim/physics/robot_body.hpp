#pragma once
// The robot in Bullet: a velocity-driven cylinder in place of hinge-motor wheels (docs/design.md). Each physics step
// the wheel motors' actual speeds set the body's velocity along its heading; the contact solver then keeps the body
// out of walls and blocks. Wheels are not simulated as bodies, so a blocked robot's encoders keep turning, as
// real wheels slip against a wall. Ground truth (pose()) is for the simulator and the teacher, never the controller.

#include <btBulletDynamicsCommon.h>

#include <memory>

#include "firmware/control/drive_kinematics.hpp"
#include "firmware/io/command.hpp"
#include "firmware/io/device_values.hpp"
#include "sim/geometry/pose.hpp"
#include "sim/physics/bullet_scene.hpp"

namespace leash::sim {

struct RobotBodyParameters {
  float body_radius_m = 0.12F;             ///< a vertical cylinder: the footprint walls and blocks stop
  float body_height_m = 0.20F;
  float mass_kg = 2.0F;
  /// Wheel radius 0.035 m, track 0.20 m, max wheel speed 12 rad/s: the controller's own defaults, so the commands
  /// it computes mean on the virtual robot what they mean on the real one.
  DriveGeometry drive;
  float motor_time_constant_s = 0.05F;     ///< first-order lag from commanded to actual wheel speed; 0: none
};

class RobotBody {
 public:
  /// Adds the body to the scene's dynamics world, standing on the floor at `start`; the scene must outlive it.
  RobotBody(BulletScene& scene, const Pose2D& start, const RobotBodyParameters& parameters = {});
  ~RobotBody();
  RobotBody(const RobotBody&) = delete;
  RobotBody& operator=(const RobotBody&) = delete;

  /// Wheel speed set points, held until the next call; beyond the maximum wheel speed the motors saturate.
  void command_wheels(float left_radps, float right_radps);

  /// Advances the motors and encoders by dt_s and sets the body's velocity for the dynamics step that must follow
  /// (SimPhysics::step does both, in that order).
  void step(float dt_s);

  /// Ground truth: position of the body's axis on the floor, heading in [0, 2 pi).
  Pose2D pose() const;

  /// Encoder positions and actual wheel speeds, indexed by WheelSide.
  const WheelState& wheels() const { return wheels_; }

  const RobotBodyParameters& parameters() const { return parameters_; }
  /// The body as Bullet knows it, to tell its contacts from the scene's own (walls overlap at the corners).
  const btCollisionObject& collision_object() const { return *body_; }

 private:
  RobotBodyParameters parameters_;
  btDiscreteDynamicsWorld& dynamics_;
  std::unique_ptr<btCylinderShapeZ> shape_;
  std::unique_ptr<btRigidBody> body_;
  WheelCommand command_;
  WheelState wheels_;
};

}  // namespace leash::sim
