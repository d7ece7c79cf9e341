// Benchmark (prints numbers; asserts nothing about time): how much faster than real time the Bullet virtual platform
// runs the whole pick-and-place task, camera rendering, vision, controller, teacher and physics included, on one
// core. The goal is 100x; the ratio printed is against that.
//
//   bench_sil_speed [--rounds N] [--seed S] [--world FILE]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "sim/runner/sil_scenario.hpp"
#include "sim/world/world_file.hpp"

int main(int argc, char** argv) {
  int rounds = 6;
  unsigned long long seed = 1;
  std::string world_file = LEASH_DEFAULT_WORLD;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--rounds") == 0) rounds = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--seed") == 0) seed = std::strtoull(argv[i + 1], nullptr, 10);
    if (std::strcmp(argv[i], "--world") == 0) world_file = argv[i + 1];
  }
  const leash::sim::WorldLoad world = leash::sim::load_world_file(world_file);
  if (!world.ok()) {
    std::fprintf(stderr, "bench_sil_speed: %s\n", world.describe().c_str());
    return 2;
  }
  leash::sim::SimulationParameters simulation;
  simulation.devices.seed = seed;
  leash::sim::SilScenarioParameters parameters;
  parameters.kind = leash::sim::ScenarioKind::pick_and_place;
  leash::sim::SilScenario scenario(world.world(), simulation, parameters);

  const auto start = std::chrono::steady_clock::now();
  for (int round = 0; round < rounds; ++round) scenario.run_round();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double sim_s = scenario.simulation().time_s();
  const double factor = sim_s / wall_s;
  std::printf("pick-and-place, %d rounds, seed %llu: %.1f s simulated in %.2f s of wall time\n", rounds, seed, sim_s,
              wall_s);
  std::printf("  real-time factor %.0fx (goal 100x: ratio %.2f)\n", factor, factor / 100.0);
  return 0;
}
