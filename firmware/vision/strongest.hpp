#pragma once
// Keeping the k most salient items of a stream in fixed storage: shared by the per-image point selection and the
// per-panorama landmark selection, so both rank and break ties the same way.

#include <cstddef>

#include "firmware/common/bounded_vector.hpp"

namespace leash {

/// Inserts `candidate` into `kept`, which holds at most min(limit, N) items sorted by `saliency`, strongest first.
/// When full, the candidate replaces the weakest item only if it is strictly stronger; among equals the earlier
/// arrival ranks first. Returns whether the candidate was kept. O(size) per call, no allocation.
template <typename T, std::size_t N>
bool insert_keeping_strongest(BoundedVector<T, N>& kept, const T& candidate, std::size_t limit) {
  const std::size_t capacity = limit < N ? limit : N;
  if (capacity == 0) return false;
  const bool full = kept.size() >= capacity;
  if (full && !(candidate.saliency > kept[capacity - 1].saliency)) return false;
  if (!full) kept.resize(kept.size() + 1);
  std::size_t slot = kept.size() - 1;
  while (slot > 0 && candidate.saliency > kept[slot - 1].saliency) {
    kept[slot] = kept[slot - 1];
    --slot;
  }
  kept[slot] = candidate;
  return true;
}

}  // namespace leash
