#pragma once
// Multimodal contexts C and the active context C^a (the paper, Sec. II-B, Eq. 4-6).
//
// The input X = [PC^R; US; GS] is built from binary codes (the paper's discussion: "we also used binary values to
// build the sensory inputs of the contexts"): the raw place-cell winner as a one-hot code, two obstacle neurons
// (frontal obstacle present / absent) and three gripper neurons (one per opening width). X is L2-normalised
// (Eq. 4), so a context's activity, the dot product of its weights with X, is 1 for the very pattern it encoded
// and 2/3 when one of the three codes differs. Recruitment follows ART (Eq. 5): with lambda^C = 0.99 while the
// wrong-action layer W is active and 0 otherwise, a context is recruited only during a detected wrong action and
// only when no context already encodes the situation. Contexts are matched against X with the place code widened
// over the place cells nearly as active as the raw winner (place_tolerance), so a context follows its place across
// the flips of the raw winner at a border; a new context still learns the one-hot winner alone.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "firmware/common/capacity.hpp"
#include "firmware/common/neural.hpp"

namespace leash {

struct ContextParameters {
  /// lambda^C while a neuron of W is active (Eq. 5); 0 otherwise, so nothing is recruited without a wrong action.
  float recruitment_vigilance = 0.99F;
  /// t_C (Eq. 6): the winning context is active only above this. Above 2/3, only an exact match of the three
  /// codes activates a context.
  float activation_threshold = 0.9F;
  /// A context recruited on place cell c also recognises the places whose PC^R is within this of the raw
  /// winner's: near the border of two place cells the winner flips with small moves, and a context bound to one
  /// of them would miss the robot half the time. 0: the raw winner alone (the paper's one-hot place code).
  float place_tolerance = 0.05F;
};

/// The three gripper neurons of GS: one per opening width.
enum class GripperWidthClass : std::uint8_t { open = 0, small_object = 1, big_object = 2 };

struct ContextUpdate {
  int best = kNone;            ///< j^M = argmax_j C_j, before any recruitment this step
  float best_activity = 0.0F;  ///< C_{j^M}
  int recognised = kNone;      ///< the context Eq. 6 activates before any recruitment: the known situation
  int active = kNone;          ///< the one active neuron of C^a (Eq. 6), after recruitment
  bool recruited = false;      ///< a context was recruited this step (it is then `active`)
  bool exhausted = false;      ///< recruitment was needed but every context is in use
};

template <class Capacity>
class ContextLayer {
 public:
  static constexpr std::size_t kCapacity = Capacity::contexts;
  static constexpr std::size_t kInputs = context_input_size<Capacity>;
  static constexpr std::size_t kObstacleOffset = Capacity::place_cells;
  static constexpr std::size_t kGripperOffset = Capacity::place_cells + kObstacleNeurons;
  using Input = std::array<float, kInputs>;

  explicit ContextLayer(const ContextParameters& parameters = {}) : parameters_(parameters) {}

  /// Eq. 4: X^N = X / ||X|| with X = [one-hot raw PC winner (none: all zero); US; GS].
  static void encode(int raw_winner, bool obstacle_ahead, GripperWidthClass gripper, Input& normalized) {
    normalized.fill(0.0F);
    float active_codes = 2.0F;
    if (raw_winner != kNone) {
      normalized[static_cast<std::size_t>(raw_winner)] = 1.0F;
      active_codes = 3.0F;
    }
    normalized[kObstacleOffset + (obstacle_ahead ? 0U : 1U)] = 1.0F;
    normalized[kGripperOffset + static_cast<std::size_t>(gripper)] = 1.0F;
    const float inverse_norm = 1.0F / std::sqrt(active_codes);
    for (float& x : normalized) x *= inverse_norm;
  }

  /// The pattern contexts are matched against: `normalized` (from encode) with every place cell whose activity
  /// is within place_tolerance of the raw winner's coded like the winner. A context recruited on one of them then
  /// matches the place code as it matches the winner.
  void widen_places(const float* place_activities, std::size_t place_count, int raw_winner, Input& normalized) const {
    if (raw_winner == kNone || parameters_.place_tolerance <= 0.0F) return;
    const float winner_code = normalized[static_cast<std::size_t>(raw_winner)];
    const float floor = place_activities[raw_winner] - parameters_.place_tolerance;
    for (std::size_t i = 0; i < place_count; ++i) {
      if (place_activities[i] >= floor) normalized[i] = winner_code;
    }
  }

  /// Eq. 5-6 for one step. `wrong_active` is "a neuron of W is active", which sets lambda^C. A recruited context
  /// learns `normalized`; contexts are matched against `matched` (normalized widened over near places).
  ContextUpdate update(const Input& normalized, const Input& matched, bool wrong_active) {
    ContextUpdate result;
    compute_activities(matched);
    for (std::size_t j = 0; j < count_; ++j) {
      if (result.best == kNone || activity_[j] > result.best_activity) {
        result.best = static_cast<int>(j);
        result.best_activity = activity_[j];
      }
    }
    if (result.best != kNone && above_threshold(result.best_activity)) result.recognised = result.best;
    int winner = result.best;
    float winner_activity = result.best_activity;
    const float vigilance = wrong_active ? parameters_.recruitment_vigilance : 0.0F;
    if (vigilance > result.best_activity) {
      if (count_ == kCapacity) {
        result.exhausted = true;
      } else {
        // Delta w_rk = X^N_k - w_rk on a fresh (zero) context: it copies the input, so its activity is 1.
        const std::size_t r = count_++;
        for (std::size_t k = 0; k < kInputs; ++k) weight(k, r) = normalized[k];
        activity_[r] = 1.0F;
        winner = static_cast<int>(r);
        winner_activity = 1.0F;
        result.recruited = true;
      }
    }
    if (winner != kNone && above_threshold(winner_activity)) result.active = winner;
    return result;
  }

  std::size_t size() const { return count_; }
  bool full() const { return count_ == kCapacity; }
  /// What context j encodes: its obstacle neuron (US: an obstacle ahead) and its gripper neuron (GS).
  bool encodes_obstacle(std::size_t j) const { return weight(kObstacleOffset, j) > 0.0F; }
  GripperWidthClass encoded_gripper(std::size_t j) const {
    for (std::size_t g = 0; g < kGripperNeurons; ++g) {
      if (weight(kGripperOffset + g, j) > 0.0F) return static_cast<GripperWidthClass>(g);
    }
    return GripperWidthClass::open;
  }
  float activity(std::size_t j) const { return activity_[j]; }
  /// w^C_{jk}: weight from input k to context j.
  float weight(std::size_t k, std::size_t j) const { return weights_[k * kCapacity + j]; }
  float& weight(std::size_t k, std::size_t j) { return weights_[k * kCapacity + j]; }

  void clear() {
    count_ = 0;
    weights_.fill(0.0F);
  }
  /// For the memory codec (count must not exceed kCapacity; weights are then set one by one).
  void restore(std::size_t count) { count_ = count; }

 private:
  /// Eq. 6: C^a_{j^M} = H0(C_{j^M} - t_C).
  bool above_threshold(float activity) const {
    return heaviside0(activity - parameters_.activation_threshold) > 0.0F;
  }

  /// C_j = sum_k w_jk X^N_k. The weights are stored input-major so that each non-zero input adds one contiguous
  /// column: X is a handful of one-hot codes, so this costs O(contexts), not O(contexts x inputs).
  void compute_activities(const Input& normalized) {
    using Column = Eigen::Map<Eigen::Array<float, Eigen::Dynamic, 1>>;
    using ConstColumn = Eigen::Map<const Eigen::Array<float, Eigen::Dynamic, 1>>;
    const auto count = static_cast<Eigen::Index>(count_);
    Column activity(activity_.data(), count);
    activity.setZero();
    for (std::size_t k = 0; k < kInputs; ++k) {
      if (normalized[k] == 0.0F) continue;
      activity += normalized[k] * ConstColumn(&weights_[k * kCapacity], count);
    }
  }

  ContextParameters parameters_;
  std::size_t count_ = 0;
  std::array<float, kInputs * kCapacity> weights_{};
  std::array<float, kCapacity> activity_{};
};

}  // namespace leash
