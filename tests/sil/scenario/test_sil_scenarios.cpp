// The SIL scenarios on the Bullet virtual platform, for real: Bullet physics, ray-cast camera images, the
// firmware's own vision and model, the simulated teacher.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "host/config/model_description_text.hpp"
#include "sim/runner/probes.hpp"
#include "sim/runner/round_statistics.hpp"
#include "sim/runner/run_report.hpp"
#include "sim/runner/sil_scenario.hpp"
#include "sim/world/world_file.hpp"

using namespace leash::sim;

namespace {

WorldDescription world_named(const std::string& file) {
  const WorldLoad world = load_world_file(std::string(LEASH_WORLDS_DIR) + "/" + file);
  REQUIRE(world.ok());
  return world.world();
}
WorldDescription fig4_world() { return world_named("fig4.yaml"); }

/// A scenario running the model `model` (firmware/control/model_description.hpp).
std::unique_ptr<SilScenario> scenario(ScenarioKind kind, std::uint64_t seed, const std::string& model = "leash") {
  SimulationParameters simulation;
  simulation.devices.seed = seed;
  std::string error;
  const std::optional<leash::ModelDescription> description = leash::parse_model_description(model, error);
  REQUIRE(description.has_value());
  leash::apply_model_description(*description, simulation.controller);
  SilScenarioParameters parameters;
  parameters.kind = kind;
  return std::make_unique<SilScenario>(fig4_world(), simulation, parameters);
}

/// Teaching rounds, each checked completed, until teaching_complete() (two clean rounds a kind) or 40 rounds.
std::vector<RoundReport> teach(SilScenario& run) {
  std::vector<RoundReport> teaching;
  while (teaching.size() < 40 && !teaching_complete(run, teaching, 2)) {
    teaching.push_back(run.run_round());
    CHECK(teaching.back().completed);
  }
  return teaching;
}

struct PlaceCellCounts {
  std::array<int, 3> taught_at{};  ///< couples taught at each gripper width (open, small, big)
  int copies = 0;                  ///< couples on a known place
};

/// The run's place-cell records (run-data.json's place_cells) agree with its network: one per cell, and a couple
/// recorded as a copy shares its place with an older cell.
PlaceCellCounts check_place_cell_records(const SilScenario& run) {
  const auto& cells = run.simulation().controller().navigator().network().place_cells;
  REQUIRE(run.place_cells().size() == cells.size());
  PlaceCellCounts counts;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const PlaceCellRecord& record = run.place_cells()[i];
    ++counts.taught_at[static_cast<std::size_t>(record.gripper)];
    if (record.copy_of == leash::kNone) continue;
    ++counts.copies;
    CAPTURE(i, record.copy_of);
    REQUIRE(static_cast<std::size_t>(record.copy_of) < i);
    CHECK(cells.same_place(static_cast<std::size_t>(record.copy_of), i));
  }
  return counts;
}

}  // namespace

TEST_CASE("a SIL run with the same seed gives the same trajectory, bit for bit, and two seeds differ") {
  auto hash_after_two_rounds = [](std::uint64_t seed) {
    auto run = scenario(ScenarioKind::circuit, seed);
    run->run_round();
    run->run_round();
    return run->trajectory_hash();
  };
  const std::uint64_t first = hash_after_two_rounds(7);
  CHECK(hash_after_two_rounds(7) == first);
  CHECK(hash_after_two_rounds(8) != first);
}

TEST_CASE("the circuit is learned: two rounds in a row without correction within 20 rounds (seeds 1-10: 4-7)") {
  auto run = scenario(ScenarioKind::circuit, 1);
  int clean = 0;
  int rounds = 0;
  std::uint32_t first_round_corrections = 0;
  while (clean < 2 && rounds < 20) {
    const RoundReport round = run->run_round();
    if (rounds == 0) first_round_corrections = round.corrections;
    ++rounds;
    CHECK(round.completed);
    clean = round.corrections == 0 ? clean + 1 : 0;
  }
  CHECK(clean == 2);
  CHECK(first_round_corrections > 3);  // there was something to learn
  const auto& network = run->simulation().controller().navigator().network();
  CHECK(network.place_cells.size() > 10);
  CHECK(run->place_cells().size() == network.place_cells.size());
}

TEST_CASE("a pick-and-place round fetches at P, drops at A (small object) and comes back to P") {
  auto run = scenario(ScenarioKind::pick_and_place, 1);
  const RoundReport first = run->run_round();
  CHECK(first.completed);
  CHECK(first.object == "small");
  CHECK(run->simulation().gripper().width_m() > 0.09F);  // opened again at A
  const RoundReport second = run->run_round();
  CHECK(second.completed);
  CHECK(second.object == "big");
  CHECK(run->simulation().controller().navigator().network().place_cells.size() > 0);
}

// On the default seed: taught (two clean rounds per object size) within 40 rounds, then twenty rounds reproduced
// without a correction, the standard of docs/results.md. Not every seed does it (the results page says how many);
// seed 1 is taught in 8 rounds (measured 2026-12-20).
TEST_CASE("pick-and-place is learned, then 20 consecutive rounds are reproduced with zero corrections") {
  auto run = scenario(ScenarioKind::pick_and_place, 1);
  const std::vector<RoundReport> teaching = teach(*run);
  REQUIRE(teaching_complete(*run, teaching, 2));
  CHECK(teaching.front().corrections > 3);  // there was something to learn
  // Every width is taught couples of its own, some of them on known places (copies).
  const PlaceCellCounts cells = check_place_cell_records(*run);
  for (int couples : cells.taught_at) CHECK(couples > 0);
  CHECK(cells.copies > 0);
  run->start_reproduction();
  std::uint32_t reproduction_corrections = 0;
  std::uint32_t collisions = 0;
  for (int round = 0; round < 20; ++round) {
    const RoundReport report = run->run_round();
    CHECK(report.completed);
    reproduction_corrections += report.corrections;
    collisions += report.collisions;
  }
  CAPTURE(teaching.size());
  CHECK(reproduction_corrections == 0);
  CHECK(collisions == 0);

  // The basins of what was learned (Fig. 7), on a 3 x 3 grid: each start's first block is where its trajectory
  // ends, within reach of it, and the coverage counts the starts whose first block is the gripper state's target.
  BasinParameters grid;
  grid.columns = 3;
  grid.rows = 3;
  SimulationParameters simulation;
  simulation.devices.seed = 1;
  const WorldDescription world = fig4_world();
  const BasinMaps basins =
      trace_attraction_basins(world, simulation, run->simulation().controller().navigator().network(), grid);
  std::size_t reached = 0;
  for (std::size_t state = 0; state < basins.size(); ++state) {
    CHECK(basins[state].target_block == grid.target_blocks[state]);
    CHECK(basins[state].trajectories.size() >= 6);  // 9 starts, less those too close to a block
    for (const BasinTrajectory& trajectory : basins[state].trajectories) {
      CHECK(trajectory.reached_target == (trajectory.first_block == basins[state].target_block));
      reached += trajectory.reached_target ? 1U : 0U;
      if (trajectory.first_block.empty()) continue;
      const Block& block = *world.block(trajectory.first_block);
      const FloorPoint& end = trajectory.points.back();
      CHECK(std::hypot(end.x_m - block.x_m, end.y_m - block.y_m) < grid.reach_m);
    }
  }
  const BasinCoverage overall = basin_coverage(basins);
  CAPTURE(overall.reached, overall.starts);
  CHECK(overall.reached == reached);
  REQUIRE(overall.share.has_value());
  CHECK(*overall.share == Approx(static_cast<double>(reached) / static_cast<double>(overall.starts)));
  CHECK(reached > 0);
}

// Our model with the paper's inhibition (Eq. 9 alone, the specific contexts on the one-hot raw winner) on the same
// task: not learned to that standard, but learning, through contexts. Over 40 rounds, seeds 1-40 needed 0-24 %
// (median 4 %) as many corrections in rounds 31-40 as in rounds 1-10, 39 of them at most a fifth (seed 1: 3 against
// 34). The wider place code of ours is off here: with the specific contexts alone it spreads each context's
// inhibitions to places that need other couples (seeds 1-6: 74 reproduction corrections in 20 rounds with it, 35
// without, 28 before the changes of 2026-12-23; seed 1 with it: 55 in rounds 31-40 against 29 in rounds 1-10;
// docs/experiment-log.md).
// (No colon in the name: Catch2 2.13 indents a wrapped name at its colon, and loops forever on a long enough tail.)
TEST_CASE("with the paper's inhibition alone, pick-and-place is learned through contexts, rounds 31-40 needing at "
          "most a fifth of the corrections of rounds 1-10") {
  auto run = scenario(ScenarioKind::pick_and_place, 1,
                      "leash-gripper_contexts-width_specific_couples-contexts_match_near_places");
  std::uint32_t first_ten = 0;
  std::uint32_t fourth_ten = 0;
  for (int round = 1; round <= 40; ++round) {
    const RoundReport report = run->run_round();
    CHECK(report.completed);
    if (round <= 10) first_ten += report.corrections;
    if (round > 30) fourth_ten += report.corrections;
  }
  CAPTURE(first_ten, fourth_ten);
  CHECK(first_ten > 20);  // there was something to learn
  CHECK(fourth_ten * 5 <= first_ten);
  CHECK(run->simulation().controller().navigator().network().contexts.size() > 3);
}

// The paper's model as Sec. II writes it (every switch of firmware/control/model_description.hpp off): its
// corrections recruit contexts, and its couples come from V^PC.
TEST_CASE("the paper's model as written runs pick-and-place and recruits contexts and couples") {
  auto run = scenario(ScenarioKind::pick_and_place, 1, "paper");
  std::uint32_t corrections = 0;
  for (int round = 1; round <= 4; ++round) corrections += run->run_round().corrections;
  const auto& state = run->simulation().controller().navigator().state();
  CAPTURE(corrections, state.counters.contexts, state.counters.place_cells);
  CHECK(corrections > 0);
  CHECK(state.counters.contexts > 0);
  CHECK(state.counters.place_cells > 1);  // more than the first couple: V^PC recruited
}

// The detour world: the obstacle O stands on the way from P to B in about half the rounds. Seed 7 (measured
// 2026-12-25, the robot turning around on the spot): taught in 18 rounds, then 20 reproduction rounds without a
// correction, in which a context recruited with the obstacle ahead, a big object held, decides the winner in 327
// steps; with the teacher's overshoot off blocks (Guidance::overshoot_rad), taught in 10 and still decided by such
// a context; with the teaching's end waiting for a clean round with O as well as without, taught in 12, the context
// deciding in 365 steps. Of seeds 1-9, 1, 2, 4 and 6 do both as well; 3, 5, 8 and 9 need 1-8 corrections.
// docs/results-model.md has the share of sixty seeds.
TEST_CASE("in the detour world the obstacle comes and goes, seed 7 learns it, and a context on the obstacle decides the winner") {
  SimulationParameters simulation;
  simulation.devices.seed = 7;
  auto run = std::make_unique<SilScenario>(world_named("detour.yaml"), simulation, SilScenarioParameters{});
  const std::vector<RoundReport> teaching = teach(*run);
  std::uint32_t rounds_with_obstacle = total(teaching, &RoundReport::occasional_blocks_present);
  CAPTURE(teaching.size());
  CHECK(teaching_complete(*run, teaching, 2));
  run->start_reproduction();
  constexpr std::size_t kReproductionRounds = 20;
  std::uint32_t reproduction_corrections = 0;
  for (std::size_t round = 0; round < kReproductionRounds; ++round) {
    const RoundReport report = run->run_round();
    CHECK(report.completed);
    reproduction_corrections += report.corrections;
    rounds_with_obstacle += report.occasional_blocks_present;
  }
  CHECK(reproduction_corrections == 0);
  // The presence draw (world file's 0.5) over every round: neither always nor never.
  const std::size_t rounds = teaching.size() + kReproductionRounds;
  CAPTURE(rounds, rounds_with_obstacle);
  CHECK(rounds_with_obstacle > rounds / 4);
  CHECK(rounds_with_obstacle < rounds * 3 / 4);
  const auto& contexts = run->simulation().controller().navigator().network().contexts;
  std::size_t on_obstacle = 0;
  for (std::size_t j = 0; j < run->contexts().size(); ++j) {
    if (run->contexts()[j].changed_winner_steps > 0 && contexts.encodes_obstacle(j)) ++on_obstacle;
  }
  CHECK(on_obstacle > 0);
}

// The varied teacher (each correction's threshold drawn in 0.4-0.9 rad and reaction time in 0.5-2 s, the hand
// trembling) on the default seed, taught in 11 rounds (measured 2026-12-20); docs/results.md has the share of sixty
// seeds it teaches.
TEST_CASE("pick-and-place is taught by the varied teacher within 40 rounds") {
  SimulationParameters simulation;
  simulation.devices.seed = 1;
  SilScenarioParameters parameters;
  parameters.kind = ScenarioKind::pick_and_place;
  parameters.teacher.variability = TeacherVariability{.seed = simulation.devices.seed};
  auto run = std::make_unique<SilScenario>(fig4_world(), simulation, parameters);
  const std::vector<RoundReport> teaching = teach(*run);
  CAPTURE(teaching.size());
  REQUIRE(teaching_complete(*run, teaching, 2));
  CHECK(total(teaching, &RoundReport::corrections) > 5);  // there was something to learn
}

TEST_CASE("excursion starts are drawn over the free floor, the same for the same seed") {
  const WorldDescription world = fig4_world();
  const ExcursionParameters parameters;
  const std::vector<Pose2D> starts = excursion_starts(world, parameters, 5, 30);
  REQUIRE(starts.size() == 30);
  for (const Pose2D& start : starts) {
    CHECK(world.free_spot(start.x_m, start.y_m, parameters.wall_clearance_m, parameters.block_clearance_m));
    CHECK(start.heading_rad >= 0.0F);
    CHECK(start.heading_rad < 6.2832F);
  }
  const std::vector<Pose2D> again = excursion_starts(world, parameters, 5, 30);
  const std::vector<Pose2D> other = excursion_starts(world, parameters, 6, 30);
  CHECK(again.front().x_m == starts.front().x_m);
  CHECK(again.back().heading_rad == starts.back().heading_rad);
  CHECK(other.front().x_m != starts.front().x_m);
  // A room whose floor is all within reach of a block gives no start, and does not hang.
  WorldDescription crowded = world;
  crowded.room_width_m = 1.5F;
  crowded.room_depth_m = 1.5F;
  crowded.blocks = {{"P", {}, 0.75F, 0.75F}};
  CHECK(excursion_starts(crowded, parameters, 5, 3).empty());
}

TEST_CASE("excursions teach from elsewhere: each gripper state in turn, led to its block, the records in step") {
  SimulationParameters simulation;
  simulation.devices.seed = 1;
  SilScenarioParameters parameters;
  parameters.excursions.per_gripper_state = 2;
  SilScenario excursions(fig4_world(), simulation, parameters);
  const std::vector<RoundReport> teaching = teach(excursions);
  REQUIRE(teaching_complete(excursions, teaching, 2));
  const std::size_t cells_before = excursions.simulation().controller().navigator().network().place_cells.size();
  const std::vector<ExcursionReport> reports = excursions.run_excursions();
  REQUIRE(reports.size() == 6);
  std::size_t arrived = 0;
  for (std::size_t k = 0; k < reports.size(); ++k) {
    CHECK(static_cast<std::size_t>(reports[k].gripper) == k % 3);
    arrived += reports[k].arrived ? 1U : 0U;
  }
  CAPTURE(arrived);
  CHECK(arrived >= 5);
  const auto& network = excursions.simulation().controller().navigator().network();
  CHECK(network.place_cells.size() >= cells_before);
  check_place_cell_records(excursions);
  CHECK(excursions.contexts().size() == network.contexts.size());
}
