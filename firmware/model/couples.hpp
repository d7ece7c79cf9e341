#pragma once
// Place-cell/orientation couples and their competition (the paper, Fig. 2).
// Each place cell carries an absolute orientation in the compass frame. The inhibition layer I removes cells
// from the competition (PC^I = PC^R with inhibited cells silenced); the winner i_M = argmax_i PC^I_i gives the
// desired orientation theta_d.
//
// A couple recruited during a teacher's interaction does not know its orientation yet: it follows the robot's
// heading until the interaction phase ends, and keeps the heading the robot holds then (docs/design.md, teacher).
//
// Each couple also remembers its home context: the context active when it was recruited (none for a couple
// recruited with no context active). Couples that share a place cell (a copy and its source) tie exactly in PC^I;
// the tie goes to the couple whose home context is the active one, else to the lowest index. In the paper a couple
// recruited because inhibition was not enough is a new place cell, which wins at its own spot by answering best
// there; a copy answers exactly as its source does, and the tie is how it wins in the situation it was taught in,
// without the old couples being inhibited there (docs/model.md, recruitment).

#include <array>
#include <cmath>
#include <cstddef>

#include "firmware/common/angles.hpp"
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

  Couples() { clear(); }

  float orientation_rad(std::size_t cell) const { return orientation_rad_[cell]; }
  bool pending(std::size_t cell) const { return pending_[cell]; }

  /// The context active when the couple was recruited, or kNone.
  int home_context(std::size_t cell) const { return home_context_[cell]; }

  /// A newly recruited cell with the heading `heading_rad`; `home_context` is the context active now (kNone:
  /// none). A couple recruited during an interaction is `pending`: it learns its orientation when the interaction
  /// ends (follow_heading).
  void add(std::size_t cell, float heading_rad, int home_context, bool pending) {
    orientation_rad_[cell] = heading_rad;
    pending_[cell] = pending;
    home_context_[cell] = home_context;
  }
  /// While the teacher interacts, pending couples follow the heading; when the phase ends they keep it.
  void follow_heading(float heading_rad, bool interaction_ended) {
    for (std::size_t i = 0; i < kCapacity; ++i) {
      if (!pending_[i]) continue;
      orientation_rad_[i] = heading_rad;
      if (interaction_ended) pending_[i] = false;
    }
  }

  /// PC^I_i = PC^R_i (1 - I_i), then i_M = argmax PC^I over the first `cell_count` cells. On a tie the couple
  /// whose home context is `active_context` (the context I was computed with) wins, else the lowest index.
  Competition compete(const Layer& raw, const Layer& inhibition, std::size_t cell_count, int active_context,
                      Layer& biased) const {
    Competition result;
    biased.fill(0.0F);
    for (std::size_t i = 0; i < cell_count; ++i) {
      biased[i] = raw[i] * (1.0F - clamp_unit(inhibition[i]));
      const bool wins_tie = biased[i] == result.winner_activity && result.winner != kNone &&
                            active_context != kNone && home_context_[i] == active_context &&
                            home_context_[static_cast<std::size_t>(result.winner)] != active_context;
      if (biased[i] > result.winner_activity || wins_tie) {
        result.winner = static_cast<int>(i);
        result.winner_activity = biased[i];
      }
    }
    if (result.winner != kNone) result.desired_orientation_rad = orientation_rad_[static_cast<std::size_t>(result.winner)];
    return result;
  }

  /// The orientation the robot steers toward. margin 0: the winner's, theta_d (Sec. II). Above 0: the circular mean
  /// of the orientations of the couples whose PC^I is within `margin` of the winner's and whose orientation is within
  /// `window_rad` of the winner's, each weighted by how far above PC^I_{i_M} - margin it is, so the winner weighs most
  /// and a couple at the margin nothing. Place fields are broad and the winner among neighbouring place cells follows
  /// the robot late and flips with the view's noise; the mean hands the robot from one couple to the next gradually
  /// (docs/experiment-log.md, 2026-12-24). The window makes it a readout that merges near orientations and selects
  /// among far ones: a couple pointing another way (another leg of the task, the alternative a context spared) is
  /// not averaged in. Inhibited couples are out of it as they are out of the competition. Where the couples in the
  /// mean nearly cancel (their mean vector under a tenth of their total weight), the winner's.
  float steering_orientation(const Layer& biased, std::size_t cell_count, const Competition& competition,
                             float margin, float window_rad) const {
    if (competition.winner == kNone || margin <= 0.0F) return competition.desired_orientation_rad;
    const float floor = competition.winner_activity - margin;
    float x = 0.0F;
    float y = 0.0F;
    float total = 0.0F;
    for (std::size_t i = 0; i < cell_count; ++i) {
      if (biased[i] <= floor) continue;
      if (std::fabs(wrap_to_pi(orientation_rad_[i] - competition.desired_orientation_rad)) > window_rad) continue;
      const float weight = biased[i] - floor;
      x += weight * std::cos(orientation_rad_[i]);
      y += weight * std::sin(orientation_rad_[i]);
      total += weight;
    }
    if (std::hypot(x, y) < 0.1F * total) return competition.desired_orientation_rad;
    return std::atan2(y, x);
  }

  /// For the memory codec: a restored couple is never pending.
  void restore(std::size_t cell, float orientation_rad, int home_context) {
    orientation_rad_[cell] = orientation_rad;
    pending_[cell] = false;
    home_context_[cell] = home_context;
  }
  void clear() {
    orientation_rad_.fill(0.0F);
    pending_.fill(false);
    home_context_.fill(kNone);
  }

 private:
  std::array<float, kCapacity> orientation_rad_{};
  std::array<bool, kCapacity> pending_{};
  std::array<int, kCapacity> home_context_{};
};

}  // namespace leash
