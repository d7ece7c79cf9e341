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
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "firmware/common/bounded_vector.hpp"
#include "firmware/common/capacity.hpp"
#include "firmware/model/azimuth_code.hpp"
#include "firmware/model/landmark_memory.hpp"
#include "firmware/vision/landmark.hpp"
#include "firmware/vision/quantised_local_view.hpp"

namespace leash {

struct PlaceCellParameters {
  /// Width of the azimuth tuning on the 72-neuron ring (docs/design.md: ~1.5 neurons = 7.5 degrees).
  float azimuth_sigma_neurons = 1.5F;
  /// A panorama with fewer landmarks than this cannot define a place.
  std::size_t min_landmarks_per_place = 3;
};

template <class Capacity>
using Panorama = BoundedVector<Landmark, Capacity::landmarks_per_panorama>;
/// slots[rank]: where the recognition of a panorama's landmark of that rank is kept (PanoramaBuilder::Slots).
template <class Capacity>
using PanoramaSlots = std::array<std::uint16_t, Capacity::landmarks_per_panorama>;

/// Landmarks to recognise together (PlaceCells::recognise), each with the slot PanoramaBuilder gave it. A slot put
/// twice keeps the later view: the later landmark took the earlier one's place in the panorama. The views are
/// referred to, not copied, so they must outlive the recognition.
template <std::size_t MaxViews>
class SlotViews {
 public:
  void clear() { entries_.clear(); }
  /// False when the batch is full and `slot` is not in it: the view is then left out.
  bool put(std::size_t slot, const LocalView& view) {
    for (Entry& entry : entries_) {
      if (entry.slot == slot) {
        entry.view = &view;
        return true;
      }
    }
    return entries_.push_back({static_cast<std::uint16_t>(slot), &view});
  }
  std::size_t size() const { return entries_.size(); }
  std::size_t slot(std::size_t index) const { return entries_[index].slot; }
  const LocalView& view(std::size_t index) const { return *entries_[index].view; }

 private:
  struct Entry {
    std::uint16_t slot = 0;
    const LocalView* view = nullptr;
  };
  BoundedVector<Entry, MaxViews> entries_;
};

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
    return recruit_with(panorama, index, [&](std::size_t, const LocalView& view) { return landmarks.learn(view); });
  }

  /// The same on the panorama of the last compute(), with the same result: each landmark is compared only with
  /// the prototypes that recognised it there and those learned since (LandmarkMemory::learn_screened), so a
  /// recruitment costs little even when the prototype memory is full.
  PlaceRecruitment recruit_on_computed(const Panorama<Capacity>& panorama, LandmarkMemory<Capacity>& landmarks,
                                       int& index) {
    index_recognising();
    return recruit_with(panorama, index, [&](std::size_t rank, const LocalView& view) {
      const std::size_t slot = computed_slots_[rank];
      return landmarks.learn_screened(view, &recognising_[recognising_begin_[slot]],
                                      recognising_begin_[slot + 1] - recognising_begin_[slot], computed_prototypes_);
    });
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

  /// Recognises landmarks of the sweep in progress by every prototype and keeps each result in its slot (<
  /// Capacity::landmarks_per_panorama; the slot PanoramaBuilder gave it). This is most of a panorama's cost, so the
  /// Controller calls it image by image with the landmarks each image added, and compute() is left with the
  /// prototypes learned since and the place cells. A later call on a slot replaces what it held.
  template <std::size_t MaxViews>
  void recognise(const SlotViews<MaxViews>& views, const LandmarkMemory<Capacity>& landmarks) {
    recognise_prototypes(views, 0, landmarks);
  }

  /// PC^R for every cell on `panorama`, whose landmark of rank m was given to recognise() in slot slots[m] during
  /// this sweep. Cells beyond size() get 0.
  void compute(const Panorama<Capacity>& panorama, const PanoramaSlots<Capacity>& slots,
               const LandmarkMemory<Capacity>& landmarks, Activities& raw) {
    // Slots recognised before a recruitment in the middle of the sweep lack its prototypes. They all lack the same
    // ones in the usual case (one recruitment); otherwise those from the first missing one are recognised again,
    // which gives the values they already hold.
    SlotViews<kSlots> behind;
    std::size_t first_missing = landmarks.size();
    for (std::size_t m = 0; m < panorama.size(); ++m) {
      const std::size_t slot = slots[m];
      if (recognised_prototypes_[slot] < landmarks.size()) {
        behind.put(slot, panorama[m].view);
        first_missing = std::min<std::size_t>(first_missing, recognised_prototypes_[slot]);
      }
      slot_neurons_[slot] = azimuth_neuron(panorama[m].azimuth_rad);
    }
    recognise_prototypes(behind, first_missing, landmarks);
    index_recognised(panorama.size(), slots, landmarks.size());
    raw.fill(0.0F);
    for (std::size_t i = 0; i < cells_.size(); ++i) raw[i] = activity(cells_[i]);
  }

  /// The same for a panorama that was not recognised as it was built: all of it is recognised now, rank m in slot m.
  void compute(const Panorama<Capacity>& panorama, const LandmarkMemory<Capacity>& landmarks, Activities& raw) {
    SlotViews<kSlots> all;
    for (std::size_t m = 0; m < panorama.size(); ++m) all.put(m, panorama[m].view);
    recognise(all, landmarks);
    compute(panorama, kRankSlots, landmarks, raw);
  }

  /// PC^R of one cell on `panorama`, recognised now for that cell's prototypes alone (used right after a
  /// recruitment, when the slots may already hold the next sweep's landmarks). Equal, bit for bit, to what
  /// compute() gives the cell on that panorama.
  float activity_of(std::size_t index, const Panorama<Capacity>& panorama, const LandmarkMemory<Capacity>& landmarks) {
    quantise_prototypes(landmarks);
    std::array<QuantisedLocalView, Capacity::landmarks_per_panorama> quantised_views;
    for (std::size_t m = 0; m < panorama.size(); ++m) quantised_views[m] = quantised(panorama[m].view);
    return mean_best_response(cells_[index], [&](const StoredLandmark& stored) {
      float best = 0.0F;
      for (std::size_t m = 0; m < panorama.size(); ++m) {
        const float response =
            recognition_of(stored.prototype, panorama[m].view, quantised_views[m], landmarks) *
            tuning_.response(stored.azimuth_neuron, azimuth_neuron(panorama[m].azimuth_rad));
        best = std::max(best, response);
      }
      return best;
    });
  }

  /// Forgets every stored recognition: the landmark memory was replaced (a loaded network), so what the slots and
  /// the prototypes' quantised copies hold is about prototypes that are gone.
  void forget_recognition() {
    recognised_prototypes_.fill(0);
    prototypes_quantised_ = 0;
    computed_prototypes_ = 0;
  }

  void clear() {
    cells_.clear();
    forget_recognition();
  }
  /// For the memory codec.
  void restore(std::size_t count) {
    cells_.resize(count);
    forget_recognition();
  }
  Cell& mutable_cell(std::size_t index) { return cells_[index]; }

 private:
  static constexpr float kRoundingMargin = 0.01F;
  static constexpr std::size_t kSlots = Capacity::landmarks_per_panorama;
  static_assert(kSlots <= 256, "a recognised slot is stored in 8 bits");
  using SlotBits = std::array<std::uint64_t, (kSlots + 63) / 64>;  ///< one bit per slot
  static_assert(Capacity::landmark_prototypes <= 0x10000, "a prototype is stored in 16 bits");

  static constexpr PanoramaSlots<Capacity> rank_slots() {
    PanoramaSlots<Capacity> slots{};
    for (std::size_t m = 0; m < slots.size(); ++m) slots[m] = static_cast<std::uint16_t>(m);
    return slots;
  }
  static constexpr PanoramaSlots<Capacity> kRankSlots = rank_slots();

  /// The quantised copy of every prototype, made once each: prototypes are only ever added, until the memory is
  /// replaced (forget_recognition()).
  void quantise_prototypes(const LandmarkMemory<Capacity>& landmarks) {
    for (; prototypes_quantised_ < landmarks.size(); ++prototypes_quantised_) {
      quantised_prototypes_[prototypes_quantised_] = quantised(landmarks.prototype(prototypes_quantised_));
    }
  }

  /// Soft recognition of prototype p by `view`, whose quantised form is `quantised_view`.
  /// A pair whose quantised forms already bound sum |x - w| above (1 - floor) x 256 cannot pass the recognition
  /// floor: its recognition is 0 without comparing the floats. The margin covers the rounding of the float sum
  /// (under 1e-3 for 256 values in [0, 1]) and of the bound, so the recognitions are the same bit for bit as
  /// comparing every pair. The bound is within about 2 of the sum, so the pairs compared are those near the floor
  /// or above it: few, as most landmarks recognise no prototype at all.
  float recognition_of(std::size_t p, const LocalView& view, const QuantisedLocalView& quantised_view,
                       const LandmarkMemory<Capacity>& landmarks) const {
    const float floor = landmarks.parameters().recognition_floor;
    const float silent_above = (1.0F - floor) * static_cast<float>(LocalView::kSize) + kRoundingMargin;
    if (sum_abs_difference_lower_bound(quantised_view, quantised_prototypes_[p]) > silent_above) return 0.0F;
    return landmarks.recognition(local_view_similarity(view, landmarks.prototype(p)));
  }

  /// Fills recognition_[p][slot] of each of `views` for the prototypes from `first_prototype` on. Prototype by
  /// prototype, each compared with all the views while it is in the cache: the prototypes (256 bytes quantised,
  /// 256 KB at full capacity, about a core's cache) are read once per call instead of once per view.
  template <std::size_t MaxViews>
  void recognise_prototypes(const SlotViews<MaxViews>& views, std::size_t first_prototype,
                            const LandmarkMemory<Capacity>& landmarks) {
    quantise_prototypes(landmarks);
    std::array<QuantisedLocalView, MaxViews> quantised_views;
    for (std::size_t v = 0; v < views.size(); ++v) quantised_views[v] = quantised(views.view(v));
    for (std::size_t p = first_prototype; p < landmarks.size(); ++p) {
      for (std::size_t v = 0; v < views.size(); ++v) {
        const std::size_t slot = views.slot(v);
        const float recognition = recognition_of(p, views.view(v), quantised_views[v], landmarks);
        recognition_[p][slot] = recognition;
        const std::uint64_t bit = std::uint64_t{1} << (slot % 64);
        std::uint64_t& word = recognising_slots_[p][slot / 64];
        word = recognition > 0.0F ? word | bit : word & ~bit;
      }
    }
    for (std::size_t v = 0; v < views.size(); ++v) {
      recognised_prototypes_[views.slot(v)] = static_cast<std::uint16_t>(landmarks.size());
    }
  }

  /// A recruitment: the panorama's landmarks, strongest first, each stored as the prototype `learn(rank, view)`
  /// returns (kNone: left out), until the cell is full.
  template <typename Learn>
  PlaceRecruitment recruit_with(const Panorama<Capacity>& panorama, int& index, Learn&& learn) {
    index = kNone;
    if (cells_.full()) return PlaceRecruitment::place_cells_full;
    Cell cell;
    for (std::size_t m = 0; m < panorama.size() && !cell.full(); ++m) {
      const int prototype = learn(m, panorama[m].view);
      if (prototype == kNone) continue;
      cell.push_back({static_cast<std::uint16_t>(prototype), azimuth_neuron(panorama[m].azimuth_rad)});
    }
    if (cell.size() < parameters_.min_landmarks_per_place) return PlaceRecruitment::too_few_landmarks;
    cells_.push_back(cell);
    index = static_cast<int>(cells_.size() - 1);
    return PlaceRecruitment::recruited;
  }

  /// Indexes, for each prototype, the landmarks that recognise it at all: most recognitions are 0, and a zero never
  /// makes a cell's best response, so activity() visits a prototype's recognising slots only (in slot order: the
  /// best response does not depend on the order). The index stays true of this panorama until the next compute(),
  /// even once the slots hold the next sweep's landmarks.
  void index_recognised(std::size_t landmark_count, const PanoramaSlots<Capacity>& slots, std::size_t prototypes) {
    // Slots outside this panorama may keep recognitions of an earlier sweep's landmarks.
    SlotBits in_panorama{};
    for (std::size_t m = 0; m < landmark_count; ++m) in_panorama[slots[m] / 64] |= std::uint64_t{1} << (slots[m] % 64);
    std::size_t hit = 0;
    for (std::size_t p = 0; p < prototypes; ++p) {
      hit_begin_[p] = static_cast<std::uint32_t>(hit);
      for (std::size_t w = 0; w < in_panorama.size(); ++w) {
        for (std::uint64_t bits = recognising_slots_[p][w] & in_panorama[w]; bits != 0; bits &= bits - 1) {
          hits_[hit++] = static_cast<std::uint8_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
        }
      }
    }
    hit_begin_[prototypes] = static_cast<std::uint32_t>(hit);
    computed_slots_ = slots;
    computed_prototypes_ = prototypes;
  }

  /// The same index the other way, for each slot the prototypes its landmark recognises, in increasing order: a
  /// landmark is never learned as a prototype that does not recognise it (recruit_on_computed()). Built from the
  /// last compute()'s index only when a recruitment needs it, which is rare next to the panoramas.
  void index_recognising() {
    std::array<std::uint32_t, kSlots + 1> per_slot{};
    const std::uint32_t hits = hit_begin_[computed_prototypes_];
    for (std::uint32_t h = 0; h < hits; ++h) ++per_slot[hits_[h] + 1U];
    for (std::size_t slot = 0; slot < kSlots; ++slot) per_slot[slot + 1] += per_slot[slot];
    recognising_begin_ = per_slot;
    // Prototype by prototype, so each slot's list comes out in increasing prototype order.
    for (std::size_t p = 0; p < computed_prototypes_; ++p) {
      for (std::uint32_t h = hit_begin_[p]; h < hit_begin_[p + 1]; ++h) {
        recognising_[per_slot[hits_[h]]++] = static_cast<std::uint16_t>(p);
      }
    }
  }

  /// PC^R as the header defines it: the mean over the cell's stored pairs of `best_response(pair)`, 0 for an empty
  /// cell.
  template <typename BestResponse>
  static float mean_best_response(const Cell& cell, BestResponse&& best_response) {
    if (cell.empty()) return 0.0F;
    float sum = 0.0F;
    for (const StoredLandmark& stored : cell) sum += best_response(stored);
    return sum / static_cast<float>(cell.size());
  }

  /// PC^R over the slots index_recognised() listed.
  float activity(const Cell& cell) const {
    return mean_best_response(cell, [&](const StoredLandmark& stored) {
      float best = 0.0F;
      for (std::uint32_t h = hit_begin_[stored.prototype]; h < hit_begin_[stored.prototype + 1U]; ++h) {
        const std::size_t slot = hits_[h];
        const float response =
            recognition_[stored.prototype][slot] * tuning_.response(stored.azimuth_neuron, slot_neurons_[slot]);
        best = std::max(best, response);
      }
      return best;
    });
  }

  PlaceCellParameters parameters_;
  AzimuthTuning tuning_;
  BoundedVector<Cell, kCapacity> cells_;
  /// recognition_[p][slot]: soft recognition of prototype p by the sweep's landmark in that slot.
  std::array<std::array<float, kSlots>, Capacity::landmark_prototypes> recognition_{};
  /// recognising_slots_[p]: bit slot set when recognition_[p][slot] > 0.
  std::array<SlotBits, Capacity::landmark_prototypes> recognising_slots_{};
  /// How many prototypes (from the first) each slot's recognition covers.
  std::array<std::uint16_t, kSlots> recognised_prototypes_{};
  std::array<std::uint8_t, kSlots> slot_neurons_{};  ///< the azimuth neuron of each slot's landmark
  std::array<QuantisedLocalView, Capacity::landmark_prototypes> quantised_prototypes_{};
  std::size_t prototypes_quantised_ = 0;  ///< quantised_prototypes_ holds the prototypes before this one
  /// hits_[hit_begin_[p] .. hit_begin_[p + 1]): the slots whose recognition of prototype p is above 0.
  std::array<std::uint8_t, Capacity::landmark_prototypes * kSlots> hits_{};
  std::array<std::uint32_t, Capacity::landmark_prototypes + 1> hit_begin_{};
  /// recognising_[recognising_begin_[slot] .. recognising_begin_[slot + 1]): the prototypes, in increasing order,
  /// that the last compute()'s landmark in that slot recognises above 0 (index_recognising()); computed_slots_ is
  /// that compute's slots.
  std::array<std::uint16_t, Capacity::landmark_prototypes * kSlots> recognising_{};
  std::array<std::uint32_t, kSlots + 1> recognising_begin_{};
  PanoramaSlots<Capacity> computed_slots_{};
  std::size_t computed_prototypes_ = 0;  ///< prototypes the last compute() screened; those after it were not
};

}  // namespace leash
