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
      for (std::size_t p = 0; p < landmarks.size(); ++p) {
        recognition_[m][p] = landmarks.recognition(local_view_similarity(panorama[m].view, landmarks.prototype(p)));
      }
    }
  }

  float activity(const Cell& cell, const Panorama<Capacity>& panorama) const {
    if (cell.empty()) return 0.0F;
    float sum = 0.0F;
    for (const StoredLandmark& stored : cell) {
      float best = 0.0F;
      for (std::size_t m = 0; m < panorama.size(); ++m) {
        const float response =
            recognition_[m][stored.prototype] * tuning_.response(stored.azimuth_neuron, current_neurons_[m]);
        if (response > best) best = response;
      }
      sum += best;
    }
    return sum / static_cast<float>(cell.size());
  }

  PlaceCellParameters parameters_;
  AzimuthTuning tuning_;
  BoundedVector<Cell, kCapacity> cells_;
  /// recognition_[m][p]: soft recognition of prototype p by the current panorama's landmark m.
  std::array<std::array<float, Capacity::landmark_prototypes>, Capacity::landmarks_per_panorama> recognition_{};
  std::array<std::uint8_t, Capacity::landmarks_per_panorama> current_neurons_{};
};

}  // namespace leash
