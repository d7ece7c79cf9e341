// The model's switches (firmware/control/model_description.hpp): each one of ours against the paper's sentence or
// equation it departs from, on a navigator driven with synthetic panoramas; and the description's own grammar.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "host/config/model_description_text.hpp"
#include "firmware/control/heading_estimator.hpp"
#include "firmware/control/navigator.hpp"
#include "tests/support/small_capacity.hpp"
#include "tests/support/synthetic_network.hpp"

using namespace leash;
using leash::test::SmallCapacity;
using TestNavigator = Navigator<SmallCapacity>;

namespace {

constexpr float kHeading_rad = 1.0F;
const test::NetworkRecipe kRecipe{.place_cells = 2, .distinct_views = 8, .contexts = 0, .seed = 3};

Panorama<SmallCapacity> view_of_place(std::size_t place) {
  return test::synthetic_panorama<SmallCapacity>(place, kRecipe);
}
/// Three of place 0's four landmarks: a spot near place 0, recognised above the floor but not exactly.
Panorama<SmallCapacity> view_near_place_0() { return test::synthetic_panorama<SmallCapacity>(0, kRecipe, 3); }

/// A navigator that knows place 0 (a couple heading kHeading_rad, recruited with no context) and, when `context`,
/// a context for (place 0, no obstacle, gripper open) whose vigilance weight is `vigilance` and which inhibits
/// place 0's couple when `inhibits`. It steps with the robot seeing `view`.
struct Rig {
  explicit Rig(const NavigatorParameters& parameters, bool context = true, float vigilance = 0.0F,
               bool inhibits = true, const Panorama<SmallCapacity>& seen = view_of_place(0))
      : navigator(std::make_unique<TestNavigator>(parameters)), view(seen) {
    auto learned = std::make_unique<Network<SmallCapacity>>(parameters.network);
    Network<SmallCapacity>& network = *learned;
    int index = kNone;
    REQUIRE(network.place_cells.recruit(view_of_place(0), network.landmarks, index) == PlaceRecruitment::recruited);
    network.couples.add(0, kHeading_rad, kNone, false);
    if (context) {
      ContextLayer<SmallCapacity>::Input x;
      ContextLayer<SmallCapacity>::encode(0, false, GripperWidthClass::open, x);
      REQUIRE(network.contexts.update(x, x, true).recruited);
      network.vigilance.weight(0) = vigilance;
      network.inhibition.weight(0, 0) = inhibits ? 1.0F : 0.0F;
    }
    navigator->load_network(network);
  }

  /// A step at place 0, heading kHeading_rad, the teacher interacting or not; a panorama on the first step.
  const NavigatorState& step(bool interaction) {
    NavigatorInput input;
    input.time_s = 0.05 * steps;
    input.heading_rad = kHeading_rad;
    input.range_m = 5.0F;
    input.teacher = interaction ? TeacherTurn{true, 0.0F} : TeacherTurn{};
    navigator->step(input, steps++ == 0 ? &view : nullptr);
    return navigator->state();
  }
  const Network<SmallCapacity>& network() const { return navigator->network(); }

  std::unique_ptr<TestNavigator> navigator;
  Panorama<SmallCapacity> view;
  int steps = 0;
};

NavigatorParameters with_ours() { return NavigatorParameters{}; }

}  // namespace

TEST_CASE("recruitment floor: ours recruits where no place cell reaches the floor, while the paper waits for V^PC") {
  NavigatorParameters parameters = with_ours();
  parameters.place_recruitment_floor = 1.5F;  // no recognition reaches it: every place is unknown
  Rig ours(parameters, false);
  ours.step(true);
  CHECK(ours.network().place_cells.size() == 2);

  parameters.floor_recruitment = false;
  Rig paper(parameters, false);
  for (int step = 0; step < 5; ++step) paper.step(true);
  CHECK(paper.network().place_cells.size() == 1);
}

TEST_CASE("recruitment floor off: the first couple is still recruited where no place cell answers at all") {
  NavigatorParameters parameters = with_ours();
  parameters.floor_recruitment = false;
  auto navigator = std::make_unique<TestNavigator>(parameters);
  NavigatorInput input;
  input.range_m = 5.0F;
  input.teacher = TeacherTurn{true, 0.0F};
  const Panorama<SmallCapacity> panorama = view_of_place(0);
  navigator->step(input, &panorama);
  CHECK(navigator->network().place_cells.size() == 1);
}

TEST_CASE("exhausted place: ours recruits where the place's only couple is inhibited, while the paper waits for V^PC") {
  // V = 0, so V^PC = H0(0 - PC^I) never fires: only the exhausted-place rule can recruit.
  Rig ours(with_ours());
  ours.step(true);
  ours.step(true);
  CHECK(ours.network().place_cells.size() == 2);

  NavigatorParameters parameters = with_ours();
  parameters.exhausted_place_recruitment = false;
  Rig paper(parameters);
  for (int step = 0; step < 5; ++step) paper.step(true);
  CHECK(paper.network().place_cells.size() == 1);
}

TEST_CASE("place copies: ours puts the couple on the known place's cell, while the paper learns a new place cell") {
  Rig ours(with_ours(), true, 0.0F, true, view_near_place_0());
  ours.step(true);
  const NavigatorState& copied = ours.step(true);
  REQUIRE(ours.network().place_cells.size() == 2);
  CHECK(ours.network().place_cells.same_place(0, 1));
  CHECK(copied.recruited_place_cell == 1);
  CHECK(copied.recruited_copy_of == 0);  // the state says which cell the couple copies

  NavigatorParameters parameters = with_ours();
  parameters.copy_known_places = false;
  Rig paper(parameters, true, 0.0F, true, view_near_place_0());
  paper.step(true);
  const NavigatorState& learned = paper.step(true);
  REQUIRE(paper.network().place_cells.size() == 2);
  CHECK_FALSE(paper.network().place_cells.same_place(0, 1));
  CHECK(learned.recruited_place_cell == 1);
  CHECK(learned.recruited_copy_of == kNone);
}

TEST_CASE("home-context ties: a copy recruited in the active context wins its tie, while the paper's argmax takes cell 0") {
  auto winner_with = [](bool home_context_ties) {
    NavigatorParameters parameters = with_ours();
    parameters.home_context_ties = home_context_ties;
    Rig rig(parameters, true, 0.0F, false);
    auto network = std::make_unique<Network<SmallCapacity>>(rig.navigator->network());
    int copy = kNone;
    REQUIRE(network->place_cells.recruit_copy(0, copy) == PlaceRecruitment::recruited);
    network->couples.add(static_cast<std::size_t>(copy), kHeading_rad + 1.0F, 0, false);
    rig.navigator->load_network(*network);
    rig.step(false);
    return rig.step(false).competition.winner;
  };
  CHECK(winner_with(true) == 1);
  CHECK(winner_with(false) == 0);
}

TEST_CASE("vigilance reset: ours forgets V at every recruitment, while Eq. 10 forgets it only when V^PC recruits") {
  // The floor recruits (every place unknown) while the context is active with V = 0.3, below the winner's PC^I:
  // V^PC does not fire.
  auto vigilance_after = [](bool reset_on_every_recruitment) {
    NavigatorParameters parameters = with_ours();
    parameters.place_recruitment_floor = 1.5F;
    parameters.vigilance_reset_on_every_recruitment = reset_on_every_recruitment;
    Rig rig(parameters, true, 0.3F, false);
    const NavigatorState& state = rig.step(true);
    REQUIRE_FALSE(state.evaluation.recruit_couple);
    REQUIRE(state.recruited_place_cell != kNone);
    return rig.network().vigilance.weight(0);
  };
  CHECK(vigilance_after(true) == 0.0F);
  CHECK(vigilance_after(false) == 0.3F);
}

TEST_CASE("Eq. 9's V^PC term: the paper resets the context's inhibitions when V^PC recruits, while ours keeps them") {
  // V = 0.5 and place 0's couple inhibited in the context: no winner, PC^I = 0 < V, V^PC fires.
  auto inhibition_after = [](bool reset_on_recruitment) {
    NavigatorParameters parameters = with_ours();
    parameters.exhausted_place_recruitment = false;
    parameters.network.inhibition.reset_on_recruitment = reset_on_recruitment;
    Rig rig(parameters, true, 0.5F, true);
    rig.step(true);
    const NavigatorState& state = rig.step(true);
    REQUIRE(state.evaluation.recruit_couple);
    REQUIRE(state.recruited_place_cell != kNone);
    CHECK(rig.network().vigilance.weight(0) == 0.0F);  // Eq. 10's V^PC term, in both
    return rig.network().inhibition.weight(0, 0);
  };
  CHECK(inhibition_after(false) == 1.0F);
  CHECK(inhibition_after(true) == 0.0F);
}

TEST_CASE("V^PC outside an interaction: ours waits for the teacher, while the paper recruits a couple on the heading") {
  auto recruit_without_teacher = [](bool only_during_interaction) {
    NavigatorParameters parameters = with_ours();
    parameters.recruit_only_during_interaction = only_during_interaction;
    Rig rig(parameters, true, 0.5F, true);
    rig.step(false);
    rig.step(false);
    return rig.network().place_cells.size();
  };
  CHECK(recruit_without_teacher(true) == 1);
  NavigatorParameters parameters = with_ours();
  parameters.recruit_only_during_interaction = false;
  Rig paper(parameters, true, 0.5F, true);
  paper.step(false);
  paper.step(false);
  REQUIRE(paper.network().place_cells.size() == 2);
  CHECK_FALSE(paper.network().couples.pending(1));
  CHECK(paper.network().couples.orientation_rad(1) == kHeading_rad);
}

TEST_CASE("panorama integration: ours averages the panoramas into PC^R, while the paper's PC^R is the last one's") {
  auto raw_after_two_places = [](float panorama_weight) {
    NavigatorParameters parameters = with_ours();
    parameters.panorama_weight = panorama_weight;
    auto navigator = std::make_unique<TestNavigator>(parameters);
    auto network = std::make_unique<Network<SmallCapacity>>(parameters.network);
    int index = kNone;
    REQUIRE(network->place_cells.recruit(view_of_place(0), network->landmarks, index) == PlaceRecruitment::recruited);
    network->couples.add(0, kHeading_rad, kNone, false);
    navigator->load_network(*network);
    NavigatorInput input;
    input.range_m = 5.0F;
    const Panorama<SmallCapacity> at_place = view_of_place(0);
    const Panorama<SmallCapacity> elsewhere = view_of_place(1);
    navigator->step(input, &at_place);
    const float first = navigator->raw_activities()[0];
    input.time_s = 1.0;
    navigator->step(input, &elsewhere);
    const float recognition = navigator->recognition()[0];
    REQUIRE(recognition < first);
    return std::array<float, 3>{first, recognition, navigator->raw_activities()[0]};
  };
  const auto ours = raw_after_two_places(0.5F);
  CHECK(ours[2] == Approx(0.5F * ours[1] + 0.5F * ours[0]));
  const auto paper = raw_after_two_places(1.0F);
  CHECK(paper[2] == paper[1]);
}

TEST_CASE("obstacle memory: ours keeps US on for obstacle_memory_s after the echo, while the paper's US is the range now") {
  auto us_over_time = [](float memory_s) {
    NavigatorParameters parameters = with_ours();
    parameters.obstacle_memory_s = memory_s;
    auto navigator = std::make_unique<TestNavigator>(parameters);
    std::vector<bool> seen;
    const std::array<std::pair<double, float>, 4> steps{{{0.0, 0.3F}, {1.0, 2.0F}, {1.9, 2.0F}, {2.1, 2.0F}}};
    for (const auto& [time_s, range_m] : steps) {
      NavigatorInput input;
      input.time_s = time_s;
      input.range_m = range_m;
      navigator->step(input, nullptr);
      seen.push_back(navigator->state().obstacle_ahead);
    }
    navigator->reset_short_term();
    NavigatorInput after_reset;
    after_reset.time_s = 2.2;
    after_reset.range_m = 2.0F;
    navigator->step(after_reset, nullptr);
    seen.push_back(navigator->state().obstacle_ahead);
    return seen;
  };
  CHECK(us_over_time(2.0F) == std::vector<bool>{true, true, true, false, false});
  CHECK(us_over_time(0.0F) == std::vector<bool>{true, false, false, false, false});
}

TEST_CASE("heading estimate: ours smooths the compass with the odometry, while the paper's theta_cur is the compass's read") {
  ControllerParameters ours;
  ControllerParameters paper;
  apply_model_description(ModelDescription::paper(), paper);
  HeadingEstimator ours_estimator(ours.heading_estimator);
  HeadingEstimator paper_estimator(paper.heading_estimator);
  const DriveGeometry drive;
  const WheelState standing{};
  // A robot standing still, its compass reading 1 rad give or take 0.05 rad, read after read.
  for (int step = 0; step < 40; ++step) {
    const float read_rad = kHeading_rad + (step % 2 == 0 ? 0.05F : -0.05F);
    const double time_s = 0.05 * step;
    CHECK(paper_estimator.update(time_s, read_rad, standing, drive) == read_rad);
    const float estimate_rad = ours_estimator.update(time_s, read_rad, standing, drive);
    if (step > 0) CHECK(std::fabs(estimate_rad - kHeading_rad) < 0.05F);
  }
}

TEST_CASE("steering by nearby couples: ours turns toward the mean of the near orientations, the paper toward the winner's") {
  // Place 0 with three couples on it (the cell and two copies, so all three tie in PC^I): kHeading_rad, 0.4 rad to
  // its left, and the opposite way. The robot heads kHeading_rad.
  auto turn_rate = [](const NavigatorParameters& parameters) {
    auto navigator = std::make_unique<TestNavigator>(parameters);
    auto network = std::make_unique<Network<SmallCapacity>>(parameters.network);
    int index = kNone;
    REQUIRE(network->place_cells.recruit(view_of_place(0), network->landmarks, index) == PlaceRecruitment::recruited);
    network->couples.add(0, kHeading_rad, kNone, false);
    for (const float orientation_rad : {kHeading_rad + 0.4F, kHeading_rad + kPi}) {
      REQUIRE(network->place_cells.recruit_copy(0, index) == PlaceRecruitment::recruited);
      network->couples.add(static_cast<std::size_t>(index), orientation_rad, kNone, false);
    }
    navigator->load_network(*network);
    NavigatorInput input;
    input.heading_rad = kHeading_rad;
    input.range_m = 5.0F;
    const Panorama<SmallCapacity> at_place = view_of_place(0);
    navigator->step(input, &at_place);
    REQUIRE(navigator->state().competition.winner == 0);
    return navigator->state().motion.turn_radps;
  };
  const NavigatorParameters ours = with_ours();
  REQUIRE(ours.steering_blend > 0.0F);
  REQUIRE(ours.steering_window_rad < kPi - 0.4F);
  // The opposite couple is outside the window: the mean is that of the two near ones, 0.2 rad to the left.
  CHECK(turn_rate(ours) == Approx(heading_turn_rate(kHeading_rad + 0.2F, kHeading_rad, ours.heading)));

  ControllerParameters paper;
  apply_model_description(ModelDescription::paper(), paper);
  CHECK(turn_rate(paper.navigator) == 0.0F);
}

TEST_CASE("the context-free winner is the couple that would win without the active context's inhibitions and ties") {
  // The context inhibits place 0's couple; a copy of place 0 recruited in it, heading elsewhere, wins instead.
  Rig rig(with_ours(), true, 0.0F, true);
  auto network = std::make_unique<Network<SmallCapacity>>(rig.navigator->network());
  int copy = kNone;
  REQUIRE(network->place_cells.recruit_copy(0, copy) == PlaceRecruitment::recruited);
  network->couples.add(static_cast<std::size_t>(copy), kHeading_rad + 1.0F, 0, false);
  rig.navigator->load_network(*network);
  rig.step(false);  // the context becomes active
  const NavigatorState& state = rig.step(false);
  CHECK(state.competing_context == 0);
  CHECK(state.competition.winner == 1);
  CHECK(state.context_free_winner == 0);

  Rig no_context(with_ours(), false);
  no_context.step(false);
  const NavigatorState& alone = no_context.step(false);
  CHECK(alone.competing_context == kNone);
  CHECK(alone.context_free_winner == alone.competition.winner);
  CHECK(alone.competition.winner == 0);
}

TEST_CASE("a model description parses its base and changes, and prints back the same") {
  std::string error;
  const auto leash = parse_model_description("leash", error);
  REQUIRE(leash.has_value());
  for (bool on : leash->ours) CHECK(on);
  CHECK(to_string(*leash) == "leash");

  const auto paper = parse_model_description("paper", error);
  REQUIRE(paper.has_value());
  for (bool on : paper->ours) CHECK_FALSE(on);
  CHECK(to_string(*paper) == "paper");

  const auto mix = parse_model_description("paper+place_copies+home_context_ties-place_copies", error);
  REQUIRE(mix.has_value());
  CHECK(mix->ours[*model_switch_index("home_context_ties")]);
  CHECK_FALSE(mix->ours[*model_switch_index("place_copies")]);
  CHECK(to_string(*mix) == "paper+home_context_ties");
  CHECK(to_string(*parse_model_description("leash-gripper_contexts", error)) == "leash-gripper_contexts");

  CHECK_FALSE(parse_model_description("ours", error).has_value());
  CHECK(error.find("'leash' or 'paper'") != std::string::npos);
  CHECK_FALSE(parse_model_description("paper+place_copy", error).has_value());
  CHECK(error.find("no switch named 'place_copy'") != std::string::npos);
  CHECK_FALSE(parse_model_description("leash+", error).has_value());
}

TEST_CASE("the paper's model description sets every switch's paper value, and leash changes nothing") {
  ControllerParameters defaults;
  ControllerParameters leash_parameters;
  apply_model_description(ModelDescription::leash(), leash_parameters);
  CHECK(leash_parameters.navigator.panorama_weight == defaults.navigator.panorama_weight);
  CHECK(leash_parameters.navigator.network.vigilance.rate == defaults.navigator.network.vigilance.rate);
  CHECK(leash_parameters.heading_estimator.compass_time_constant_s == defaults.heading_estimator.compass_time_constant_s);

  ControllerParameters paper;
  apply_model_description(ModelDescription::paper(), paper);
  const NavigatorParameters& n = paper.navigator;
  CHECK_FALSE(n.network.inhibition.gripper_contexts);
  CHECK_FALSE(n.network.inhibition.width_specific_couples);
  CHECK_FALSE(n.network.inhibition.learning_gated_by_context);
  CHECK_FALSE(n.network.inhibition.reset_before_learning);
  CHECK(n.network.inhibition.reset_on_recruitment);
  CHECK(n.network.vigilance.rate == 1.0F);
  CHECK_FALSE(n.vigilance_reset_on_every_recruitment);
  CHECK_FALSE(n.evaluation.memory.clamp_sum);
  CHECK_FALSE(n.evaluation.context_change_ignores_recruitment);
  CHECK_FALSE(n.copy_known_places);
  CHECK_FALSE(n.floor_recruitment);
  CHECK_FALSE(n.exhausted_place_recruitment);
  CHECK_FALSE(n.home_context_ties);
  CHECK_FALSE(n.recruit_only_during_interaction);
  CHECK(n.panorama_weight == 1.0F);
  CHECK(paper.gripper.settle_s == 0.0F);
  CHECK(n.obstacle_memory_s == 0.0F);
  CHECK(n.network.contexts.place_tolerance == 0.0F);
  CHECK_FALSE(n.network.inhibition.gripper_contexts_ignore_obstacles);
  CHECK(paper.heading_estimator.compass_time_constant_s == 0.0F);
  CHECK(n.steering_blend == 0.0F);
}
