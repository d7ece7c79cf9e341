// Physics speed in the Fig. 4-like room at 200 Hz: the platform must run at >= 100x real time overall, so physics
// has to stay well under 1/20000 s a step. Hidden (tag [.]): timing is for a quiet machine, not for ctest. Run:
//   build/release/tests/sil/physics/test_sim_physics "[.benchmark]" -s
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

#include "tests/sil/physics/sim_rig.hpp"
#include "tests/sil/physics/test_worlds.hpp"

using namespace leash;
using namespace leash::sim;
using namespace leash::sim::test;

namespace {

constexpr long kSteps = 200000;  // 1000 s of sim time

/// Steps per wall second, the robot wandering against walls and blocks; with_sensors also reads compass and
/// ultrasonic every step (more often than the 20 Hz controller will).
double steps_per_second(bool with_sensors) {
  SimRig rig(fig4_like_room());
  float sink = 0.0F;
  const auto start = std::chrono::steady_clock::now();
  for (long step = 0; step < kSteps; ++step) {
    wander(rig, step);
    rig.step();
    if (with_sensors) sink += rig.compass.read().value + rig.ultrasonic.read().value;
  }
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  CHECK(std::isfinite(sink));
  return static_cast<double>(kSteps) / elapsed.count();
}

}  // namespace

TEST_CASE("Physics speed: steps per second at 200 Hz in the Fig. 4-like room", "[.benchmark]") {
  const double physics_only = steps_per_second(false);
  const double with_sensors = steps_per_second(true);
  WARN("physics only:        " << physics_only << " steps/s = " << physics_only / 200.0 << "x real time, "
                                << 1e6 / physics_only << " us/step");
  WARN("+ compass, ultrasonic: " << with_sensors << " steps/s = " << with_sensors / 200.0 << "x real time, "
                                 << 1e6 / with_sensors << " us/step");
  CHECK(physics_only > 20000.0);
}
