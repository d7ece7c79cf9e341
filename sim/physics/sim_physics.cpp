#include "sim/physics/sim_physics.hpp"

namespace leash::sim {

namespace {

/// A contact point this close (or overlapping) is a touch. Bullet keeps manifold points up to its contact
/// breaking threshold (a few centimetres) before the bodies meet; those are near misses, not collisions.
constexpr btScalar kTouchDistance_m = 0.001F;

/// Whether a contact manifold of `body` holds a touching point. The walls overlap at the room's corners and have
/// manifolds of their own, so each manifold is checked for the body.
bool touches_scene(btDispatcher& dispatcher, const btCollisionObject& body) {
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold& manifold = *dispatcher.getManifoldByIndexInternal(m);
    if (manifold.getBody0() != &body && manifold.getBody1() != &body) continue;
    for (int c = 0; c < manifold.getNumContacts(); ++c) {
      if (manifold.getContactPoint(c).getDistance() <= kTouchDistance_m) return true;
    }
  }
  return false;
}

}  // namespace

SimPhysics::SimPhysics(const WorldDescription& world, const RobotBodyParameters& robot)
    : scene_(world), robot_(scene_, Pose2D{world.start.x_m, world.start.y_m, world.start.heading_rad}, robot) {}

void SimPhysics::step(float dt_s) {
  robot_.step(dt_s);
  // maxSubSteps = 0 makes Bullet take one step of exactly dt_s.
  scene_.dynamics().stepSimulation(dt_s, 0);
  const bool touching = touches_scene(*scene_.dynamics().getDispatcher(), robot_.collision_object());
  if (touching && !in_contact_) ++collisions_;
  in_contact_ = touching;
}

}  // namespace leash::sim
