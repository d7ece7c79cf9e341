#pragma once
// The wrong PC/action layer W, its short-term memory M^W and the new-correction signal NC
// (the paper, Sec. II-C, Eq. 7-8).
//
// While the teacher interacts (NI = 0), a couple detected wrong (D^W) enters W and M^W. W_i = H0(M_i + D_i), so a
// remembered couple stays in W for the whole interaction; once the interaction ends (NI = 1) W is silent and M^W
// forgets at gamma per step, so a teacher who corrects, lets go and corrects again within that time is seen as one
// correction phase (the paper: "the short term memory ensures the consistency of a split interaction").
// A change of active context (C^C = 1) empties the memory. NC = 1 on the first step a phase is detected: the
// memory held nothing, and now holds something.

#include <array>
#include <cstddef>

#include "firmware/common/capacity.hpp"
#include "firmware/common/neural.hpp"

namespace leash {

struct WrongActionMemoryParameters {
  /// The memory of a wrong couple decays from 1 to 0 over this time once the interaction ends:
  /// gamma = dt / forget_time (Eq. 8). The paper: "reset within a few seconds".
  float forget_time_s = 3.0F;
  /// Eq. 8's whole sum is kept in [0, 1]: a memory activity below zero means nothing and would delay the next
  /// phase. Off, as written: [x]+ bounds only M^W(t - dt) - gamma, so M^W ranges over [-1, 2].
  bool clamp_sum = true;
};

struct WrongActionMemoryUpdate {
  bool any_wrong = false;      ///< some W_i is active this step (sets lambda^C, Eq. 5)
  bool new_correction = false; ///< NC
  bool memory_active = false;  ///< some M_i > 0 after this step
};

template <class Capacity>
class WrongActionMemory {
 public:
  static constexpr std::size_t kCapacity = Capacity::place_cells;
  using Layer = std::array<float, kCapacity>;

  explicit WrongActionMemory(const WrongActionMemoryParameters& parameters = {}) : parameters_(parameters) {}

  /// Eq. 7: W from D^W (one winner, or kNone) and NI. Reads M^W(t - dt); call before contexts are updated.
  WrongActionMemoryUpdate compute_wrong(int wrong_winner, bool no_interaction) {
    WrongActionMemoryUpdate result;
    const float ni = no_interaction ? 1.0F : 0.0F;
    for (std::size_t i = 0; i < kCapacity; ++i) {
      const float detected = static_cast<int>(i) == wrong_winner ? 1.0F : 0.0F;
      wrong_[i] = heaviside0(memory_[i] + detected - 2.0F * ni);
      if (wrong_[i] > 0.0F) result.any_wrong = true;
    }
    return result;
  }

  /// Eq. 8: M^W(t) = [M^W(t - dt) - gamma]+ + W - 2 C^C, clamped into [0, 1] with clamp_sum, and NC. Call after
  /// the active context is known.
  WrongActionMemoryUpdate update_memory(bool context_changed, float dt_s, WrongActionMemoryUpdate result) {
    const float gamma = parameters_.forget_time_s > 0.0F ? dt_s / parameters_.forget_time_s : 1.0F;
    const float reset = context_changed ? 2.0F : 0.0F;
    const bool was_active = memory_active_;
    memory_active_ = false;
    for (std::size_t i = 0; i < kCapacity; ++i) {
      const float sum = clamp_unit(memory_[i] - gamma) + wrong_[i] - reset;
      memory_[i] = parameters_.clamp_sum ? clamp_unit(sum) : sum;
      if (memory_[i] > 0.0F) memory_active_ = true;
    }
    result.new_correction = !was_active && memory_active_;
    result.memory_active = memory_active_;
    return result;
  }

  const Layer& wrong() const { return wrong_; }
  const Layer& memory() const { return memory_; }
  void clear() {
    wrong_.fill(0.0F);
    memory_.fill(0.0F);
    memory_active_ = false;
  }

 private:
  WrongActionMemoryParameters parameters_;
  Layer wrong_{};
  Layer memory_{};
  bool memory_active_ = false;
};

}  // namespace leash
