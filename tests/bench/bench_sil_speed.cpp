// Benchmark (prints numbers; asserts nothing about time): how much faster than real time the Bullet virtual platform
// runs the whole pick-and-place task, camera rendering, vision, controller, teacher and physics included, on one
// core. The goal is 400x, so that a sweep of a hundred runs takes minutes (docs/benchmarks.md); the ratio printed is
// against that.
//
//   bench_sil_speed [--rounds N] [--seed S] [--world FILE]

#include <chrono>
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "sim/runner/sil_scenario.hpp"
#include "sim/world/world_file.hpp"

int main(int argc, char** argv) {
  int rounds = 6;
  unsigned long long seed = 1;
  std::string world_file = LEASH_DEFAULT_WORLD;
  CLI::App app{"the Bullet platform's real-time factor on pick-and-place rounds"};
  app.add_option("--rounds", rounds, "rounds to run")->check(CLI::Range(1, 100000));
  app.add_option("--seed", seed, "seed of every random stream");
  app.add_option("--world", world_file, "world file (docs/world-format.md)")->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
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
  std::printf("  real-time factor %.0fx (goal 400x: ratio %.2f)\n", factor, factor / 400.0);
  return 0;
}
