// Place cells on the Bullet platform, with real rendered images: a place cell answers at its own spot whichever way
// the robot faces there. The pan sweep is aimed at compass azimuths for this (firmware/control/pan_sweep.hpp).
// Measured here (seed 5): 1.00 at the learned heading (the very same images and noise), 0.75-0.81 at the headings
// 60 degrees apart, 0.61-0.63 at those in between, where the shot behind the robot is taken 10 degrees from where it
// was learned (the servo's 170 degree travel). With the angles fixed on the body, a cell fell to 0.46 at 30 degrees
// from its learned heading; with a pass re-aimed at every step, the sweep never completed at headings that put an
// azimuth right behind the robot (activity 0).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "firmware/common/angles.hpp"
#include "sim/runner/probes.hpp"
#include "sim/runner/simulation.hpp"
#include "sim/world/world_file.hpp"

using namespace leash;
using namespace leash::sim;

namespace {

constexpr double kSweepS = 4.0;  // standing still this long gives at least one full pan sweep

WorldDescription world_with_start(float x_m, float y_m, float heading_rad) {
  const WorldLoad load = load_world_file(std::string(LEASH_WORLDS_DIR) + "/fig4.yaml");
  REQUIRE(load.ok());
  WorldDescription world = load.world();
  world.start = {x_m, y_m, heading_rad};
  return world;
}

}  // namespace

TEST_CASE("a place cell answers at its spot whatever the robot's heading") {
  const float x_m = 2.0F;
  const float y_m = 3.5F;
  SimulationParameters parameters;
  parameters.devices.seed = 5;
  // Teach one couple at the spot, facing east: stand through a sweep, then a short deflection of the joystick
  // (an interaction with no place cell yet recruits one).
  Simulation teaching(world_with_start(x_m, y_m, 0.0F), parameters);
  teaching.hold_wheels(true);
  while (teaching.time_s() < kSweepS) teaching.step();
  teaching.set_joystick(0.5F, GripperAction::hold_current);
  for (int step = 0; step < 3; ++step) teaching.step();
  teaching.set_joystick(0.0F, GripperAction::hold_current);
  const auto& network = teaching.controller().navigator().network();
  REQUIRE(network.place_cells.size() == 1);

  const std::vector<float> activity =
      measure_heading_response(world_with_start(x_m, y_m, 0.0F), parameters, network, 0, {x_m, y_m, 0.0F}, 12, kSweepS);
  REQUIRE(activity.size() == 12);
  for (std::size_t k = 0; k < activity.size(); ++k) std::printf("heading %3zu deg: activity %.2f\n", 30 * k, activity[k]);
  const float at_learned = activity[0];
  const float lowest = *std::min_element(activity.begin(), activity.end());
  CHECK(at_learned > 0.9F);
  CHECK(lowest > 0.55F);
}
