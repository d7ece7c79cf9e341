#include "sim/physics/bullet_scene.hpp"

#include <algorithm>

namespace leash::sim {

namespace {
// A surface id travels in btCollisionObject's user index: kind * kIndexRange + index.
constexpr int kIndexRange = 1 << 16;
// The walls are the first objects, the blocks follow in their order.
constexpr std::size_t kWallCount = 4;
}  // namespace

BulletScene::BulletScene(const WorldDescription& world)
    : world_(world),
      configuration_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(configuration_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()),
      dynamics_(std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                          configuration_.get())) {
  // The robot moves in the plane, driven by velocities: no gravity, no floor to rest on.
  dynamics_->setGravity(btVector3(0, 0, 0));

  const btScalar w = world.room_width_m;
  const btScalar d = world.room_depth_m;
  const btScalar half_h = world.wall_height_m / 2;
  const btScalar t = kWallThickness_m / 2;
  auto at = [](btScalar x, btScalar y, btScalar z) { return btTransform(btQuaternion::getIdentity(), btVector3(x, y, z)); };
  // Each wall's inner face lies on the room's boundary; the boxes overlap at the corners so no ray slips through.
  add_static_box({w / 2 + 2 * t, t, half_h}, at(w / 2, -t, half_h), {SurfaceKind::wall, static_cast<int>(Wall::south)});
  add_static_box({t, d / 2 + 2 * t, half_h}, at(w + t, d / 2, half_h), {SurfaceKind::wall, static_cast<int>(Wall::east)});
  add_static_box({w / 2 + 2 * t, t, half_h}, at(w / 2, d + t, half_h), {SurfaceKind::wall, static_cast<int>(Wall::north)});
  add_static_box({t, d / 2 + 2 * t, half_h}, at(-t, d / 2, half_h), {SurfaceKind::wall, static_cast<int>(Wall::west)});

  block_present_.assign(world.blocks.size(), true);
  for (std::size_t i = 0; i < world.blocks.size(); ++i) {
    const Block& block = world.blocks[i];
    const btTransform pose(btQuaternion(btVector3(0, 0, 1), block.yaw_rad),
                           btVector3(block.x_m, block.y_m, block.height_m / 2));
    add_static_box({block.size_x_m / 2, block.size_y_m / 2, block.height_m / 2}, pose,
                   {SurfaceKind::block, static_cast<int>(i)});
  }
}

BulletScene::~BulletScene() {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (i < kWallCount || block_present_[i - kWallCount]) dynamics_->removeCollisionObject(objects_[i].get());
  }
}

void BulletScene::set_block_present(std::size_t index, bool present) {
  if (block_present_[index] == present) return;
  btCollisionObject* object = objects_[kWallCount + index].get();
  if (present) {
    dynamics_->addCollisionObject(object, kSceneGroup, kRobotGroup | kSceneGroup);
  } else {
    dynamics_->removeCollisionObject(object);
  }
  block_present_[index] = present;
}

void BulletScene::add_static_box(const btVector3& half_extents_m, const btTransform& pose, SurfaceId surface) {
  shapes_.push_back(std::make_unique<btBoxShape>(half_extents_m));
  auto object = std::make_unique<btCollisionObject>();
  object->setCollisionShape(shapes_.back().get());
  object->setWorldTransform(pose);
  object->setUserIndex(static_cast<int>(surface.kind) * kIndexRange + surface.index);
  dynamics_->addCollisionObject(object.get(), kSceneGroup, kRobotGroup | kSceneGroup);
  objects_.push_back(std::move(object));
}

SurfaceId BulletScene::surface_of(const btCollisionObject* object) {
  const int code = object->getUserIndex();
  return {static_cast<SurfaceKind>(code / kIndexRange), code % kIndexRange};
}

void BulletScene::cast_all(const btVector3& from, const btVector3& to, std::vector<RayHit>& hits) const {
  hits.clear();
  btCollisionWorld::AllHitsRayResultCallback callback(from, to);
  callback.m_collisionFilterGroup = kSceneGroup;
  callback.m_collisionFilterMask = kSceneGroup;
  dynamics_->rayTest(from, to, callback);
  const btScalar length = (to - from).length();
  for (int k = 0; k < callback.m_collisionObjects.size(); ++k) {
    RayHit hit;
    hit.distance_m = static_cast<float>(callback.m_hitFractions[k] * length);
    hit.point = callback.m_hitPointWorld[k];
    hit.normal = callback.m_hitNormalWorld[k];
    hit.surface = surface_of(callback.m_collisionObjects[k]);
    hits.push_back(hit);
  }
  std::sort(hits.begin(), hits.end(), [](const RayHit& a, const RayHit& b) { return a.distance_m < b.distance_m; });
}

bool BulletScene::cast_closest(const btVector3& from, const btVector3& to, RayHit& hit) const {
  btCollisionWorld::ClosestRayResultCallback callback(from, to);
  callback.m_collisionFilterGroup = kSceneGroup;
  callback.m_collisionFilterMask = kSceneGroup;
  dynamics_->rayTest(from, to, callback);
  if (!callback.hasHit()) return false;
  hit.distance_m = static_cast<float>(callback.m_closestHitFraction * (to - from).length());
  hit.point = callback.m_hitPointWorld;
  hit.normal = callback.m_hitNormalWorld;
  hit.surface = surface_of(callback.m_collisionObject);
  return true;
}

}  // namespace leash::sim
