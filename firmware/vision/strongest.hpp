#pragma once
// Keeping the k most salient items of a stream in fixed storage: shared by the per-image point selection and the
// per-panorama landmark selection, so both rank and break ties the same way.

#include <cstddef>

#include "firmware/common/bounded_vector.hpp"

namespace leash {

/// What insert_keeping_strongest returns for a candidate it did not keep.
inline constexpr std::size_t kNotKept = static_cast<std::size_t>(-1);

/// Inserts `candidate` into `kept`, which holds at most min(limit, N) items sorted by `saliency`, strongest first.
/// When full, the candidate replaces the weakest item only if it is strictly stronger; among equals the earlier
/// arrival ranks first. Returns the rank the candidate was put at (the items from there on moved down one, and
/// when `kept` was full its weakest fell off), or kNotKept. O(size) per call, no allocation.
template <typename T, std::size_t N>
std::size_t insert_keeping_strongest(BoundedVector<T, N>& kept, const T& candidate, std::size_t limit) {
  const std::size_t capacity = limit < N ? limit : N;
  if (capacity == 0) return kNotKept;
  const bool full = kept.size() >= capacity;
  if (full && !(candidate.saliency > kept[capacity - 1].saliency)) return kNotKept;
  const std::size_t size = full ? capacity : kept.size() + 1;  // <= capacity <= N
  kept.resize(size);
  std::size_t rank = size - 1;
  while (rank > 0 && candidate.saliency > kept[rank - 1].saliency) {
    kept[rank] = kept[rank - 1];
    --rank;
  }
  kept[rank] = candidate;
  return rank;
}

}  // namespace leash
