#pragma once
// Everything the controller learns, in one place: what the memory codec saves and loads.
// Short-term state (the memory of wrong couples, the last similarity) is not part of it.

#include "firmware/model/contexts.hpp"
#include "firmware/model/contextual_vigilance.hpp"
#include "firmware/model/couples.hpp"
#include "firmware/model/inhibition.hpp"
#include "firmware/model/landmark_memory.hpp"
#include "firmware/model/place_cells.hpp"

namespace leash {

struct NetworkParameters {
  LandmarkMemoryParameters landmarks;
  PlaceCellParameters place_cells;
  ContextParameters contexts;
  InhibitionParameters inhibition;
  ContextualVigilanceParameters vigilance;
};

template <class Capacity>
struct Network {
  explicit Network(const NetworkParameters& parameters = {})
      : landmarks(parameters.landmarks),
        place_cells(parameters.place_cells),
        contexts(parameters.contexts),
        inhibition(parameters.inhibition),
        vigilance(parameters.vigilance) {}

  LandmarkMemory<Capacity> landmarks;
  PlaceCells<Capacity> place_cells;
  Couples<Capacity> couples;
  ContextLayer<Capacity> contexts;
  InhibitionLayer<Capacity> inhibition;
  ContextualVigilance<Capacity> vigilance;

  void clear() {
    landmarks.clear();
    place_cells.clear();
    couples.clear();
    contexts.clear();
    inhibition.clear();
    vigilance.clear();
  }
};

}  // namespace leash
