#include "sim/runner/sil_scenario.hpp"

#include <array>
#include <bit>
#include <memory>
#include <stdexcept>

#include "firmware/common/angles.hpp"

namespace leash::sim {

namespace {
/// Mixed into the run's seed for the occasional blocks' draws, so that they are a stream of their own.
constexpr std::uint64_t kPresenceStream = 0x6F63636173696F6EULL;
/// A context decides the winner only if the couple it makes win points elsewhere than the one that would win
/// without it: choosing between couples of one direction changes nothing the robot does.
constexpr float kOtherDirection_rad = 0.2F;

/// The specific context whose inhibitions or ties made a couple of another direction win this step, or kNone.
int deciding_context(const NavigatorState& state, const Couples<DefaultCapacity>& couples) {
  const int winner = state.competition.winner;
  const int context_free = state.context_free_winner;
  if (state.competing_context == kNone || winner == context_free) return kNone;
  if (winner == kNone || context_free == kNone) return state.competing_context;
  const float apart_rad = circular_distance(couples.orientation_rad(static_cast<std::size_t>(winner)),
                                            couples.orientation_rad(static_cast<std::size_t>(context_free)));
  return apart_rad > kOtherDirection_rad ? state.competing_context : kNone;
}
}  // namespace

const char* to_string(ScenarioKind kind) {
  return kind == ScenarioKind::circuit ? "circuit" : "pick-and-place";
}

SilScenario::SilScenario(const WorldDescription& world, const SimulationParameters& simulation,
                         const SilScenarioParameters& parameters)
    : parameters_(parameters),
      simulation_(world, simulation),
      teacher_(parameters.teacher),
      circuit_(parameters.circuit),
      pick_and_place_(world, parameters.pick_and_place),
      presence_draws_(simulation.devices.seed ^ kPresenceStream) {
  if (parameters.kind == ScenarioKind::pick_and_place && !pick_and_place_.valid()) {
    throw std::runtime_error(PickAndPlaceTask::required_blocks(parameters.pick_and_place));
  }
}

void SilScenario::load_memory(const Network<DefaultCapacity>& network) {
  simulation_.mutable_controller().mutable_navigator().load_network(network);
  PlaceCellRecord loaded_cell;
  loaded_cell.loaded = true;
  ContextRecord loaded_context;
  loaded_context.loaded = true;
  place_cells_.assign(network.place_cells.size(), loaded_cell);
  contexts_.assign(network.contexts.size(), loaded_context);
}

Guidance SilScenario::guide() {
  const Pose2D pose = simulation_.pose();
  if (parameters_.kind == ScenarioKind::circuit) return circuit_.update(pose, GripperWidthClass::open);
  // Objects alternate: the rounds started so far decide the next one (small first).
  const ObjectSize next = pick_and_place_.rounds_completed() % 2 == 0 ? ObjectSize::small : ObjectSize::big;
  return pick_and_place_.update(pose, simulation_.time_s(), next);
}

void SilScenario::step() {
  const Guidance guidance = guide();
  round_completed_ = round_completed_ || guidance.round_completed;
  const std::uint32_t corrections_before = teacher_.corrections();
  const float heading_rad = simulation_.pose().heading_rad;
  const float right_heading_rad = nearest_right_heading_rad(heading_rad, guidance);
  const bool standing_still = standing_still_.update(simulation_.pose(), simulation_.time_s());
  const float axis = teacher_.turn_axis(heading_rad, right_heading_rad, simulation_.time_s(), guidance.may_correct,
                                        standing_still || guidance.into_block,
                                        guidance.overshoot_rad);
  if (teacher_.corrections() != corrections_before) record_correction();
  simulation_.set_joystick(axis, guidance.press);
  simulation_.step();
  record();
  if (observer_ != nullptr) observer_->on_step(simulation_);
  if (trace_ != nullptr) {
    trace_->write(simulation_.pose(), {rounds_, right_heading_rad, axis}, simulation_.command(),
                  simulation_.controller().navigator().state(), simulation_.collisions());
  }
}

void SilScenario::record_correction() {
  const NavigatorState& state = simulation_.controller().navigator().state();
  CorrectionRecord correction;
  correction.round = rounds_;
  correction.pose = simulation_.pose();
  if (parameters_.kind == ScenarioKind::pick_and_place) {
    correction.object = to_string(pick_and_place_.object());
    correction.phase = to_string(pick_and_place_.phase());
  }
  correction.raw_winner = state.raw_winner;
  correction.winner = state.competition.winner;
  correction.active_context = state.evaluation.context.active;
  corrections_.push_back(correction);
}

void SilScenario::record() {
  const Pose2D pose = simulation_.pose();
  for (float value : {pose.x_m, pose.y_m, pose.heading_rad}) {
    const auto bits = std::bit_cast<std::uint32_t>(value);
    for (int byte = 0; byte < 4; ++byte) {
      trajectory_hash_ = (trajectory_hash_ ^ ((bits >> (8 * byte)) & 0xFFU)) * 1099511628211ULL;
    }
  }
  if (simulation_.time_s() >= next_sample_s_) {
    next_sample_s_ = simulation_.time_s() + parameters_.trajectory_sample_period_s;
    (reproducing_ ? reproduction_trajectory_ : learning_trajectory_).push_back({pose.x_m, pose.y_m});
  }
  const NavigatorState& state = simulation_.controller().navigator().state();
  if (state.recruited_place_cell != kNone) {
    place_cells_.push_back({pose, false, state.recruited_copy_of, state.gripper});
  }
  if (state.evaluation.context.recruited) {
    contexts_.push_back({{pose.x_m, pose.y_m}, state.raw_winner, 0});
  }
  const int deciding = deciding_context(state, simulation_.controller().navigator().network().couples);
  if (reproducing_ && deciding != kNone && !state.interaction && static_cast<std::size_t>(deciding) < contexts_.size()) {
    ++contexts_[static_cast<std::size_t>(deciding)].changed_winner_steps;
  }
}

std::vector<ExcursionReport> SilScenario::run_excursions() {
  const ExcursionParameters& excursions = parameters_.excursions;
  constexpr std::array<GripperWidthClass, 3> kStates{GripperWidthClass::open, GripperWidthClass::small_object,
                                                     GripperWidthClass::big_object};
  const std::uint64_t seed = simulation_.parameters().devices.seed;
  const std::vector<Pose2D> starts = excursion_starts(simulation_.world(), excursions, seed,
                                                      excursions.per_gripper_state * static_cast<int>(kStates.size()));
  auto& navigator = simulation_.mutable_controller().mutable_navigator();
  std::vector<ExcursionReport> reports;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    HeadingTeacherParameters teacher = parameters_.teacher;
    // A varied teacher draws each excursion's corrections afresh.
    if (teacher.variability) teacher.variability->seed ^= (k + 1) * 0x9E3779B97F4A7C15ULL;
    // On the heap: a network is megabytes.
    auto network = std::make_unique<Network<DefaultCapacity>>(navigator.network());
    reports.push_back(run_excursion(simulation_.world(), simulation_.parameters(), teacher, parameters_.pick_and_place,
                                    excursions, *network, starts[k], kStates[k % kStates.size()]));
    navigator.load_network(*network);
    for (const ExcursionRecruitment& recruitment : reports.back().recruitments) {
      if (recruitment.context) {
        contexts_.push_back({{recruitment.pose.x_m, recruitment.pose.y_m}, recruitment.raw_winner, 0});
      } else {
        place_cells_.push_back({recruitment.pose, false, recruitment.copy_of, recruitment.gripper});
      }
    }
  }
  return reports;
}

std::uint32_t SilScenario::place_occasional_blocks() {
  std::uint32_t present_count = 0;
  const std::vector<Block>& blocks = simulation_.world().blocks;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (!blocks[i].occasional()) continue;
    const bool present = presence_draws_.uniform(0.0, 1.0) < static_cast<double>(blocks[i].presence);
    simulation_.set_block_present(i, present);
    pick_and_place_.set_block_present(i, present);
    present_count += present ? 1U : 0U;
  }
  return present_count;
}

RoundReport SilScenario::run_round() {
  RoundReport report;
  report.round = ++rounds_;
  const std::uint32_t corrections_before = teacher_.corrections();
  const std::uint32_t collisions_before = simulation_.collisions();
  const double end_s = simulation_.time_s() + parameters_.max_round_time_s;
  report.occasional_blocks_present = place_occasional_blocks();
  if (parameters_.kind == ScenarioKind::circuit && rounds_ == 1) circuit_.restart_round();
  // For pick-and-place, the first round starts with the approach to P and its first pick.
  round_completed_ = false;
  while (!round_completed_ && simulation_.time_s() < end_s) step();
  report.completed = round_completed_;
  if (parameters_.kind == ScenarioKind::pick_and_place) {
    report.object = to_string(pick_and_place_.object());
  }
  report.corrections = teacher_.corrections() - corrections_before;
  report.collisions = simulation_.collisions() - collisions_before;
  report.place_cells = simulation_.controller().navigator().network().place_cells.size();
  report.contexts = simulation_.controller().navigator().network().contexts.size();
  report.sim_time_s = simulation_.time_s();
  return report;
}

}  // namespace leash::sim
