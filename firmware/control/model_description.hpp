#pragma once
// The model the controller runs, as one description. Each departure of leash from the paper's Sec. II
// (docs/model.md) is a named switch: on, ours (every parameter struct's default); off, the paper's equation or
// sentence, which the switch's unit test checks. The switches only set parameters of the modules that implement
// them; no code is forked.
//
// As text (host/config/model_description_text.hpp) a description is a base and changes: "leash" (every switch on,
// the default), "paper" (every switch off: Sec. II as written), then "+name" turns a switch on and "-name" off.

#include <array>
#include <cstddef>

#include "firmware/control/controller.hpp"

namespace leash {

struct ModelSwitch {
  const char* name;
  const char* paper;                        ///< what the paper has instead: what the switch restores when off
  void (*restore_paper)(ControllerParameters&);  ///< sets the paper's value
};

inline constexpr std::array<ModelSwitch, 21> kModelSwitches{{
    {"gripper_contexts", "Eq. 9 alone: only the specific contexts inhibit (no w^G)",
     [](ControllerParameters& p) { p.navigator.network.inhibition.gripper_contexts = false; }},
    {"width_specific_couples", "a new couple is free at every gripper width",
     [](ControllerParameters& p) { p.navigator.network.inhibition.width_specific_couples = false; }},
    {"context_gated_learning", "Eq. 9's W_i (C^a_j I_i - w^I_ij) for every context j",
     [](ControllerParameters& p) { p.navigator.network.inhibition.learning_gated_by_context = false; }},
    {"reset_before_learning", "Eq. 9's NC reset and Hebbian terms summed in one step",
     [](ControllerParameters& p) { p.navigator.network.inhibition.reset_before_learning = false; }},
    {"keep_inhibitions_on_recruitment", "Eq. 9's V^PC term: a recruitment resets the context's inhibitions",
     [](ControllerParameters& p) { p.navigator.network.inhibition.reset_on_recruitment = true; }},
    {"vigilance_rate", "Eq. 10: V moves all the way to PC^I_{i_M} at each new correction (eps_V = 1)",
     [](ControllerParameters& p) { p.navigator.network.vigilance.rate = 1.0F; }},
    {"vigilance_reset_on_every_recruitment", "Eq. 10's V^PC term: V resets only when V^PC recruits",
     [](ControllerParameters& p) { p.navigator.vigilance_reset_on_every_recruitment = false; }},
    {"clamped_memory", "Eq. 8's [x]+ bounds only M^W(t - dt) - gamma",
     [](ControllerParameters& p) { p.navigator.evaluation.memory.clamp_sum = false; }},
    {"context_change_ignores_recruitment", "C^C = 1 whenever the index in C^a changes, a new context included",
     [](ControllerParameters& p) { p.navigator.evaluation.context_change_ignores_recruitment = false; }},
    {"place_copies", "V^PC recruits a new place cell on the current view",
     [](ControllerParameters& p) { p.navigator.copy_known_places = false; }},
    {"recruitment_floor", "couples are recruited by V^PC (and the first one, where no place cell answers)",
     [](ControllerParameters& p) { p.navigator.floor_recruitment = false; }},
    {"exhausted_place", "a known place whose couples are all inhibited waits for V^PC",
     [](ControllerParameters& p) { p.navigator.exhausted_place_recruitment = false; }},
    {"home_context_ties", "i_M = argmax PC^I: a tie goes to the lowest index",
     [](ControllerParameters& p) { p.navigator.home_context_ties = false; }},
    {"recruit_only_during_interaction", "V^PC recruits whenever it fires, the teacher correcting or not",
     [](ControllerParameters& p) { p.navigator.recruit_only_during_interaction = false; }},
    {"panorama_integration", "PC^R is the recognition of the last panorama alone",
     [](ControllerParameters& p) { p.navigator.panorama_weight = 1.0F; }},
    {"gripper_read_at_rest", "GS is the class of the width measured now, jaws moving or not",
     [](ControllerParameters& p) { p.gripper.settle_s = 0.0F; }},
    {"obstacle_memory", "US is the range read now",
     [](ControllerParameters& p) { p.navigator.obstacle_memory_s = 0.0F; }},
    {"contexts_match_near_places", "Eq. 4's place code is the raw winner alone",
     [](ControllerParameters& p) { p.navigator.network.contexts.place_tolerance = 0.0F; }},
    {"obstacle_corrections_stay_specific", "a gripper context keeps every wrong couple, an obstacle ahead or not",
     [](ControllerParameters& p) { p.navigator.network.inhibition.gripper_contexts_ignore_obstacles = false; }},
    {"heading_estimate", "theta_cur is the compass's read",
     [](ControllerParameters& p) { p.heading_estimator.compass_time_constant_s = 0.0F; }},
    {"steering_by_nearby_couples", "the winning couple's orientation is the one to follow",
     [](ControllerParameters& p) { p.navigator.steering_blend = 0.0F; }},
}};

/// Which switches are on (ours).
struct ModelDescription {
  std::array<bool, kModelSwitches.size()> ours{};

  static ModelDescription leash() {
    ModelDescription description;
    description.ours.fill(true);
    return description;
  }
  static ModelDescription paper() { return ModelDescription{}; }
};

/// Sets, in `parameters`, the paper's value of every switch `description` turns off; the others keep theirs.
inline void apply_model_description(const ModelDescription& description, ControllerParameters& parameters) {
  for (std::size_t i = 0; i < kModelSwitches.size(); ++i) {
    if (!description.ours[i]) kModelSwitches[i].restore_paper(parameters);
  }
}

}  // namespace leash
