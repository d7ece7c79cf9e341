#include <catch2/catch.hpp>

#include "firmware/common/angles.hpp"
#include "firmware/common/bounded_vector.hpp"
#include "firmware/common/neural.hpp"

using namespace leash;
using Catch::Matchers::WithinAbs;

TEST_CASE("angles wrap into 0 .. 2 pi and -pi .. pi") {
  CHECK_THAT(wrap_to_two_pi(-0.5F), WithinAbs(kTwoPi - 0.5F, 1e-6));
  CHECK_THAT(wrap_to_two_pi(7.0F), WithinAbs(7.0F - kTwoPi, 1e-6));
  CHECK(wrap_to_two_pi(kTwoPi) == 0.0F);
  CHECK(wrap_to_two_pi(-1e-8F) < kTwoPi);
  CHECK_THAT(wrap_to_pi(3.5F), WithinAbs(3.5F - kTwoPi, 1e-6));
  CHECK_THAT(wrap_to_pi(-3.5F), WithinAbs(kTwoPi - 3.5F, 1e-6));
}

TEST_CASE("circular distance is the paper's E_r with the wrap-around at 0 / 2 pi") {
  CHECK_THAT(circular_distance(0.1F, kTwoPi - 0.1F), WithinAbs(0.2F, 1e-5));
  CHECK_THAT(circular_distance(1.0F, 2.5F), WithinAbs(1.5F, 1e-6));
  CHECK_THAT(circular_distance(0.0F, kPi), WithinAbs(kPi, 1e-6));
  CHECK_THAT(circular_distance(-0.3F, 0.3F), WithinAbs(0.6F, 1e-5));
}

TEST_CASE("H0(0) = 0 and the clamp (x)+ keeps 0 .. 1") {
  CHECK(heaviside0(0.0F) == 0.0F);
  CHECK(heaviside0(1e-7F) == 1.0F);
  CHECK(heaviside0(-2.0F) == 0.0F);
  CHECK(clamp_unit(-0.2F) == 0.0F);
  CHECK(clamp_unit(0.4F) == 0.4F);
  CHECK(clamp_unit(1.7F) == 1.0F);
}

TEST_CASE("a bounded vector refuses to grow past its capacity") {
  BoundedVector<int, 2> values;
  CHECK(values.push_back(1));
  CHECK(values.push_back(2));
  CHECK_FALSE(values.push_back(3));
  CHECK(values.size() == 2);
  CHECK(values[1] == 2);
}
