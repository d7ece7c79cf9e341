#pragma once
// The static world in Bullet: the room's four walls and its blocks as static boxes in one dynamics world, each
// tagged with what it is so that rays (the camera, the ultrasonic sensor) know which surface they hit. The robot's
// body (sim/physics/robot_body.hpp) is added to the same world in its own collision group, which rays skip.

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "sim/world/world_description.hpp"

namespace leash::sim {

enum class SurfaceKind : int { wall = 0, block = 1 };

struct SurfaceId {
  SurfaceKind kind = SurfaceKind::wall;
  int index = 0;  ///< the Wall for walls, the index in WorldDescription::blocks for blocks
};

struct RayHit {
  float distance_m = 0.0F;  ///< from the ray's origin
  btVector3 point{0, 0, 0};
  btVector3 normal{0, 0, 0};
  SurfaceId surface;
};

/// Collision groups: rays hit the scene, not the robot.
inline constexpr int kSceneGroup = 1;
inline constexpr int kRobotGroup = 2;

class BulletScene {
 public:
  explicit BulletScene(const WorldDescription& world);
  ~BulletScene();
  BulletScene(const BulletScene&) = delete;
  BulletScene& operator=(const BulletScene&) = delete;

  const WorldDescription& world() const { return world_; }
  btDiscreteDynamicsWorld& dynamics() { return *dynamics_; }

  /// Every scene surface crossed from `from` to `to`, nearest first (appended to `hits` after clearing it).
  void cast_all(const btVector3& from, const btVector3& to, std::vector<RayHit>& hits) const;
  /// The nearest scene surface from `from` to `to`; false when the ray hits nothing.
  bool cast_closest(const btVector3& from, const btVector3& to, RayHit& hit) const;
  /// Takes block `index` (of WorldDescription::blocks) out of the room or puts it back: an absent block is met by
  /// no ray and no body. Every block stands at first.
  void set_block_present(std::size_t index, bool present);
  bool block_present(std::size_t index) const { return block_present_[index]; }

  static constexpr float kWallThickness_m = 0.2F;

 private:
  void add_static_box(const btVector3& half_extents_m, const btTransform& pose, SurfaceId surface);
  static SurfaceId surface_of(const btCollisionObject* object);

  WorldDescription world_;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> objects_;  ///< the four walls, then the blocks in order
  std::vector<bool> block_present_;
};

}  // namespace leash::sim
