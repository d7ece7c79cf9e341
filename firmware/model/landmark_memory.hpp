#pragma once
// Landmark prototypes: the "what" of a place (docs/design.md, place cells; the paper's refs [9], [10]).
// A prototype is a local view learned one-shot: when no stored prototype matches a view above the recruitment
// vigilance, the view itself becomes a new prototype. Recognition is soft: every prototype whose similarity
// passes a floor responds in proportion to how far above the floor it is, so near-identical views of one
// landmark seen from nearby spots still respond, and unrelated views stay silent.

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/common/bounded_vector.hpp"
#include "firmware/common/capacity.hpp"
#include "firmware/common/neural.hpp"
#include "firmware/vision/local_view.hpp"

namespace leash {

struct LandmarkMemoryParameters {
  /// A view whose best similarity (1 - mean|x - w|) is below this recruits a new prototype.
  float recruitment_vigilance = 0.90F;
  /// Similarities at or below this give zero recognition; 1 gives full recognition (the soft competition).
  float recognition_floor = 0.80F;
};

template <class Capacity>
class LandmarkMemory {
 public:
  static constexpr std::size_t kCapacity = Capacity::landmark_prototypes;

  struct Match {
    int prototype = kNone;
    float similarity = 0.0F;
  };

  explicit LandmarkMemory(const LandmarkMemoryParameters& parameters = {}) : parameters_(parameters) {}

  const LandmarkMemoryParameters& parameters() const { return parameters_; }
  std::size_t size() const { return prototypes_.size(); }
  bool full() const { return prototypes_.full(); }
  const LocalView& prototype(std::size_t index) const { return prototypes_[index]; }

  Match best_match(const LocalView& view) const {
    Match best;
    for (std::size_t p = 0; p < prototypes_.size(); ++p) {
      const float similarity = local_view_similarity(view, prototypes_[p]);
      if (best.prototype == kNone || similarity > best.similarity) best = {static_cast<int>(p), similarity};
    }
    return best;
  }

  /// The prototype that stands for `view`: the best match when it passes the recruitment vigilance, else a new
  /// prototype copied from the view. kNone when a new prototype is needed and the memory is full.
  int learn(const LocalView& view) { return learn_from(view, best_match(view)); }

  /// The same, when the prototypes below `first_unscreened` that recognise `view` at all (similarity above the
  /// recognition floor) are known: `recognising`, `count` of them in increasing order. Only those and the
  /// prototypes from `first_unscreened` on can pass the recruitment vigilance, which is above the floor, so the
  /// result is learn()'s without comparing the view with every prototype.
  int learn_screened(const LocalView& view, const std::uint16_t* recognising, std::size_t count,
                     std::size_t first_unscreened) {
    if (!screening_exact()) return learn(view);
    Match best;
    const auto consider = [&](std::size_t p) {
      const float similarity = local_view_similarity(view, prototypes_[p]);
      if (best.prototype == kNone || similarity > best.similarity) best = {static_cast<int>(p), similarity};
    };
    for (std::size_t c = 0; c < count; ++c) consider(recognising[c]);
    for (std::size_t p = first_unscreened; p < prototypes_.size(); ++p) consider(p);
    return learn_from(view, best);
  }

  /// Soft recognition of one prototype from its similarity to the current view, in [0, 1].
  float recognition(float similarity) const {
    return clamp_unit((similarity - parameters_.recognition_floor) / (1.0F - parameters_.recognition_floor));
  }

  void clear() { prototypes_.clear(); }
  /// For the memory codec: replaces the contents wholesale (count must not exceed kCapacity).
  void restore(std::size_t count) { prototypes_.resize(count); }
  LocalView& mutable_prototype(std::size_t index) { return prototypes_[index]; }

 private:
  /// learn_screened() equals learn() only when a view the vigilance accepts is one the floor lets through.
  bool screening_exact() const { return parameters_.recruitment_vigilance > parameters_.recognition_floor; }

  int learn_from(const LocalView& view, const Match& best) {
    if (best.prototype != kNone && best.similarity >= parameters_.recruitment_vigilance) return best.prototype;
    if (!prototypes_.push_back(view)) return kNone;
    return static_cast<int>(prototypes_.size() - 1);
  }

  LandmarkMemoryParameters parameters_;
  BoundedVector<LocalView, kCapacity> prototypes_;
};

}  // namespace leash
