#pragma once
// The inhibition layer I: the context-to-place-cell weights w^I (the paper, Sec. II-D, Eq. 9), and the gripper
// contexts' weights w^G.
//
//   I_i = [W_i + sum_j w^I_ij C^a_j + sum_g w^G_ig GS_g]+
//   Delta w^I_ij = W_i (C^a_j I_i - w^I_ij) - (NC + V^PC) C^a_j w^I_ij
//   Delta w^G_ig = W_i GS_g (1 - US) (1 - w^G_ig)      (the (1 - US) with gripper_contexts_ignore_obstacles)
//
// The V^PC term is not applied by default: a couple recruited in a context wins there by its home context
// (couples.hpp), and the inhibitions it would erase let that context's old wrong couples back (docs/model.md,
// recruitment). Two readings where the equation is terse, both argued in docs/model.md:
//  - The reset term is applied first: "when a new correction starts (NC = 1), the previously stored inhibitions
//    are reset", then the wrong couples of this phase are associated with the active context. Summing both terms
//    in one step would instead flip a stored 1 back to 0 for a couple that is wrong again.
//  - The Hebbian term is gated by the active context (C^a_j W_i (I_i - w^I_ij)). Read literally, W_i (-w^I_ij) for
//    every inactive context j would erase the inhibition of couple i everywhere else each time it is wrong here,
//    and a couple that is wrong in two situations (two gripper states, say) could never be inhibited in both.
// Each of the three is a switch of InhibitionParameters, so the equation as written can be run (the paper's model,
// firmware/control/model_description.hpp).
//
// The gripper contexts (w^G) are the paper's other way to build categories, from its introduction: "start from a
// general category (i.e. taking only a few modalities into account)". There is one per gripper width, active
// whenever the gripper is at that width (GS alone, whatever the place or the obstacle), and it keeps every couple
// detected wrong while it was active, with no reset: a couple wrong with a small object at one spot is not followed
// with a small object anywhere. The specific contexts of Eq. 4-6 stay as they are; a couple the gripper context
// silences where it is needed is replaced by a new couple. A new couple is known right only at the gripper width
// it is taught at, so it starts uninhibited there and, with width_specific_couples, inhibited at the other widths:
// a couple taught on the way to P, gripper open, is not followed away from P with the object before the teacher
// has shown the way there. The contexts of the paper are specific to one raw winner, and most of the corrections
// left after teaching began where no context knew the situation, which is what the general contexts answer
// (measured in docs/model.md). Where no new couple can be recruited (a full place-cell memory), the navigator
// releases the raw winner's place from the gripper context of the current width (release_gripper), and the
// specific contexts choose among its couples again; without that, a full memory ends with every couple silenced.

#include <array>
#include <cstddef>

#include "firmware/common/capacity.hpp"
#include "firmware/common/neural.hpp"
#include "firmware/model/contexts.hpp"

namespace leash {

struct InhibitionParameters {
  /// The gripper contexts (w^G, above). Off: the paper's Eq. 9 alone.
  bool gripper_contexts = true;
  /// With the gripper contexts: a couple is recruited for the gripper width it was taught at, and the gripper
  /// contexts of the other widths inhibit it from its recruitment on (recruited(), below). Off: a new couple is
  /// free at every width until it is detected wrong there.
  bool width_specific_couples = true;
  /// A couple wrong while an obstacle is ahead (US) is not kept by the gripper context: the obstacle is part of
  /// why it was wrong, and the same couple may be right at that width where no obstacle stands. That situation is
  /// left to the specific contexts, whose X codes US. Off: the gripper context keeps every wrong couple.
  bool gripper_contexts_ignore_obstacles = true;
  /// Eq. 9's Hebbian term only for the active context: C^a_j W_i (I_i - w^I_ij). Off, as written:
  /// W_i (C^a_j I_i - w^I_ij), which for every inactive context j drives w^I_ij to 0 while couple i is wrong.
  bool learning_gated_by_context = true;
  /// The NC reset is applied before the phase's wrong couples are associated. Off, as written: both terms of
  /// Eq. 9 from the same w^I, so a couple wrong again at the start of a phase drops to 0 for that step.
  bool reset_before_learning = true;
  /// Eq. 9's V^PC term: a couple recruited in a context resets that context's inhibitions ("the context/action
  /// association in the inhibition layer I is also reset for this context"). Off (ours): the new couple wins
  /// there by its home context and the old wrong couples stay inhibited.
  bool reset_on_recruitment = false;
};

template <class Capacity>
class InhibitionLayer {
 public:
  static constexpr std::size_t kPlaceCells = Capacity::place_cells;
  static constexpr std::size_t kContexts = Capacity::contexts;
  static constexpr std::size_t kGripperWidths = kGripperNeurons;
  using Layer = std::array<float, kPlaceCells>;

  explicit InhibitionLayer(const InhibitionParameters& parameters = {}) : parameters_(parameters) {}

  /// One step of Eq. 9 and of the gripper contexts. `active_context` is the one neuron of C^a, or kNone; `gripper`
  /// is GS and `obstacle_ahead` US. Returns I.
  const Layer& update(const Layer& wrong, int active_context, bool new_correction, GripperWidthClass gripper,
                      bool obstacle_ahead = false) {
    const auto g = static_cast<std::size_t>(gripper);
    if (parameters_.gripper_contexts && !(obstacle_ahead && parameters_.gripper_contexts_ignore_obstacles)) {
      for (std::size_t i = 0; i < kPlaceCells; ++i) gripper_weight(i, g) += wrong[i] * (1.0F - gripper_weight(i, g));
    }
    if (!parameters_.learning_gated_by_context) forget_wrong_elsewhere(wrong, active_context);
    for (std::size_t i = 0; i < kPlaceCells; ++i) general_inhibition_[i] = clamp_unit(wrong[i] + gripper_weight(i, g));
    if (active_context == kNone) {
      inhibition_ = general_inhibition_;
      return inhibition_;
    }
    const auto j = static_cast<std::size_t>(active_context);
    // NC resets the context before this phase's couples are learned, or, as written, in the same step from
    // w^I(t - dt): Delta w_ij = W_i (I_i - w_ij) - NC w_ij.
    if (new_correction && parameters_.reset_before_learning) forget(j);
    const float reset_with_learning = new_correction && !parameters_.reset_before_learning ? 1.0F : 0.0F;
    for (std::size_t i = 0; i < kPlaceCells; ++i) {
      inhibition_[i] = clamp_unit(wrong[i] + weight(i, j) + gripper_weight(i, g));
      weight(i, j) += wrong[i] * (inhibition_[i] - weight(i, j)) - reset_with_learning * weight(i, j);
    }
    return inhibition_;
  }

  /// A couple was recruited while context j was active: Eq. 9's V^PC term, when reset_on_recruitment.
  void recruited_in_context(std::size_t j) {
    if (parameters_.reset_on_recruitment) forget(j);
  }

  /// w^I_ij, stored context-major: C^a is one-hot, so a step reads one contiguous row.
  float weight(std::size_t i, std::size_t j) const { return weights_[j * kPlaceCells + i]; }
  float& weight(std::size_t i, std::size_t j) { return weights_[j * kPlaceCells + i]; }
  /// How many place cells context j inhibits (weight above one half).
  std::size_t inhibited_count(std::size_t j) const {
    std::size_t count = 0;
    for (std::size_t i = 0; i < kPlaceCells; ++i) count += weight(i, j) > 0.5F ? 1U : 0U;
    return count;
  }
  /// w^G_ig: how much the gripper context of width g inhibits place cell i (stored width-major).
  float gripper_weight(std::size_t i, std::size_t g) const { return gripper_weights_[g * kPlaceCells + i]; }
  float& gripper_weight(std::size_t i, std::size_t g) { return gripper_weights_[g * kPlaceCells + i]; }
  /// How many place cells the gripper context of `gripper` inhibits (weight above one half).
  std::size_t gripper_inhibited_count(GripperWidthClass gripper) const {
    std::size_t count = 0;
    const auto g = static_cast<std::size_t>(gripper);
    for (std::size_t i = 0; i < kPlaceCells; ++i) count += gripper_weight(i, g) > 0.5F ? 1U : 0U;
    return count;
  }
  /// A couple was recruited on place cell i with the gripper at `gripper`: it starts uninhibited at that width and,
  /// with width_specific_couples, inhibited at the others.
  void recruited(std::size_t i, GripperWidthClass gripper) {
    if (!parameters_.gripper_contexts) return;
    const auto taught = static_cast<std::size_t>(gripper);
    for (std::size_t g = 0; g < kGripperWidths; ++g) {
      gripper_weight(i, g) = g != taught && parameters_.width_specific_couples ? 1.0F : 0.0F;
    }
  }
  /// The gripper context of `gripper` lets place cell i compete again: w^G_ig = 0. For a place where no new couple
  /// can be recruited (docs/model.md, capacities).
  void release_gripper(std::size_t i, GripperWidthClass gripper) {
    gripper_weight(i, static_cast<std::size_t>(gripper)) = 0.0F;
  }
  const Layer& inhibition() const { return inhibition_; }
  /// I without the active context's w^I: what the couples would compete with if no specific context were active.
  /// Comparing the two competitions tells whether a specific context decided the winner.
  const Layer& general_inhibition() const { return general_inhibition_; }

  void clear() {
    weights_.fill(0.0F);
    gripper_weights_.fill(0.0F);
    inhibition_.fill(0.0F);
    general_inhibition_.fill(0.0F);
  }

 private:
  /// The NC (and V^PC) term: context j unlearns its inhibitions.
  void forget(std::size_t j) {
    for (std::size_t i = 0; i < kPlaceCells; ++i) weight(i, j) = 0.0F;
  }

  /// Eq. 9's Hebbian term as written, for every context but the active one: Delta w_ij = -W_i w_ij.
  void forget_wrong_elsewhere(const Layer& wrong, int active_context) {
    for (std::size_t i = 0; i < kPlaceCells; ++i) {
      if (wrong[i] <= 0.0F) continue;
      for (std::size_t j = 0; j < kContexts; ++j) {
        if (static_cast<int>(j) != active_context) weight(i, j) -= wrong[i] * weight(i, j);
      }
    }
  }

  InhibitionParameters parameters_;
  std::array<float, kPlaceCells * kContexts> weights_{};
  std::array<float, kPlaceCells * kGripperWidths> gripper_weights_{};
  Layer inhibition_{};
  Layer general_inhibition_{};
};

}  // namespace leash
