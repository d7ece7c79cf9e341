// Eq. 4-6 with hand-computed values.
#include <catch2/catch.hpp>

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
  const ContextUpdate update = layer.update(x, false);
  CHECK_FALSE(update.recruited);
  CHECK(update.active == kNone);
  CHECK(layer.size() == 0);
}

TEST_CASE("Eq. 5-6: a wrong action recruits a context that copies X, and the same X activates it at 1") {
  Layer layer;
  Layer::Input x;
  Layer::encode(1, false, GripperWidthClass::open, x);
  const ContextUpdate first = layer.update(x, true);
  CHECK(first.recruited);
  CHECK(first.recognised == kNone);
  CHECK(first.active == 0);
  CHECK(layer.size() == 1);

  // The same situation is recognised (C = 1 >= 0.99): no second context.
  const ContextUpdate again = layer.update(x, true);
  CHECK_FALSE(again.recruited);
  CHECK(again.recognised == 0);
  CHECK_THAT(again.best_activity, WithinAbs(1.0, 1e-5));

  // Another gripper state shares 2 of 3 codes: C = 2/3, below t_C = 0.9: inactive, and recruits when wrong.
  {
    Layer::Input other;
    Layer::encode(1, false, GripperWidthClass::small_object, other);
    const ContextUpdate passive = layer.update(other, false);
    CHECK_THAT(passive.best_activity, WithinAbs(2.0 / 3.0, 1e-5));
    CHECK(passive.active == kNone);
    const ContextUpdate recruited = layer.update(other, true);
    CHECK(recruited.recruited);
    CHECK(recruited.active == 1);
  }
}

TEST_CASE("context capacity exhaustion is reported and leaves the layer unchanged") {
  Layer layer;
  Layer::Input x;
  for (int place = 0; place < static_cast<int>(SmallCapacity::contexts); ++place) {
    Layer::encode(place, false, GripperWidthClass::open, x);
    REQUIRE(layer.update(x, true).recruited);
  }
  CHECK(layer.full());
  Layer::encode(7, true, GripperWidthClass::open, x);
  const ContextUpdate refused = layer.update(x, true);
  CHECK(refused.exhausted);
  CHECK_FALSE(refused.recruited);
  CHECK(refused.active == kNone);
  CHECK(layer.size() == SmallCapacity::contexts);
}
