#pragma once
// The physics half of the virtual platform: the static scene and the robot in one Bullet world, stepped together
// so that nobody can step one without the other or in the wrong order. The lockstep runner calls step() once per
// physics tick and advances the simulated clock by the same dt_s.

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

  BulletScene& scene() { return scene_; }
  const BulletScene& scene() const { return scene_; }
  RobotBody& robot() { return robot_; }
  const RobotBody& robot() const { return robot_; }

 private:
  BulletScene scene_;  // declared first: the robot leaves the dynamics world before the world goes
  RobotBody robot_;
};

}  // namespace leash::sim
