// Eq. 4-6 with hand-computed values.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include "firmware/model/contexts.hpp"
#include "tests/support/small_capacity.hpp"

using namespace leash;
using leash::test::SmallCapacity;
using Catch::Matchers::WithinAbs;
using Layer = ContextLayer<SmallCapacity>;

TEST_CASE("Eq. 4: X = (one-hot PC^R winner, US, GS) is L2-normalised") {
  Layer::Input x;
  Layer::encode(5, true, GripperWidthClass::big_object, x);
  const float third = 1.0F / std::sqrt(3.0F);
  CHECK_THAT(x[5], WithinAbs(third, 1e-6));
  CHECK_THAT(x[Layer::kObstacleOffset + 0], WithinAbs(third, 1e-6));
  CHECK(x[Layer::kObstacleOffset + 1] == 0.0F);
  CHECK_THAT(x[Layer::kGripperOffset + 2], WithinAbs(third, 1e-6));
  float norm_squared = 0.0F;
  for (float value : x) norm_squared += value * value;
  CHECK_THAT(norm_squared, WithinAbs(1.0, 1e-6));

  Layer::encode(kNone, false, GripperWidthClass::open, x);
  CHECK_THAT(x[Layer::kObstacleOffset + 1], WithinAbs(1.0F / std::sqrt(2.0F), 1e-6));
}

TEST_CASE("Eq. 5: no context is recruited without a wrong action (lambda^C = 0)") {
  Layer layer;
  Layer::Input x;
  Layer::encode(1, false, GripperWidthClass::open, x);
  const ContextUpdate update = layer.update(x, x, false);
  CHECK_FALSE(update.recruited);
  CHECK(update.active == kNone);
  CHECK(layer.size() == 0);
}

TEST_CASE("Eq. 5-6: a wrong action recruits a context that copies X, and the same X activates it at 1") {
  Layer layer;
  Layer::Input x;
  Layer::encode(1, false, GripperWidthClass::open, x);
  const ContextUpdate first = layer.update(x, x, true);
  CHECK(first.recruited);
  CHECK(first.recognised == kNone);
  CHECK(first.active == 0);
  CHECK(layer.size() == 1);

  // The same situation is recognised (C = 1 >= 0.99): no second context.
  const ContextUpdate again = layer.update(x, x, true);
  CHECK_FALSE(again.recruited);
  CHECK(again.recognised == 0);
  CHECK_THAT(again.best_activity, WithinAbs(1.0, 1e-5));

  // Another gripper state shares 2 of 3 codes: C = 2/3, below t_C = 0.9: inactive, and recruits when wrong.
  {
    Layer::Input other;
    Layer::encode(1, false, GripperWidthClass::small_object, other);
    const ContextUpdate passive = layer.update(other, other, false);
    CHECK_THAT(passive.best_activity, WithinAbs(2.0 / 3.0, 1e-5));
    CHECK(passive.active == kNone);
    const ContextUpdate recruited = layer.update(other, other, true);
    CHECK(recruited.recruited);
    CHECK(recruited.active == 1);
  }
}

TEST_CASE("context capacity exhaustion is reported and leaves the layer unchanged") {
  Layer layer;
  Layer::Input x;
  for (int place = 0; place < static_cast<int>(SmallCapacity::contexts); ++place) {
    Layer::encode(place, false, GripperWidthClass::open, x);
    REQUIRE(layer.update(x, x, true).recruited);
  }
  CHECK(layer.full());
  Layer::encode(7, true, GripperWidthClass::open, x);
  const ContextUpdate refused = layer.update(x, x, true);
  CHECK(refused.exhausted);
  CHECK_FALSE(refused.recruited);
  CHECK(refused.active == kNone);
  CHECK(layer.size() == SmallCapacity::contexts);
}

TEST_CASE("a context recognises the places within place_tolerance of the raw winner, and learns the winner alone") {
  auto recognised_at = [](float tolerance, std::array<float, 3> activities) {
    Layer layer(ContextParameters{.place_tolerance = tolerance});
    Layer::Input x;
    Layer::encode(1, true, GripperWidthClass::big_object, x);
    REQUIRE(layer.update(x, x, true).recruited);  // on place cell 1
    Layer::encode(2, true, GripperWidthClass::big_object, x);  // the raw winner is now place cell 2
    Layer::Input matched = x;
    layer.widen_places(activities.data(), activities.size(), 2, matched);
    const ContextUpdate update = layer.update(x, matched, false);
    return update.active;
  };
  CHECK(recognised_at(0.1F, {0.5F, 0.75F, 0.8F}) == 0);     // cell 1 is 0.05 below the winner: the same place
  CHECK(recognised_at(0.1F, {0.5F, 0.6F, 0.8F}) == kNone);  // 0.2 below: another place (C = 2/3)
  CHECK(recognised_at(0.0F, {0.5F, 0.75F, 0.8F}) == kNone);  // the paper: the raw winner alone

  // A context recruited while near places are matched encodes the raw winner only.
  Layer layer(ContextParameters{.place_tolerance = 0.1F});
  Layer::Input x;
  Layer::encode(2, false, GripperWidthClass::open, x);
  Layer::Input matched = x;
  const std::array<float, 3> activities{0.75F, 0.1F, 0.8F};
  layer.widen_places(activities.data(), activities.size(), 2, matched);
  REQUIRE(layer.update(x, matched, true).recruited);
  CHECK(layer.weight(0, 0) == 0.0F);
  CHECK(layer.weight(2, 0) == x[2]);
}
