#pragma once
// The contextual vigilance V and the recruitment of new place-cell/orientation couples V^PC
// (the paper, Sec. II-E, Eq. 10).
//
//   V = [sum_j w^V_j C^a_j]+
//   Delta w^V_j = eps_V NC (PC^I_{i_M} - V) C^a_j - V^PC V C^a_j
//   V^PC = H0(V - PC^I_{i_M})
//
// Eq. 10 as written moves V all the way to PC^I_{i_M} at each new correction in a context (eps_V = 1); eps_V makes
// the step a parameter (docs/model.md). Each correction phase in a context moves V toward the winner's activity at
// that moment; when inhibiting wrong couples leaves a winner weaker than V, refining conditions has failed and a
// new couple is recruited, which resets V for that context.

#include <array>
#include <cstddef>

#include "firmware/common/capacity.hpp"
#include "firmware/common/neural.hpp"

namespace leash {

struct ContextualVigilanceParameters {
  /// eps_V: the fraction of the gap to PC^I_{i_M} that V closes at each new correction in a context (the
  /// paper's Eq. 10: 1). 1 recruits a new couple on the first failed inhibition and fills the place-cell memory;
  /// 0.7 taught the scripted two-direction circuit fastest over six seeds (docs/model.md).
  float rate = 0.7F;
};

template <class Capacity>
class ContextualVigilance {
 public:
  static constexpr std::size_t kContexts = Capacity::contexts;

  explicit ContextualVigilance(const ContextualVigilanceParameters& parameters = {}) : parameters_(parameters) {}

  /// V for the active context (0 with none).
  float vigilance(int active_context) const {
    return active_context == kNone ? 0.0F : clamp_unit(weights_[static_cast<std::size_t>(active_context)]);
  }

  /// The NC term of Eq. 10.
  void learn(int active_context, bool new_correction, float winner_activity) {
    if (active_context == kNone || !new_correction) return;
    const float v = vigilance(active_context);
    weights_[static_cast<std::size_t>(active_context)] += parameters_.rate * (winner_activity - v);
  }

  /// V^PC = H0(V - PC^I_{i_M}).
  static bool recruitment_needed(float vigilance, float winner_activity) {
    return heaviside0(vigilance - winner_activity) > 0.0F;
  }

  /// The V^PC term: a couple was recruited in this context.
  void reset_context(std::size_t j) { weights_[j] = 0.0F; }

  float weight(std::size_t j) const { return weights_[j]; }
  float& weight(std::size_t j) { return weights_[j]; }
  void clear() { weights_.fill(0.0F); }

 private:
  ContextualVigilanceParameters parameters_;
  std::array<float, kContexts> weights_{};
};

}  // namespace leash
