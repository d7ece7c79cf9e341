#pragma once
// Place cells: the merge of "what" (landmark prototypes) and "where" (azimuths) of one panorama
// (docs/design.md, place cells; the paper's Sec. I and refs [9], [10]).
//
// A place cell stores the (prototype, azimuth neuron) pairs of the panorama it was recruited on. Its raw
// activity PC^R on a new panorama is the mean, over its stored pairs, of the best product
// recognition(prototype | current view) x tuning(stored azimuth, current azimuth) among the current landmarks:
// 1 at the learned spot, falling off smoothly as the robot moves and the azimuths drift.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "firmware/common/bounded_vector.hpp"
#include "firmware/common/capacity.hpp"
#include "firmware/model/azimuth_code.hpp"
#include "firmware/model/landmark_memory.hpp"
#include "firmware/vision/landmark.hpp"

namespace leash {

struct PlaceCellParameters {
  /// Width of the azimuth tuning on the 72-neuron ring (docs/design.md: ~1.5 neurons = 7.5 degrees).
  float azimuth_sigma_neurons = 1.5F;
  /// A panorama with fewer landmarks than this cannot define a place.
  std::size_t min_landmarks_per_place = 3;
};

template <class Capacity>
using Panorama = BoundedVector<Landmark, Capacity::landmarks_per_panorama>;

enum class PlaceRecruitment : std::uint8_t {
  recruited,
  place_cells_full,     ///< capacity reached: no new place cell, the network is unchanged
  too_few_landmarks,    ///< the panorama (or what of it fits the prototype memory) is too poor to define a place
};

template <class Capacity>
class PlaceCells {
 public:
  static constexpr std::size_t kCapacity = Capacity::place_cells;
  static constexpr std::size_t kLandmarksPerPlace = Capacity::landmarks_per_place;

  struct StoredLandmark {
    std::uint16_t prototype = 0;
    std::uint8_t azimuth_neuron = 0;
    friend bool operator==(const StoredLandmark&, const StoredLandmark&) = default;
  };
  using Cell = BoundedVector<StoredLandmark, kLandmarksPerPlace>;
  using Activities = std::array<float, kCapacity>;

  explicit PlaceCells(const PlaceCellParameters& parameters = {})
      : parameters_(parameters), tuning_(parameters.azimuth_sigma_neurons) {}

  std::size_t size() const { return cells_.size(); }
  bool full() const { return cells_.full(); }
  const Cell& cell(std::size_t index) const { return cells_[index]; }

  /// Recruits a place cell on the N_L most salient landmarks of `panorama` (which lists the strongest first),
  /// learning a prototype for each. Landmarks that find no room in a full prototype memory are left out of the
  /// cell. On success `index` is the new cell.
  PlaceRecruitment recruit(const Panorama<Capacity>& panorama, LandmarkMemory<Capacity>& landmarks, int& index) {
    index = kNone;
    if (cells_.full()) return PlaceRecruitment::place_cells_full;
    Cell cell;
    for (const Landmark& landmark : panorama) {
      if (cell.full()) break;
      const int prototype = landmarks.learn(landmark.view);
      if (prototype == kNone) continue;
      cell.push_back({static_cast<std::uint16_t>(prototype), azimuth_neuron(landmark.azimuth_rad)});
    }
    if (cell.size() < parameters_.min_landmarks_per_place) return PlaceRecruitment::too_few_landmarks;
    cells_.push_back(cell);
    index = static_cast<int>(cells_.size() - 1);
    return PlaceRecruitment::recruited;
  }

  /// Recruits a place cell that stores the very (prototype, azimuth) pairs of cell `source` (< size()): a second
  /// couple on a place already known. Its activity equals the source's on every panorama, bit for bit, so the source
  /// stays the raw winner (ties go to the lowest index); in the competition the copy wins where the source is
  /// inhibited, or in its home context (couples.hpp).
  PlaceRecruitment recruit_copy(std::size_t source, int& index) {
    index = kNone;
    if (cells_.full()) return PlaceRecruitment::place_cells_full;
    const Cell copy = cells_[source];
    cells_.push_back(copy);
    index = static_cast<int>(cells_.size() - 1);
    return PlaceRecruitment::recruited;
  }

  /// Cells a and b (< size()) store the same pairs: one is a copy of the other, or both of a third.
  bool same_place(std::size_t a, std::size_t b) const {
    return std::equal(cells_[a].begin(), cells_[a].end(), cells_[b].begin(), cells_[b].end());
  }

  /// PC^R for every cell on `panorama`; cells beyond size() get 0.
  void compute(const Panorama<Capacity>& panorama, const LandmarkMemory<Capacity>& landmarks, Activities& raw) {
    recognise(panorama, landmarks);
    raw.fill(0.0F);
    for (std::size_t i = 0; i < cells_.size(); ++i) raw[i] = activity(cells_[i], panorama);
  }

  /// PC^R of one cell, reusing the recognition of the last compute() (used right after a recruitment).
  float activity_of(std::size_t index, const Panorama<Capacity>& panorama, const LandmarkMemory<Capacity>& landmarks) {
    recognise(panorama, landmarks);
    return activity(cells_[index], panorama);
  }

  void clear() { cells_.clear(); }
  /// For the memory codec.
  void restore(std::size_t count) { cells_.resize(count); }
  Cell& mutable_cell(std::size_t index) { return cells_[index]; }

 private:
  void recognise(const Panorama<Capacity>& panorama, const LandmarkMemory<Capacity>& landmarks) {
    for (std::size_t m = 0; m < panorama.size(); ++m) {
      current_neurons_[m] = azimuth_neuron(panorama[m].azimuth_rad);
      view_ring_sums_[m] = ring_sums(panorama[m].view);
    }
    // sum|x - w| >= sum over rings of |sum of x's ring - sum of w's ring| (the triangle inequality, ring by ring),
    // so a pair whose ring sums already differ by more than (1 - floor) x 256 cannot pass the recognition floor:
    // its recognition is 0 without the 256-value comparison. The margin covers the rounding of both sums (under
    // 1e-3 for 256 values in [0, 1]), so the recognitions are the same bit for bit as comparing every pair.
    const float floor = landmarks.parameters().recognition_floor;
    const float silent_above = (1.0F - floor) * static_cast<float>(LocalView::kSize) + kRoundingMargin;
    // Prototype by prototype: each (1 KB) stays in the first-level cache while the panorama's views are compared.
    for (std::size_t p = 0; p < landmarks.size(); ++p) {
      const LocalView& prototype = landmarks.prototype(p);
      const RingSums prototype_sums = ring_sums(prototype);
      for (std::size_t m = 0; m < panorama.size(); ++m) {
        float lower_bound = 0.0F;
        for (std::size_t r = 0; r < prototype_sums.size(); ++r) {
          lower_bound += std::fabs(view_ring_sums_[m][r] - prototype_sums[r]);
        }
        recognition_[p][m] = lower_bound > silent_above
                                 ? 0.0F
                                 : landmarks.recognition(local_view_similarity(panorama[m].view, prototype));
      }
    }
  }

  using RingSums = std::array<float, LocalView::kRings>;
  static constexpr float kRoundingMargin = 0.01F;

  static RingSums ring_sums(const LocalView& view) {
    RingSums sums{};
    for (std::size_t r = 0; r < sums.size(); ++r) {
      for (std::size_t k = 0; k < LocalView::kSectors; ++k) sums[r] += view.values[r * LocalView::kSectors + k];
    }
    return sums;
  }

  float activity(const Cell& cell, const Panorama<Capacity>& panorama) const {
    if (cell.empty()) return 0.0F;
    float sum = 0.0F;
    for (const StoredLandmark& stored : cell) {
      float best = 0.0F;
      for (std::size_t m = 0; m < panorama.size(); ++m) {
        const float response =
            recognition_[stored.prototype][m] * tuning_.response(stored.azimuth_neuron, current_neurons_[m]);
        if (response > best) best = response;
      }
      sum += best;
    }
    return sum / static_cast<float>(cell.size());
  }

  PlaceCellParameters parameters_;
  AzimuthTuning tuning_;
  BoundedVector<Cell, kCapacity> cells_;
  /// recognition_[p][m]: soft recognition of prototype p by the current panorama's landmark m.
  std::array<std::array<float, Capacity::landmarks_per_panorama>, Capacity::landmark_prototypes> recognition_{};
  std::array<std::uint8_t, Capacity::landmarks_per_panorama> current_neurons_{};
  std::array<RingSums, Capacity::landmarks_per_panorama> view_ring_sums_{};  ///< of the current panorama's views
};

}  // namespace leash
