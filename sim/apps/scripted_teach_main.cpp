// The scripted-signal teaching scenario: a scripted teacher teaches the learning navigator to drive loops around a
// circle, counter-clockwise with the gripper open and clockwise while it holds a small object; the same places must
// then give different orientations for the two gripper states. Prints the learning curve (corrections per lap).
//
//   leash_scripted_teach [--seed N] [--max-laps N]

#include <cstdio>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "firmware/common/capacity.hpp"
#include "sim/scripted/scripted_scenario.hpp"

namespace {

using leash::GripperWidthClass;
using Scenario = leash::sim::ScriptedScenario<leash::DefaultCapacity>;

struct Options {
  std::uint64_t seed = 1;
  int max_laps = 60;
};

const char* name(GripperWidthClass gripper) {
  switch (gripper) {
    case GripperWidthClass::open: return "open";
    case GripperWidthClass::small_object: return "small";
    case GripperWidthClass::big_object: return "big";
  }
  return "?";
}

void print(const leash::sim::LapResult& lap) {
  std::printf("%4d  %-6s %11u  %-9s %11zu %9zu %11zu %10.1f\n", lap.lap, name(lap.gripper), lap.corrections,
              lap.completed ? "yes" : "TIMEOUT", lap.place_cells, lap.contexts, lap.prototypes, lap.sim_time_s);
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"leash scripted teaching: loops in a synthetic landmark world, no physics or images"};
  app.add_option("--seed", options.seed, "seed of the landmark world and the teacher");
  app.add_option("--max-laps", options.max_laps, "give up after this many laps")->check(CLI::Range(1, 100000));
  CLI11_PARSE(app, argc, argv);

  leash::sim::ScriptedScenarioParameters parameters;
  parameters.world.seed = options.seed;
  auto scenario = std::make_unique<Scenario>(parameters, leash::sim::scripted_navigator_parameters());

  std::printf("leash scripted teaching: loops counter-clockwise with the gripper open, clockwise with a small object\n");
  std::printf("seed %llu\n\n", static_cast<unsigned long long>(options.seed));
  std::printf("%4s  %-6s %11s  %-9s %11s %9s %11s %10s\n", "lap", "grip", "corrections", "completed", "place_cells",
              "contexts", "prototypes", "sim_time_s");

  // Phase 1 and 2 teach each gripper state until two laps in a row need no correction; phase 3 alternates the two
  // until both pass together, which shows the contexts keep both behaviours.
  int laps = 0;
  auto teach = [&](GripperWidthClass gripper) {
    int clean = 0;
    while (clean < 2 && laps < options.max_laps) {
      const leash::sim::LapResult lap = scenario->run_lap(gripper);
      ++laps;
      print(lap);
      clean = (lap.completed && lap.corrections == 0) ? clean + 1 : 0;
    }
  };
  teach(GripperWidthClass::open);
  teach(GripperWidthClass::small_object);
  bool learned = false;
  while (!learned && laps + 2 <= options.max_laps) {
    const leash::sim::LapResult open = scenario->run_lap(GripperWidthClass::open);
    const leash::sim::LapResult small = scenario->run_lap(GripperWidthClass::small_object);
    laps += 2;
    print(open);
    print(small);
    learned = open.completed && small.completed && open.corrections == 0 && small.corrections == 0;
  }

  const auto& counters = scenario->navigator().state().counters;
  std::printf("\n%s after %d laps: %u corrections in all, %u correction phases, %zu place cells, %zu contexts\n",
              learned ? "LEARNED" : "NOT LEARNED", laps, scenario->teacher().corrections(), counters.corrections,
              scenario->navigator().network().place_cells.size(), scenario->navigator().network().contexts.size());
  return learned ? 0 : 1;
}
