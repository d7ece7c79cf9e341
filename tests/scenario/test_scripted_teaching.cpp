// Scripted-signal scenarios: the learning navigator in a synthetic landmark world (panoramas of signature and
// azimuth, no images, no physics), a kinematic robot and a scripted teacher.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include "firmware/common/angles.hpp"
#include "sim/scripted/scripted_scenario.hpp"
#include "tests/support/small_capacity.hpp"

using namespace leash;
using namespace leash::sim;

namespace {

struct ScenarioCapacity {
  static constexpr std::size_t place_cells = 128;
  static constexpr std::size_t landmark_prototypes = 64;
  static constexpr std::size_t contexts = 256;
  static constexpr std::size_t landmarks_per_panorama = 96;
  static constexpr std::size_t landmarks_per_place = 32;
};
using Scenario = ScriptedScenario<ScenarioCapacity>;
using TestNavigator = Navigator<ScenarioCapacity>;

/// Teaches one gripper state until two laps in a row need no correction; returns the laps it took.
template <class S>
int teach_until_clean(S& scenario, GripperWidthClass gripper, int max_laps) {
  int laps = 0;
  int clean = 0;
  while (clean < 2 && laps < max_laps) {
    const LapResult lap = scenario.run_lap(gripper);
    ++laps;
    clean = (lap.completed && lap.corrections == 0) ? clean + 1 : 0;
  }
  return laps;
}

/// theta_d the navigator chooses at `pose` with `gripper`, without teaching (probed on a copy).
float probe_orientation(const TestNavigator& taught, const LandmarkWorld& world, const Pose2D& pose,
                        GripperWidthClass gripper) {
  auto probe = std::make_unique<TestNavigator>(taught);
  probe->reset_short_term();
  Panorama<ScenarioCapacity> panorama;
  world.render(pose, 999, panorama);
  NavigatorInput input;
  input.heading_rad = pose.heading_rad;
  input.range_m = world.range_ahead_m(pose);
  input.gripper = gripper;
  for (int step = 0; step < 3; ++step) {
    input.time_s = 0.05 * step;
    probe->step(input, step == 0 ? &panorama : nullptr);
  }
  REQUIRE(probe->state().competition.winner != kNone);
  return probe->state().competition.desired_orientation_rad;
}

}  // namespace

TEST_CASE("the circuit is learned: corrections stop within 25 laps, then ten laps need at most one") {
  // Measured over seeds 1-6: two clean laps after 5-7 laps, then 0-3 corrections in the next fifteen (0-2 without
  // the gripper contexts).
  auto scenario = std::make_unique<Scenario>(ScriptedScenarioParameters{}, scripted_navigator_parameters());
  const int laps = teach_until_clean(*scenario, GripperWidthClass::open, 25);
  CHECK(laps < 25);
  std::uint32_t corrections = 0;
  for (int lap = 0; lap < 10; ++lap) {
    const LapResult result = scenario->run_lap(GripperWidthClass::open);
    CHECK(result.completed);
    corrections += result.corrections;
  }
  CHECK(corrections <= 1);
}

TEST_CASE("after teaching, the same place gives different orientations for different gripper states") {
  auto scenario = std::make_unique<Scenario>(ScriptedScenarioParameters{}, scripted_navigator_parameters());
  teach_until_clean(*scenario, GripperWidthClass::open, 40);
  teach_until_clean(*scenario, GripperWidthClass::small_object, 40);
  bool learned = false;
  for (int round = 0; round < 60 && !learned; ++round) {
    const LapResult open = scenario->run_lap(GripperWidthClass::open);
    const LapResult small = scenario->run_lap(GripperWidthClass::small_object);
    learned = open.corrections == 0 && small.corrections == 0 && open.completed && small.completed;
  }
  REQUIRE(learned);

  // On the circle, at eight places, heading along the open-gripper direction: the open gripper keeps the
  // counter-clockwise tangent, the small object asks for the clockwise one (within 60 degrees of each).
  const CircuitTask& task = scenario->task();
  const float radius_m = task.parameters().radius_m;
  int distinct = 0;
  for (int k = 0; k < 8; ++k) {
    const float polar_rad = kTwoPi * static_cast<float>(k) / 8.0F;
    Pose2D pose{task.parameters().center_x_m + radius_m * std::cos(polar_rad),
                task.parameters().center_y_m + radius_m * std::sin(polar_rad), 0.0F};
    pose.heading_rad = task.desired_heading_rad(pose, GripperWidthClass::open);
    const float open_rad = probe_orientation(scenario->navigator(), scenario->world(), pose, GripperWidthClass::open);
    const float small_rad =
        probe_orientation(scenario->navigator(), scenario->world(), pose, GripperWidthClass::small_object);
    CHECK(circular_distance(open_rad, task.desired_heading_rad(pose, GripperWidthClass::open)) < 1.05F);
    if (circular_distance(small_rad, task.desired_heading_rad(pose, GripperWidthClass::small_object)) < 1.05F) {
      ++distinct;
    }
  }
  // At some places the clockwise behaviour starts only after a short turn through other couples, so the first
  // winner need not be clockwise everywhere; most places must differ.
  CHECK(distinct >= 6);
}

TEST_CASE("no context is recruited without a detected wrong action") {
  auto scenario = std::make_unique<Scenario>(ScriptedScenarioParameters{}, scripted_navigator_parameters());
  std::size_t recruitments = 0;
  std::size_t violations = 0;
  for (int lap = 0; lap < 6; ++lap) {
    scenario->run_lap(GripperWidthClass::open, [&](const TestNavigator& navigator) {
      const EvaluationResult& evaluation = navigator.state().evaluation;
      if (!evaluation.context.recruited) return;
      ++recruitments;
      if (!evaluation.any_wrong || !navigator.state().interaction) ++violations;
    });
  }
  CHECK(recruitments > 0);
  CHECK(violations == 0);

  // Without a teacher nothing is ever wrong: no context, whatever the robot does.
  ScriptedScenarioParameters no_teacher;
  no_teacher.teacher.correct_above_rad = 10.0F;
  auto lonely = std::make_unique<Scenario>(no_teacher, scripted_navigator_parameters());
  lonely->run_lap(GripperWidthClass::open);
  CHECK(lonely->navigator().network().contexts.size() == 0);
}

TEST_CASE("repeated corrections in the same context raise V until a new couple is recruited") {
  // Eq. 10 on its own: with the gripper contexts, a couple wrong with the small object is silenced at every place at
  // once, and in these twenty laps the couples run out (an exhausted place recruits) before V reaches a winner.
  NavigatorParameters parameters = scripted_navigator_parameters();
  parameters.network.inhibition.gripper_contexts = false;
  auto scenario = std::make_unique<Scenario>(ScriptedScenarioParameters{}, parameters);
  teach_until_clean(*scenario, GripperWidthClass::open, 30);
  // Switching to the small object makes every learned counter-clockwise couple wrong: watch V per context at each
  // new correction (NC) and what happens on each recruitment (by V^PC, the floor or an exhausted place). With the
  // turn rate clipped at 0.6 rad/s the first V^PC recruitment came after more than ten of these laps, so twenty.
  std::map<int, std::vector<float>> vigilance_at_corrections;
  std::size_t rising_then_recruited = 0;
  std::size_t not_rising = 0;
  std::size_t vigilance_kept_after_recruitment = 0;
  for (int lap = 0; lap < 20; ++lap) {
    scenario->run_lap(GripperWidthClass::small_object, [&](const TestNavigator& navigator) {
      const NavigatorState& state = navigator.state();
      const int context = state.evaluation.context.active;
      if (context == kNone) return;
      std::vector<float>& history = vigilance_at_corrections[context];
      if (state.evaluation.new_correction) {
        if (!history.empty() && !(state.evaluation.vigilance > history.back())) ++not_rising;
        history.push_back(state.evaluation.vigilance);
      }
      // Every recruitment in a context resets its vigilance (Eq. 10), whatever asked for it.
      if (state.recruited_place_cell != kNone) {
        if (state.evaluation.recruit_couple && history.size() >= 2) ++rising_then_recruited;
        if (navigator.network().vigilance.vigilance(context) != 0.0F) ++vigilance_kept_after_recruitment;
        history.clear();
      }
    });
  }
  CHECK(rising_then_recruited > 0);
  CHECK(not_rising == 0);
  CHECK(vigilance_kept_after_recruitment == 0);
}

TEST_CASE("a couple recruited on a known place shares its place cell, and an unknown place gets a new one") {
  const NavigatorParameters parameters = scripted_navigator_parameters();
  auto scenario = std::make_unique<Scenario>(ScriptedScenarioParameters{}, parameters);
  teach_until_clean(*scenario, GripperWidthClass::open, 30);
  std::size_t copies = 0;
  std::size_t new_places = 0;
  std::size_t bad_copies = 0;
  for (int lap = 0; lap < 6; ++lap) {
    scenario->run_lap(GripperWidthClass::small_object, [&](const TestNavigator& navigator) {
      const NavigatorState& state = navigator.state();
      if (state.recruited_place_cell == kNone) return;
      const auto recruited = static_cast<std::size_t>(state.recruited_place_cell);
      const auto source = static_cast<std::size_t>(state.raw_winner);
      // A new place cell is learned at the robot's spot and becomes the raw winner there.
      if (source == recruited) {
        ++new_places;
        return;
      }
      // Otherwise it is a copy of the raw winner, which it ties with and leaves the raw winner.
      ++copies;
      const auto& cells = navigator.network().place_cells;
      const auto& copy = cells.cell(recruited);
      const bool same = std::equal(copy.begin(), copy.end(), cells.cell(source).begin(), cells.cell(source).end());
      const bool tie = navigator.raw_activities()[recruited] == navigator.raw_activities()[source];
      if (!same || !tie || state.raw_winner_activity < parameters.place_recruitment_floor) ++bad_copies;
    });
  }
  INFO("copies " << copies << ", new place cells " << new_places);
  CHECK(copies > 0);
  CHECK(new_places > 0);
  CHECK(bad_copies == 0);
}

TEST_CASE("PC^R integrates the recognition of the panoramas, the first after a reset taken whole") {
  const LandmarkWorld world;
  const NavigatorParameters parameters = scripted_navigator_parameters();
  const float weight = parameters.panorama_weight;
  REQUIRE(weight < 1.0F);
  auto navigator = std::make_unique<TestNavigator>(parameters);
  double time_s = 0.0;
  auto step = [&](const Pose2D& pose, bool interaction) {
    Panorama<ScenarioCapacity> panorama;
    world.render(pose, 7, panorama);
    NavigatorInput input;
    input.time_s = time_s;
    input.heading_rad = pose.heading_rad;
    input.range_m = 5.0F;
    input.teacher.interaction = interaction;
    input.teacher.turn_radps = interaction ? 0.5F : 0.0F;
    navigator->step(input, &panorama);
    time_s += 1.0;
  };
  // A deflection with no place cell recruits one here.
  const Pose2D here{2.0F, 2.0F, 0.0F};
  const Pose2D nearby{2.3F, 2.1F, 0.0F};
  step(here, true);
  REQUIRE(navigator->network().place_cells.size() == 1);
  const float learned = navigator->raw_activities()[0];
  CHECK(learned == navigator->recognition()[0]);  // the first panorama is taken whole

  step(nearby, false);
  const float seen = navigator->recognition()[0];
  REQUIRE(seen < learned);
  CHECK(navigator->raw_activities()[0] == Approx(weight * seen + (1.0F - weight) * learned).epsilon(1e-6));

  navigator->reset_short_term();
  step(nearby, false);
  CHECK(navigator->raw_activities()[0] == navigator->recognition()[0]);  // after a reset, no history
}

TEST_CASE("the short-term memory empties within the time gamma sets after an interaction") {
  const NavigatorParameters parameters = scripted_navigator_parameters();
  const float forget_time_s = parameters.evaluation.memory.forget_time_s;
  auto scenario = std::make_unique<Scenario>(ScriptedScenarioParameters{}, parameters);
  double interaction_end_s = -1.0;
  double longest_memory_s = 0.0;
  bool was_interacting = false;
  std::size_t phases = 0;
  for (int lap = 0; lap < 3; ++lap) {
    scenario->run_lap(GripperWidthClass::open, [&](const TestNavigator& navigator) {
      const NavigatorState& state = navigator.state();
      if (was_interacting && !state.interaction) {
        interaction_end_s = state.time_s;
        ++phases;
      }
      was_interacting = state.interaction;
      if (state.interaction) interaction_end_s = -1.0;
      if (interaction_end_s >= 0.0 && state.evaluation.memory_active) {
        longest_memory_s = std::max(longest_memory_s, state.time_s - interaction_end_s);
      }
    });
  }
  CHECK(phases > 3);
  CHECK(longest_memory_s > 0.5 * forget_time_s);        // the memory does hold on after the interaction...
  CHECK(longest_memory_s <= forget_time_s + 0.051);     // ...and lets go within gamma's time (plus one step)
}

TEST_CASE("a correction in one context inhibits the wrong couple there and only there") {
  auto scenario = std::make_unique<Scenario>(ScriptedScenarioParameters{}, scripted_navigator_parameters());
  std::size_t checked = 0;
  std::size_t leaks = 0;
  std::size_t unlearned = 0;
  std::size_t wrong_counts = 0;
  std::size_t steps_inhibiting = 0;
  std::vector<float> before;
  for (int lap = 0; lap < 4; ++lap) {
    scenario->run_lap(GripperWidthClass::open, [&](const TestNavigator& navigator) {
      const NavigatorState& state = navigator.state();
      const auto& network = navigator.network();
      const int context = state.evaluation.context.active;
      // Compare every inhibition weight with the previous step's: only the active context's row may change, and
      // a couple detected wrong there ends up inhibited there.
      std::vector<float> now;
      for (std::size_t j = 0; j < ScenarioCapacity::contexts; ++j) {
        for (std::size_t i = 0; i < ScenarioCapacity::place_cells; ++i) now.push_back(network.inhibition.weight(i, j));
      }
      if (!before.empty()) {
        for (std::size_t j = 0; j < ScenarioCapacity::contexts; ++j) {
          if (static_cast<int>(j) == context) continue;
          for (std::size_t i = 0; i < ScenarioCapacity::place_cells; ++i) {
            const std::size_t k = j * ScenarioCapacity::place_cells + i;
            if (now[k] != before[k]) ++leaks;
          }
        }
      }
      // (D^W outside an interaction is gated off by NI in Eq. 7: only the teacher's corrections teach.)
      if (state.interaction && state.evaluation.wrong_winner != kNone && context != kNone &&
          state.recruited_place_cell == kNone) {
        ++checked;
        if (network.inhibition.weight(static_cast<std::size_t>(state.evaluation.wrong_winner),
                                      static_cast<std::size_t>(context)) != 1.0F) {
          ++unlearned;
        }
      }
      // The state reports how many cells the active context inhibits, as the weights say.
      std::uint32_t inhibited = 0;
      for (std::size_t i = 0; context != kNone && i < ScenarioCapacity::place_cells; ++i) {
        inhibited += network.inhibition.weight(i, static_cast<std::size_t>(context)) > 0.5F ? 1U : 0U;
      }
      if (inhibited != state.inhibited_in_active) ++wrong_counts;
      if (inhibited > 0) ++steps_inhibiting;
      before = std::move(now);
    });
  }
  CHECK(checked > 0);
  CHECK(unlearned == 0);
  CHECK(leaks == 0);
  CHECK(steps_inhibiting > 0);
  CHECK(wrong_counts == 0);
}

TEST_CASE("capacity exhaustion is reported and handled: the robot keeps driving on what it has") {
  using Small = leash::test::SmallCapacity;
  const bool gripper_contexts = GENERATE(false, true);
  INFO("gripper contexts " << gripper_contexts);
  NavigatorParameters parameters = scripted_navigator_parameters();
  parameters.network.inhibition.gripper_contexts = gripper_contexts;
  auto scenario = std::make_unique<ScriptedScenario<Small>>(ScriptedScenarioParameters{}, parameters);
  constexpr int kLaps = 8;
  constexpr int kLastLaps = 3;
  bool finite = true;
  int own_steps = 0;       // steps of the last laps the robot drove itself (no interaction)
  int following = 0;       // of which it followed a couple (a winner)
  for (int lap = 0; lap < kLaps; ++lap) {
    const bool last = lap >= kLaps - kLastLaps;
    scenario->run_lap(lap % 2 == 0 ? GripperWidthClass::open : GripperWidthClass::small_object,
                      [&](const Navigator<Small>& navigator) {
                        const NavigatorState& state = navigator.state();
                        finite = finite && std::isfinite(state.motion.forward_mps) &&
                                 std::isfinite(state.motion.turn_radps);
                        if (!last || state.interaction) return;
                        ++own_steps;
                        following += state.competition.winner != kNone ? 1 : 0;
                      });
  }
  const auto& network = scenario->navigator().network();
  const RecruitmentCounters& counters = scenario->navigator().state().counters;
  CHECK(finite);
  CHECK(network.place_cells.size() == Small::place_cells);
  CHECK(network.landmarks.size() <= Small::landmark_prototypes);
  CHECK(counters.place_cells_full > 0);
  // The degraded state docs/model.md describes: with no room for a new couple, a refused recruitment releases the
  // raw winner's place from the gripper context, so couples are left to follow at both widths (without the release
  // none was, from the third lap on). Measured: a couple on 54 % of the robot's own steps in the last three laps;
  // Eq. 9 alone, whose full context memory keeps inhibiting, 36 %.
  REQUIRE(own_steps > 0);
  INFO("followed a couple on " << following << " of " << own_steps << " own steps");
  CHECK(following * 4 > own_steps);
  if (gripper_contexts) {
    CHECK(network.inhibition.gripper_inhibited_count(GripperWidthClass::open) < Small::place_cells);
    CHECK(network.inhibition.gripper_inhibited_count(GripperWidthClass::small_object) < Small::place_cells);
  } else {
    CHECK(network.contexts.size() == Small::contexts);
    CHECK(counters.contexts_full > 0);
  }
  for (std::size_t i = 0; i < network.place_cells.size(); ++i) {
    for (const auto& stored : network.place_cells.cell(i)) CHECK(stored.prototype < network.landmarks.size());
  }
}

TEST_CASE("a scripted run is deterministic for a seed") {
  auto run = [](std::uint64_t seed) {
    ScriptedScenarioParameters parameters;
    parameters.world.seed = seed;
    auto scenario = std::make_unique<Scenario>(parameters, scripted_navigator_parameters());
    // Seeds 3 and 4 drive the first two laps alike (their landmarks are recognised exactly) and part in the third.
    for (int lap = 0; lap < 3; ++lap) scenario->run_lap(GripperWidthClass::open);
    return std::make_tuple(scenario->pose().x_m, scenario->pose().y_m, scenario->teacher().corrections(),
                           scenario->navigator().network().place_cells.size());
  };
  CHECK(run(3) == run(3));
  CHECK(run(3) != run(4));
}
