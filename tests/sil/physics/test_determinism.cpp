// Same seed, same world, same inputs: the same poses and readings bit for bit; another seed: other compass noise.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

#include "tests/sil/physics/sim_rig.hpp"
#include "tests/sil/physics/test_worlds.hpp"

using namespace leash;
using namespace leash::sim;
using namespace leash::sim::test;

namespace {

struct Trace {
  std::vector<std::uint32_t> poses;      ///< x, y, heading of every step, as float bits
  std::vector<std::uint32_t> compass;    ///< every reading's bits
  std::vector<std::uint32_t> ultrasonic;
  std::vector<std::uint32_t> pan_angle;
  float closest_m = 1e9F;  ///< nearest the axis came to a wall or block: whether contacts were covered
};

/// 60 s of wandering in the Fig. 4-like room, against walls and blocks, with the pan servo sweeping.
Trace run(std::uint64_t seed) {
  SimRig rig(fig4_like_room(), seed);
  Trace trace;
  for (long step = 0; step < 12000; ++step) {
    wander(rig, step);
    if (step % 200 == 0) rig.pan_servo.command(step % 400 == 0 ? 2.5F : -2.5F, 6.0F);
    rig.step();
    const Pose2D pose = rig.robot().pose();
    trace.poses.insert(trace.poses.end(), {std::bit_cast<std::uint32_t>(pose.x_m), std::bit_cast<std::uint32_t>(pose.y_m),
                                           std::bit_cast<std::uint32_t>(pose.heading_rad)});
    trace.compass.push_back(std::bit_cast<std::uint32_t>(rig.compass.read().value));
    trace.ultrasonic.push_back(std::bit_cast<std::uint32_t>(rig.ultrasonic.read().value));
    trace.pan_angle.push_back(std::bit_cast<std::uint32_t>(rig.pan_servo.read().value.angle_rad));
    trace.closest_m = std::min(trace.closest_m, clearance_m(rig.physics.scene().world(), pose));
  }
  return trace;
}

}  // namespace

TEST_CASE("Determinism: two runs with the same seed are identical bit for bit") {
  const Trace first = run(42);
  const Trace second = run(42);
  CHECK(first.poses == second.poses);
  CHECK(first.compass == second.compass);
  CHECK(first.ultrasonic == second.ultrasonic);
  CHECK(first.pan_angle == second.pan_angle);
  // The run pressed on a wall or block (clearance within 5 mm of the body radius), so contacts are covered too.
  CHECK(first.closest_m < 0.125F);
}

TEST_CASE("Determinism: another seed changes the compass noise, not the physics") {
  const Trace first = run(42);
  const Trace other = run(43);
  CHECK(first.poses == other.poses);
  CHECK(first.ultrasonic == other.ultrasonic);
  int equal_readings = 0;
  for (std::size_t i = 0; i < first.compass.size(); ++i) equal_readings += first.compass[i] == other.compass[i] ? 1 : 0;
  CHECK(equal_readings < 10);
}
