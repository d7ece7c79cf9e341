#pragma once
// The learning navigator: place cells, couples, action evaluation, couple recruitment and heading control, one
// step at a time, from already-extracted panoramas. The Controller feeds it from the camera sweep; the scripted
// scenarios feed it synthetic panoramas.
//
// A step:
//   1. a new panorama updates PC^R (about once per second, when the pan sweep completes), PC^R integrating the
//      recognition of the last panoramas rather than following the last one alone;
//   2. the competition picks i_M with the previous step's inhibition I, ties going to a couple recruited in the
//      context I came from (couples.hpp);
//   3. the action evaluation runs Eq. 1-10;
//   4. during an interaction, a couple is recruited when V^PC fires, when no place cell is known or none is above
//      the recruitment floor (trajectory learning, the paper's ref [10]), or when the place is known but every
//      couple on it is inhibited, so that a couple of another place wins (docs/model.md). The context it was
//      recruited in becomes its home context and forgets its vigilance (the V^PC term of Eq. 10); its inhibitions
//      are kept, and the new couple starts inhibited at the gripper widths it was not taught at (inhibition.hpp).
//      Where the place is known (the raw winner is above the floor) the new couple is put on the raw winner's
//      place: a copy of its place cell, so the place code the contexts are learned on does not change under them
//      (docs/model.md, recruitment); elsewhere it gets a new place cell on the current panorama.
//      When the place-cell memory is full, the gripper context of the current width releases the raw winner's
//      place instead (inhibition.hpp), so its old couples compete again;
//   5. couples recruited in this interaction follow the heading, and keep it when the interaction ends;
//   6. the teacher's turn rate, or the turn toward theta_d, sets the motion; obstacles slow it.

#include <cstddef>
#include <cstdint>

#include "firmware/common/capacity.hpp"
#include "firmware/control/heading_controller.hpp"
#include "firmware/control/teaching.hpp"
#include "firmware/model/action_evaluation.hpp"
#include "firmware/model/network.hpp"

namespace leash {

struct NavigatorParameters {
  NetworkParameters network;
  ActionEvaluationParameters evaluation;
  HeadingControlParameters heading;
  /// During an interaction, a couple is recruited on a new place cell when no place cell's raw activity reaches
  /// this; above it the place is known, and a V^PC couple shares the raw winner's place. Lower recruits too few
  /// places to hold the routes, higher recruits places the routes do not need (docs/experiment-log.md).
  float place_recruitment_floor = 0.4F;
  /// Steering from the couples near the winner (Couples::steering_orientation): the margin of PC^I below the
  /// winner's within which couples add their orientation to where the robot steers; 0: the winner's alone, as the
  /// paper (the model switch steering_by_nearby_couples). The wrong-action detection judges the winner's
  /// orientation either way. Couples recruited on either side of a route lean back toward it; steering by the
  /// winner alone swings the robot from one side's lean to the other's, steering by their mean follows the route
  /// (docs/model.md, steering).
  float steering_blend = 0.25F;
  /// Only couples whose orientation is within this of the winner's join the mean: near orientations merge, far
  /// ones (another leg of the task, the alternative a specific context left free) do not pull the robot.
  float steering_window_rad = 1.0F;
  /// The weight of a new panorama in PC^R: PC^R <- w * recognition + (1 - w) * PC^R, once per panorama (1: the
  /// last panorama alone). A place cell's recognition varies from one sweep to the next at the same spot (image
  /// noise, a few degrees of heading), so near the border of two places the raw winner flipped for one panorama, a
  /// couple with no context for the gripper state won for that second, and the teacher corrected a robot that the
  /// next panorama would have put right. Averaging two panoramas makes such flips rare while PC^R still follows
  /// the robot within a couple of sweeps (measured in docs/experiment-log.md). The first panorama after a start or
  /// a reset is taken whole.
  float panorama_weight = 0.5F;
  /// US: an echo closer than this is a frontal obstacle.
  float obstacle_range_m = 0.5F;
  /// US stays on this long after the last echo inside the obstacle range. A robot that turns away from a block
  /// has not left it: without the memory, what it learns while the teacher leads it around the block is learned
  /// with the obstacle neuron off, and acts where there is no block.
  float obstacle_memory_s = 2.0F;

  // Where the navigator departs from the paper's Sec. II, each on by default; off restores the paper's text
  // (docs/model.md; the whole set is firmware/control/model_description.hpp).

  /// During an interaction, a couple is recruited when no place cell reaches place_recruitment_floor. Off: only
  /// V^PC recruits, and the very first couple when no place cell answers at all.
  bool floor_recruitment = true;
  /// A couple recruited on a known place (raw winner above the floor) is a copy of the raw winner's place cell.
  /// Off: "a new place-cell/orientation couple", a place cell learned on the current panorama.
  bool copy_known_places = true;
  /// During an interaction, a known place none of whose couples can win asks for a new couple. Off: V^PC alone.
  bool exhausted_place_recruitment = true;
  /// Couples tied in PC^I go to the one recruited in the active context. Off: i_M = argmax, the lowest index.
  bool home_context_ties = true;
  /// Eq. 10's V^PC term resets the vigilance of the active context at every recruitment. Off: only when V^PC
  /// asked for the couple.
  bool vigilance_reset_on_every_recruitment = true;
  /// V^PC recruits only while the teacher interacts, since the new couple takes the orientation the teacher
  /// leaves the robot in. Off: V^PC recruits whenever it fires; outside an interaction the couple keeps the
  /// heading the robot has then.
  bool recruit_only_during_interaction = true;
};

struct NavigatorInput {
  double time_s = 0.0;
  float heading_rad = 0.0F;   ///< theta_cur, compass frame
  float range_m = 0.0F;       ///< ultrasonic range ahead
  GripperWidthClass gripper = GripperWidthClass::open;
  TeacherTurn teacher;
};

/// What the navigator learned and refused, since it started (the refusals are how exhaustion is reported).
struct RecruitmentCounters {
  std::uint32_t place_cells = 0;         ///< couples recruited
  std::uint32_t contexts = 0;            ///< contexts recruited
  std::uint32_t corrections = 0;         ///< correction phases (NC)
  std::uint32_t place_cells_full = 0;    ///< recruitments refused: place-cell capacity reached
  std::uint32_t too_few_landmarks = 0;   ///< recruitments refused: the panorama is too poor
  std::uint32_t no_panorama = 0;         ///< recruitments refused: no panorama seen yet
  std::uint32_t contexts_full = 0;       ///< context recruitments refused: capacity reached
};

struct NavigatorState {
  double time_s = 0.0;
  float heading_rad = 0.0F;
  int raw_winner = kNone;              ///< argmax PC^R
  float raw_winner_activity = 0.0F;
  Competition competition;             ///< i_M, PC^I_{i_M}, theta_d
  /// The context whose inhibitions (and home-context ties) the competition used: the one active last step.
  int competing_context = kNone;
  /// The couple that would have won without that context: neither its w^I nor its ties. Differs from
  /// competition.winner when the specific context decided the winner.
  int context_free_winner = kNone;
  bool interaction = false;
  bool obstacle_ahead = false;         ///< US: the range is below the obstacle range
  GripperWidthClass gripper = GripperWidthClass::open;  ///< GS
  EvaluationResult evaluation;
  int recruited_place_cell = kNone;    ///< the couple recruited this step
  /// With recruited_place_cell: the place cell it copies (a couple on a known place), or kNone for a new place cell.
  int recruited_copy_of = kNone;
  std::uint32_t inhibited_in_active = 0;  ///< how many place cells the active context inhibits (0: none active)
  bool panorama_updated = false;
  RecruitmentCounters counters;
  Motion motion;
};

template <class Capacity>
class Navigator {
 public:
  using Layer = std::array<float, Capacity::place_cells>;

  explicit Navigator(const NavigatorParameters& parameters = {})
      : parameters_(parameters), network_(parameters.network), evaluation_(parameters.evaluation) {}

  /// Recognises landmarks of the sweep in progress, each in the slot PanoramaBuilder::add gave it, ahead of the
  /// step that completes their panorama: the place cells' recognition, most of a panorama's cost, is spread over
  /// the sweep's images instead of falling on one control step.
  template <std::size_t MaxViews>
  void recognise_landmarks(const SlotViews<MaxViews>& views) {
    network_.place_cells.recognise(views, network_.landmarks);
  }

  /// One control step. `panorama` is a newly completed panorama, or nullptr. `slots`, when given, says where
  /// recognise_landmarks() kept the recognition of each of its landmarks (PanoramaBuilder::slots()); without it the
  /// whole panorama is recognised in this step.
  Motion step(const NavigatorInput& in, const Panorama<Capacity>* panorama,
              const PanoramaSlots<Capacity>* slots = nullptr) {
    const double time_s = in.time_s;
    const float heading_rad = in.heading_rad;
    const TeacherTurn& teacher = in.teacher;
    const float dt_s = has_stepped_ ? static_cast<float>(time_s - state_.time_s) : 0.0F;
    const float previous_heading_rad = has_stepped_ ? state_.heading_rad : heading_rad;
    const bool interaction_ended = state_.interaction && !teacher.interaction;
    state_.time_s = time_s;
    state_.heading_rad = heading_rad;
    state_.interaction = teacher.interaction;
    state_.recruited_place_cell = kNone;
    state_.recruited_copy_of = kNone;
    state_.panorama_updated = panorama != nullptr;
    has_stepped_ = true;

    if (panorama != nullptr) {
      panorama_ = *panorama;
      has_panorama_ = true;
      integrate_recognition(slots);
    }
    update_raw_winner();

    state_.competing_context = state_.evaluation.context.active;
    const int tie_context = parameters_.home_context_ties ? state_.competing_context : kNone;
    state_.competition = network_.couples.compete(raw_, network_.inhibition.inhibition(), network_.place_cells.size(),
                                                  tie_context, biased_);
    state_.context_free_winner =
        state_.competing_context == kNone
            ? state_.competition.winner
            : network_.couples.compete(raw_, network_.inhibition.general_inhibition(), network_.place_cells.size(),
                                       kNone, context_free_biased_).winner;

    EvaluationInput input;
    input.dt_s = dt_s;
    input.heading_rad = heading_rad;
    input.previous_heading_rad = previous_heading_rad;
    input.interaction = teacher.interaction;
    if (in.range_m < parameters_.obstacle_range_m) last_obstacle_s_ = time_s;
    state_.obstacle_ahead = time_s - last_obstacle_s_ <= parameters_.obstacle_memory_s;
    state_.gripper = in.gripper;
    input.obstacle_ahead = state_.obstacle_ahead;
    input.gripper = in.gripper;
    input.raw_winner = state_.raw_winner;
    input.place_activities = raw_.data();
    input.place_count = network_.place_cells.size();
    input.competition = state_.competition;
    state_.evaluation = evaluation_.step(network_, input);
    count(state_.evaluation);

    if (recruitment_wanted(teacher.interaction)) recruit_couple(heading_rad, teacher.interaction);
    network_.couples.follow_heading(heading_rad, interaction_ended);
    const int active = state_.evaluation.context.active;
    state_.inhibited_in_active =
        active == kNone ? 0U
                        : static_cast<std::uint32_t>(network_.inhibition.inhibited_count(static_cast<std::size_t>(active)));

    state_.motion.forward_mps = obstacle_limited_speed(in.range_m, parameters_.heading);
    if (teacher.interaction) {
      state_.motion.turn_radps = teacher.turn_radps;
    } else if (state_.competition.winner != kNone) {
      const float steering_rad = network_.couples.steering_orientation(biased_, network_.place_cells.size(),
                                                                       state_.competition, parameters_.steering_blend,
                                                                       parameters_.steering_window_rad);
      state_.motion.turn_radps = heading_turn_rate(steering_rad, heading_rad, parameters_.heading,
                                                     state_.motion.turn_radps);
      if (turning_around(steering_rad, heading_rad, parameters_.heading)) state_.motion.forward_mps = 0.0F;
    } else {
      state_.motion.turn_radps = 0.0F;
    }
    return state_.motion;
  }

  /// Forget the short-term state (the robot was stopped); learned weights stay.
  void reset_short_term() {
    evaluation_.reset_short_term();
    has_recognition_ = false;
    has_stepped_ = false;
    state_.interaction = false;
    last_obstacle_s_ = kNoObstacleYet_s;
  }

  const NavigatorState& state() const { return state_; }
  const Network<Capacity>& network() const { return network_; }
  /// Replaces what was learned with `network` (a loaded memory, or one taught elsewhere) and forgets everything
  /// that was about the old one: the short-term state and the place cells' activities, which were indexed by its
  /// place cells.
  void load_network(const Network<Capacity>& network) {
    network_ = network;
    network_.place_cells.forget_recognition();
    reset_short_term();
    recognition_.fill(0.0F);
    raw_.fill(0.0F);
    biased_.fill(0.0F);
  }
  /// PC^R, integrated over the last panoramas (`panorama_weight`).
  const Layer& raw_activities() const { return raw_; }
  /// The place cells' recognition of the last panorama alone, before that integration: what one view says.
  const Layer& recognition() const { return recognition_; }
  const Layer& biased_activities() const { return biased_; }
  const ActionEvaluation<Capacity>& evaluation() const { return evaluation_; }

 private:
  /// PC^R from the new panorama, leaky over panoramas (`panorama_weight`). Copies of a place cell receive the
  /// same recognition and the same history, so they stay bit-identical to their source.
  void integrate_recognition(const PanoramaSlots<Capacity>* slots) {
    if (slots != nullptr) {
      network_.place_cells.compute(panorama_, *slots, network_.landmarks, recognition_);
    } else {
      network_.place_cells.compute(panorama_, network_.landmarks, recognition_);
    }
    const float weight = has_recognition_ ? parameters_.panorama_weight : 1.0F;
    for (std::size_t i = 0; i < network_.place_cells.size(); ++i) {
      raw_[i] = weight * recognition_[i] + (1.0F - weight) * raw_[i];
    }
    has_recognition_ = true;
  }

  void update_raw_winner() {
    state_.raw_winner = kNone;
    state_.raw_winner_activity = 0.0F;
    for (std::size_t i = 0; i < network_.place_cells.size(); ++i) {
      if (raw_[i] > state_.raw_winner_activity) {
        state_.raw_winner = static_cast<int>(i);
        state_.raw_winner_activity = raw_[i];
      }
    }
  }

  /// Some place cell answers at least the recruitment floor: the robot is at a place it knows.
  bool place_known() const {
    return state_.raw_winner != kNone && state_.raw_winner_activity >= parameters_.place_recruitment_floor;
  }

  /// The place is known, but inhibition has left none of its couples to win: the winner, if any, is a couple of
  /// another place, whose raw activity is below the raw winner's (a copy of the raw winner ties with it exactly).
  bool place_exhausted() const {
    if (!place_known()) return false;
    const int winner = state_.competition.winner;
    return winner == kNone || raw_[static_cast<std::size_t>(winner)] < state_.raw_winner_activity;
  }

  /// The triggers of a recruitment (docs/model.md, recruitment): V^PC, and during an interaction an unknown place
  /// or an exhausted one.
  bool recruitment_wanted(bool interaction) const {
    if (state_.evaluation.recruit_couple && (interaction || !parameters_.recruit_only_during_interaction)) return true;
    if (!interaction) return false;
    const bool unknown_place = parameters_.floor_recruitment ? !place_known() : state_.raw_winner == kNone;
    return unknown_place || (parameters_.exhausted_place_recruitment && place_exhausted());
  }

  void recruit_couple(float heading_rad, bool interaction) {
    if (!has_panorama_) {
      ++state_.counters.no_panorama;
      return;
    }
    int index = kNone;
    const bool on_known_place = parameters_.copy_known_places && place_known();
    const auto source = static_cast<std::size_t>(state_.raw_winner);
    const PlaceRecruitment recruitment = on_known_place
                                             ? network_.place_cells.recruit_copy(source, index)
                                             : network_.place_cells.recruit_on_computed(panorama_, network_.landmarks,
                                                                                        index);
    switch (recruitment) {
      case PlaceRecruitment::place_cells_full:
        ++state_.counters.place_cells_full;
        release_raw_winner_place();
        return;
      case PlaceRecruitment::too_few_landmarks: ++state_.counters.too_few_landmarks; return;
      case PlaceRecruitment::recruited: break;
    }
    const auto cell = static_cast<std::size_t>(index);
    const int context = state_.evaluation.context.active;
    network_.couples.add(cell, heading_rad, context, interaction);
    network_.inhibition.recruited(cell, state_.gripper);
    // A copy takes its source's PC^R, history included; a new place cell starts from its recognition now.
    recognition_[cell] = on_known_place ? recognition_[source]
                                        : network_.place_cells.activity_of(cell, panorama_, network_.landmarks);
    raw_[cell] = on_known_place ? raw_[source] : recognition_[cell];
    update_raw_winner();
    if (context != kNone) {
      // The V^PC terms of Eq. 9 and Eq. 10, for the context the couple was recruited in.
      const auto j = static_cast<std::size_t>(context);
      const bool asked_by_vigilance = state_.evaluation.recruit_couple;
      if (asked_by_vigilance || parameters_.vigilance_reset_on_every_recruitment) network_.vigilance.reset_context(j);
      if (asked_by_vigilance) network_.inhibition.recruited_in_context(j);
    }
    state_.recruited_place_cell = index;
    state_.recruited_copy_of = on_known_place ? static_cast<int>(source) : kNone;
    ++state_.counters.place_cells;
  }

  /// No couple can be recruited: the gripper context of the current width lets every couple on the raw winner's
  /// place (the cell and its copies) compete again, so that the specific contexts of Eq. 9, which a new correction
  /// resets, choose among them. Without this a full memory ends with every couple silenced at a width and nothing
  /// to follow (docs/model.md, capacities).
  void release_raw_winner_place() {
    if (state_.raw_winner == kNone) return;
    const auto place = static_cast<std::size_t>(state_.raw_winner);
    for (std::size_t i = 0; i < network_.place_cells.size(); ++i) {
      if (network_.place_cells.same_place(i, place)) network_.inhibition.release_gripper(i, state_.gripper);
    }
  }

  void count(const EvaluationResult& evaluation) {
    if (evaluation.context.recruited) ++state_.counters.contexts;
    if (evaluation.context.exhausted) ++state_.counters.contexts_full;
    if (evaluation.new_correction) ++state_.counters.corrections;
  }

  NavigatorParameters parameters_;
  Network<Capacity> network_;
  ActionEvaluation<Capacity> evaluation_;
  NavigatorState state_;
  Panorama<Capacity> panorama_;
  bool has_panorama_ = false;
  bool has_stepped_ = false;
  bool has_recognition_ = false;  ///< PC^R holds a panorama since the start or the last reset
  Layer recognition_{};           ///< the place cells' recognition of the last panorama alone
  Layer raw_{};
  Layer biased_{};
  Layer context_free_biased_{};  ///< PC^I of the competition without the active context
  static constexpr double kNoObstacleYet_s = -1.0e9;
  double last_obstacle_s_ = kNoObstacleYet_s;  ///< when the sonar last read an obstacle
};

}  // namespace leash
