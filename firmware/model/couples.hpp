#pragma once
// Place-cell/orientation couples and their competition (the paper, Fig. 2).
// Each place cell carries an absolute orientation in the compass frame. The inhibition layer I removes cells
// from the competition (PC^I = PC^R with inhibited cells silenced); the winner i_M = argmax_i PC^I_i gives the
// desired orientation theta_d.
//
// A couple recruited during a teacher's interaction does not know its orientation yet: it follows the robot's
// heading until the interaction phase ends, and keeps the heading the robot holds then (DESIGN.md, teacher).

#include <array>
#include <cstddef>

#include "firmware/common/capacity.hpp"
#include "firmware/common/neural.hpp"

namespace leash {

struct Competition {
  int winner = kNone;                ///< i_M, or kNone when no cell is active after inhibition
  float winner_activity = 0.0F;      ///< PC^I_{i_M}
  float desired_orientation_rad = 0.0F;  ///< theta_d, meaningful only with a winner
};

template <class Capacity>
class Couples {
 public:
  static constexpr std::size_t kCapacity = Capacity::place_cells;
  using Layer = std::array<float, kCapacity>;

  float orientation_rad(std::size_t cell) const { return orientation_rad_[cell]; }
  bool pending(std::size_t cell) const { return pending_[cell]; }

  /// A newly recruited cell, whose orientation is learned when the current interaction ends.
  void add_pending(std::size_t cell, float heading_rad) {
    orientation_rad_[cell] = heading_rad;
    pending_[cell] = true;
  }
  /// While the teacher interacts, pending couples follow the heading; when the phase ends they keep it.
  void follow_heading(float heading_rad, bool interaction_ended) {
    for (std::size_t i = 0; i < kCapacity; ++i) {
      if (!pending_[i]) continue;
      orientation_rad_[i] = heading_rad;
      if (interaction_ended) pending_[i] = false;
    }
  }

  /// PC^I_i = PC^R_i (1 - I_i), then i_M = argmax PC^I over the first `cell_count` cells (lowest index on ties).
  Competition compete(const Layer& raw, const Layer& inhibition, std::size_t cell_count, Layer& biased) const {
    Competition result;
    biased.fill(0.0F);
    for (std::size_t i = 0; i < cell_count; ++i) {
      biased[i] = raw[i] * (1.0F - clamp_unit(inhibition[i]));
      if (biased[i] > result.winner_activity) {
        result.winner = static_cast<int>(i);
        result.winner_activity = biased[i];
      }
    }
    if (result.winner != kNone) result.desired_orientation_rad = orientation_rad_[static_cast<std::size_t>(result.winner)];
    return result;
  }

  /// For the memory codec: a restored couple is never pending.
  void restore(std::size_t cell, float orientation_rad) {
    orientation_rad_[cell] = orientation_rad;
    pending_[cell] = false;
  }
  void clear() {
    orientation_rad_.fill(0.0F);
    pending_.fill(false);
  }

 private:
  std::array<float, kCapacity> orientation_rad_{};
  std::array<bool, kCapacity> pending_{};
};

}  // namespace leash
