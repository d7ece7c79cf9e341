#pragma once
// The landmarks of a whole pan sweep: the paper's "N_L strongest per panorama". The images of a sweep arrive one
// at a time; the builder keeps the kMaxLandmarks most salient of all of them.

#include <cstddef>

#include "firmware/common/bounded_vector.hpp"
#include "firmware/vision/landmark.hpp"
#include "firmware/vision/strongest.hpp"

namespace leash {

template <std::size_t kMaxLandmarks>
class PanoramaBuilder {
 public:
  using Landmarks = BoundedVector<Landmark, kMaxLandmarks>;

  /// Starts a new sweep: forgets the landmarks of the previous one.
  void begin() { landmarks_.clear(); }

  /// Offers one landmark. While fewer than kMaxLandmarks are held it is kept; after that it replaces the weakest
  /// only if strictly more salient. Returns whether it was kept.
  bool add(const Landmark& landmark) { return insert_keeping_strongest(landmarks_, landmark, kMaxLandmarks); }

  /// The panorama so far, strongest first.
  const Landmarks& landmarks() const { return landmarks_; }

 private:
  Landmarks landmarks_;
};

}  // namespace leash
