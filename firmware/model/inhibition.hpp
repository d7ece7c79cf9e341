#pragma once
// The inhibition layer I and the context-to-place-cell weights w^I (the paper, Sec. II-D, Eq. 9).
//
//   I_i = [W_i + sum_j w^I_ij C^a_j]+
//   Delta w^I_ij = W_i (C^a_j I_i - w^I_ij) - (NC + V^PC) C^a_j w^I_ij
//
// The V^PC term is not applied: a couple recruited in a context wins there by its home context (couples.hpp), and
// the inhibitions it would erase let that context's old wrong couples back (docs/model.md, recruitment).
// Two readings where the equation is terse, both argued in docs/model.md:
//  - The reset term is applied first: "when a new correction starts (NC = 1), the previously stored inhibitions
//    are reset", then the wrong couples of this phase are associated with the active context. Summing both terms
//    in one step would instead flip a stored 1 back to 0 for a couple that is wrong again.
//  - The Hebbian term is gated by the active context (C^a_j W_i (I_i - w^I_ij)). Read literally, W_i (-w^I_ij) for
//    every inactive context j would erase the inhibition of couple i everywhere else each time it is wrong here,
//    and a couple that is wrong in two situations (two gripper states, say) could never be inhibited in both.

#include <array>
#include <cstddef>

#include "firmware/common/capacity.hpp"
#include "firmware/common/neural.hpp"

namespace leash {

template <class Capacity>
class InhibitionLayer {
 public:
  static constexpr std::size_t kPlaceCells = Capacity::place_cells;
  static constexpr std::size_t kContexts = Capacity::contexts;
  using Layer = std::array<float, kPlaceCells>;

  /// One step of Eq. 9. `active_context` is the one neuron of C^a, or kNone. Returns I.
  const Layer& update(const Layer& wrong, int active_context, bool new_correction) {
    if (active_context == kNone) {
      for (std::size_t i = 0; i < kPlaceCells; ++i) inhibition_[i] = clamp_unit(wrong[i]);
      return inhibition_;
    }
    const auto j = static_cast<std::size_t>(active_context);
    if (new_correction) forget(j);
    for (std::size_t i = 0; i < kPlaceCells; ++i) {
      inhibition_[i] = clamp_unit(wrong[i] + weight(i, j));
      weight(i, j) += wrong[i] * (inhibition_[i] - weight(i, j));
    }
    return inhibition_;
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
  const Layer& inhibition() const { return inhibition_; }

  void clear() {
    weights_.fill(0.0F);
    inhibition_.fill(0.0F);
  }

 private:
  /// The NC term: context j unlearns its inhibitions.
  void forget(std::size_t j) {
    for (std::size_t i = 0; i < kPlaceCells; ++i) weight(i, j) = 0.0F;
  }

  std::array<float, kPlaceCells * kContexts> weights_{};
  Layer inhibition_{};
};

}  // namespace leash
