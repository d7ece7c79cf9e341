#include "sim/physics/sim_physics.hpp"

namespace leash::sim {

SimPhysics::SimPhysics(const WorldDescription& world, const RobotBodyParameters& robot)
    : scene_(world), robot_(scene_, Pose2D{world.start.x_m, world.start.y_m, world.start.heading_rad}, robot) {}

void SimPhysics::step(float dt_s) {
  robot_.step(dt_s);
  // maxSubSteps = 0 makes Bullet take one step of exactly dt_s.
  scene_.dynamics().stepSimulation(dt_s, 0);
}

}  // namespace leash::sim
