#pragma once
// The action evaluation block of the paper's Fig. 2, detailed in its Fig. 3: one step of Eq. 1-10.
//
// Order within a step (the feedback loops read the previous step's values, as a neural simulator would):
//   1. D^W for the winner i_M chosen with I(t - dt)            Eq. 1-3
//   2. W from D^W, M^W(t - dt) and NI                          Eq. 7
//   3. contexts: X, C, recruitment under lambda^C, C^a         Eq. 4-6
//   4. C^C, then M^W(t) and NC                                 Eq. 8
//   5. I, w^I and the gripper contexts' w^G                    Eq. 9
//   6. V, w^V and V^PC                                         Eq. 10
// C^C compares the context Eq. 6 recognises before any recruitment with the previous step's active context:
// recruiting a context for a situation no context knew is not itself a change of context, and must not wipe the
// wrong couples that caused the recruitment.

#include <cstddef>

#include "firmware/common/capacity.hpp"
#include "firmware/model/network.hpp"
#include "firmware/model/wrong_action_detection.hpp"
#include "firmware/model/wrong_action_memory.hpp"

namespace leash {

struct ActionEvaluationParameters {
  WrongActionParameters wrong_action;
  WrongActionMemoryParameters memory;
  /// C^C compares the context recognised before any recruitment with the previous active context, so recruiting
  /// a context is not a change of context. Off, as written: C^C = 1 whenever the index in C^a changes, a new
  /// context included, which empties M^W at the step its wrong couples caused the recruitment.
  bool context_change_ignores_recruitment = true;
};

struct EvaluationInput {
  float dt_s = 0.0F;
  float heading_rad = 0.0F;           ///< theta_cur(t)
  float previous_heading_rad = 0.0F;  ///< theta_cur(t - dt)
  bool interaction = false;           ///< the teacher is correcting (NI = 0)
  bool obstacle_ahead = false;        ///< US
  GripperWidthClass gripper = GripperWidthClass::open;  ///< GS
  int raw_winner = kNone;             ///< argmax PC^R, the place code of X
  const float* place_activities = nullptr;  ///< PC^R, place_count values (contexts may match near places)
  std::size_t place_count = 0;
  Competition competition;            ///< i_M, PC^I_{i_M}, theta_d
};

struct EvaluationResult {
  WrongActionEvaluation action;   ///< S, Delta S^B, D^W of the winner
  int wrong_winner = kNone;       ///< the couple detected wrong this step
  bool any_wrong = false;         ///< some W_i active
  ContextUpdate context;          ///< C, C^a, recruitment
  bool context_changed = false;   ///< C^C
  bool new_correction = false;    ///< NC
  bool memory_active = false;     ///< some M^W_i > 0
  float vigilance = 0.0F;         ///< V
  bool recruit_couple = false;    ///< V^PC
};

template <class Capacity>
class ActionEvaluation {
 public:
  using Layer = std::array<float, Capacity::place_cells>;

  explicit ActionEvaluation(const ActionEvaluationParameters& parameters = {})
      : parameters_(parameters), memory_(parameters.memory) {}

  EvaluationResult step(Network<Capacity>& network, const EvaluationInput& input) {
    EvaluationResult result;
    const Competition& competition = input.competition;
    if (competition.winner != kNone) {
      result.action = evaluate_action(competition.desired_orientation_rad, input.previous_heading_rad,
                                      input.heading_rad, parameters_.wrong_action);
      if (result.action.wrong > 0.0F) result.wrong_winner = competition.winner;
    }

    WrongActionMemoryUpdate memory = memory_.compute_wrong(result.wrong_winner, !input.interaction);
    result.any_wrong = memory.any_wrong;

    typename ContextLayer<Capacity>::Input x;
    ContextLayer<Capacity>::encode(input.raw_winner, input.obstacle_ahead, input.gripper, x);
    typename ContextLayer<Capacity>::Input matched = x;
    if (input.place_activities != nullptr) {
      network.contexts.widen_places(input.place_activities, input.place_count, input.raw_winner, matched);
    }
    result.context = network.contexts.update(x, matched, result.any_wrong);
    const int compared = parameters_.context_change_ignores_recruitment ? result.context.recognised
                                                                        : result.context.active;
    result.context_changed = compared != previous_active_context_;
    previous_active_context_ = result.context.active;

    memory = memory_.update_memory(result.context_changed, input.dt_s, memory);
    result.new_correction = memory.new_correction;
    result.memory_active = memory.memory_active;

    network.inhibition.update(memory_.wrong(), result.context.active, result.new_correction, input.gripper,
                              input.obstacle_ahead);

    network.vigilance.learn(result.context.active, result.new_correction, competition.winner_activity);
    result.vigilance = network.vigilance.vigilance(result.context.active);
    // With every couple inhibited there is no winner and PC^I_{i_M} = 0: any vigilance asks for a new couple.
    result.recruit_couple = ContextualVigilance<Capacity>::recruitment_needed(result.vigilance, competition.winner_activity);
    return result;
  }

  const Layer& wrong() const { return memory_.wrong(); }
  const Layer& memory() const { return memory_.memory(); }
  /// Forget the short-term state (after a safety stop or a memory load): learned weights are untouched.
  void reset_short_term() {
    memory_.clear();
    previous_active_context_ = kNone;
  }

 private:
  ActionEvaluationParameters parameters_;
  WrongActionMemory<Capacity> memory_;
  int previous_active_context_ = kNone;
};

}  // namespace leash
