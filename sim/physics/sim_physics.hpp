#pragma once
// The physics half of the virtual platform: the static scene and the robot in one Bullet world, stepped together
// so that nobody can step one without the other or in the wrong order. The lockstep runner calls step() once per
// physics tick and advances the simulated clock by the same dt_s. It also counts the robot's collisions: the
// controller slows down near an obstacle so that it never touches one, and a run is judged on that count.

#include <cstdint>

#include "sim/physics/bullet_scene.hpp"
#include "sim/physics/robot_body.hpp"
#include "sim/world/world_description.hpp"

namespace leash::sim {

class SimPhysics {
 public:
  /// The robot starts at world.start.
  explicit SimPhysics(const WorldDescription& world, const RobotBodyParameters& robot = {});

  /// Motors and body velocities first, then one Bullet step of exactly dt_s (no internal sub-stepping or
  /// interpolation: a run is a pure function of its inputs and its step sizes).
  void step(float dt_s);

  /// Times the robot's body has come into contact with a wall or a block (a contact lasting several steps
  /// counts once), since construction.
  std::uint32_t collisions() const { return collisions_; }
  /// Whether the body touched a wall or a block after the last step.
  bool in_contact() const { return in_contact_; }

  BulletScene& scene() { return scene_; }
  const BulletScene& scene() const { return scene_; }
  RobotBody& robot() { return robot_; }
  const RobotBody& robot() const { return robot_; }

 private:
  BulletScene scene_;  // declared first: the robot leaves the dynamics world before the world goes
  RobotBody robot_;
  std::uint32_t collisions_ = 0;
  bool in_contact_ = false;
};

}  // namespace leash::sim
