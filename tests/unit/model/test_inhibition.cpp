// Eq. 9.
#include <catch2/catch.hpp>

#include "firmware/model/inhibition.hpp"
#include "tests/support/small_capacity.hpp"

using namespace leash;
using leash::test::SmallCapacity;
using Inhibition = InhibitionLayer<SmallCapacity>;

namespace {
Inhibition::Layer wrong_layer(std::initializer_list<std::size_t> cells) {
  Inhibition::Layer w{};
  for (std::size_t i : cells) w[i] = 1.0F;
  return w;
}
}  // namespace

TEST_CASE("Eq. 9: W inhibits directly and is associated with the active context") {
  Inhibition layer;
  const Inhibition::Layer& i = layer.update(wrong_layer({2}), 1, true);
  CHECK(i[2] == 1.0F);
  CHECK(i[3] == 0.0F);
  CHECK(layer.weight(2, 1) == 1.0F);
  // Later, without W, the context alone inhibits couple 2, and only in context 1.
  CHECK(layer.update(wrong_layer({}), 1, false)[2] == 1.0F);
  CHECK(layer.update(wrong_layer({}), 0, false)[2] == 0.0F);
  CHECK(layer.update(wrong_layer({}), kNone, false)[2] == 0.0F);
}

TEST_CASE("Eq. 9: NC resets the active context's inhibitions before learning the new ones") {
  Inhibition layer;
  layer.update(wrong_layer({2}), 1, true);
  layer.update(wrong_layer({5}), 1, true);
  CHECK(layer.weight(2, 1) == 0.0F);
  CHECK(layer.weight(5, 1) == 1.0F);
  // A couple wrong again at the start of a new phase stays inhibited (not flipped back to 0).
  layer.update(wrong_layer({5}), 1, true);
  CHECK(layer.weight(5, 1) == 1.0F);
}

TEST_CASE("Eq. 9: learning in one context leaves the other contexts' inhibitions alone") {
  Inhibition layer;
  layer.update(wrong_layer({2}), 0, true);
  layer.update(wrong_layer({2}), 3, true);
  CHECK(layer.weight(2, 0) == 1.0F);
  CHECK(layer.weight(2, 3) == 1.0F);
  layer.update(wrong_layer({}), 3, true);  // NC in context 3 with nothing wrong yet: context 3 unlearns
  CHECK(layer.weight(2, 3) == 0.0F);
  CHECK(layer.weight(2, 0) == 1.0F);
  CHECK(layer.inhibited_count(0) == 1);
}
