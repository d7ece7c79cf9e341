#include "sim/physics/robot_body.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "firmware/common/angles.hpp"

namespace leash::sim {

namespace {
constexpr auto kLeft = static_cast<std::size_t>(WheelSide::left);
constexpr auto kRight = static_cast<std::size_t>(WheelSide::right);
}  // namespace

RobotBody::RobotBody(BulletScene& scene, const Pose2D& start, const RobotBodyParameters& parameters)
    : parameters_(parameters),
      dynamics_(scene.dynamics()),
      shape_(std::make_unique<btCylinderShapeZ>(btVector3(parameters.body_radius_m, parameters.body_radius_m,
                                                          parameters.body_height_m / 2))) {
  btVector3 inertia(0, 0, 0);
  shape_->calculateLocalInertia(parameters.mass_kg, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(parameters.mass_kg, nullptr, shape_.get(), inertia);
  info.m_startWorldTransform = btTransform(btQuaternion(btVector3(0, 0, 1), start.heading_rad),
                                           btVector3(start.x_m, start.y_m, parameters.body_height_m / 2));
  // A frictionless round shell: pressed against a wall at an angle, the body slides along it instead of sticking.
  info.m_friction = 0;
  info.m_restitution = 0;
  body_ = std::make_unique<btRigidBody>(info);
  // Planar motion: no lift, no tipping; the floor is implied.
  body_->setLinearFactor(btVector3(1, 1, 0));
  // No rotation by contacts either. Frictionless contacts on a round shell act through its axis, so the true torque
  // is zero and only the wheels turn the robot; but Bullet's cached contact points turn with the body and invent a
  // torque that feeds itself (measured with angular factor (0, 0, 1): 14 degrees of yaw in 8 s pushing head-on into
  // a wall). step() sets the angular velocity directly, which the factor does not limit.
  body_->setAngularFactor(btVector3(0, 0, 0));
  // A robot at rest must wake up on the next command without anyone touching it.
  body_->setActivationState(DISABLE_DEACTIVATION);
  dynamics_.addRigidBody(body_.get(), kRobotGroup, kSceneGroup);
}

RobotBody::~RobotBody() { dynamics_.removeRigidBody(body_.get()); }

void RobotBody::command_wheels(float left_radps, float right_radps) {
  const float limit = parameters_.drive.max_wheel_speed_radps;
  command_ = {std::clamp(left_radps, -limit, limit), std::clamp(right_radps, -limit, limit)};
}

void RobotBody::step(float dt_s) {
  // The exact solution of the first-order lag over dt_s, so the response does not depend on the step size.
  const float tau_s = parameters_.motor_time_constant_s;
  const float remaining = tau_s > 0.0F ? std::exp(-dt_s / tau_s) : 0.0F;
  const std::array<float, 2> targets{command_.left_radps, command_.right_radps};
  for (std::size_t side = 0; side < targets.size(); ++side) {
    float& speed = wheels_.velocity_radps[side];
    speed = targets[side] + (speed - targets[side]) * remaining;
    wheels_.position_rad[side] += speed * dt_s;
  }

  const float r_m = parameters_.drive.wheel_radius_m;
  const float left = wheels_.velocity_radps[kLeft];
  const float right = wheels_.velocity_radps[kRight];
  const float forward_mps = r_m * (left + right) / 2.0F;
  const float turn_radps = r_m * (right - left) / parameters_.drive.track_width_m;
  // The body's x axis is its heading; it stays in the floor plane because nothing but this line ever turns the
  // body, and only about z.
  const btVector3 heading = body_->getWorldTransform().getBasis().getColumn(0);
  body_->setLinearVelocity(btVector3(heading.x(), heading.y(), 0) * forward_mps);
  body_->setAngularVelocity(btVector3(0, 0, turn_radps));
}

Pose2D RobotBody::pose() const {
  const btTransform& transform = body_->getWorldTransform();
  const btVector3 heading = transform.getBasis().getColumn(0);
  return {transform.getOrigin().x(), transform.getOrigin().y(), wrap_to_two_pi(std::atan2(heading.y(), heading.x()))};
}

}  // namespace leash::sim
