#pragma once
// The landmarks of a whole pan sweep: the paper's "N_L strongest per panorama". The images of a sweep arrive one
// at a time; the builder keeps the kMaxLandmarks most salient of all of them.
//
// Each kept landmark also holds a slot, a place in [0, kMaxLandmarks) that stays with it while its rank moves as
// stronger landmarks arrive. Work done on a landmark when it arrives (the place cells' recognition of it) is stored
// by slot, so it stays valid until the panorama is complete and the landmark is found again at its final rank.

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/common/bounded_vector.hpp"
#include "firmware/common/capacity.hpp"
#include "firmware/vision/landmark.hpp"
#include "firmware/vision/strongest.hpp"

namespace leash {

template <std::size_t kMaxLandmarks>
class PanoramaBuilder {
 public:
  using Landmarks = BoundedVector<Landmark, kMaxLandmarks>;
  /// slots[rank]: the slot of the landmark at that rank.
  using Slots = std::array<std::uint16_t, kMaxLandmarks>;
  static_assert(kMaxLandmarks <= 0xFFFF, "slots are 16-bit");

  /// Starts a new sweep: forgets the landmarks of the previous one.
  void begin() { landmarks_.clear(); }

  /// Offers one landmark. While fewer than kMaxLandmarks are held it is kept in a new slot; after that it replaces
  /// the weakest, and takes its slot, only if strictly more salient. Returns the landmark's slot, or kNone when it
  /// was not kept.
  int add(const Landmark& landmark) {
    const bool full = landmarks_.size() >= kMaxLandmarks;
    const std::uint16_t slot =
        full ? slots_[kMaxLandmarks - 1] : static_cast<std::uint16_t>(landmarks_.size());
    const std::size_t rank = insert_keeping_strongest(landmarks_, landmark, kMaxLandmarks);
    if (rank == kNotKept) return kNone;
    // The slots move down with their landmarks, as insert_keeping_strongest moved them.
    for (std::size_t i = landmarks_.size() - 1; i > rank; --i) slots_[i] = slots_[i - 1];
    slots_[rank] = slot;
    return slot;
  }

  /// The panorama so far, strongest first.
  const Landmarks& landmarks() const { return landmarks_; }
  /// The slot of each rank of landmarks(); entries past landmarks().size() mean nothing.
  const Slots& slots() const { return slots_; }

 private:
  Landmarks landmarks_;
  Slots slots_{};
};

}  // namespace leash
