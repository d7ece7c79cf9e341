// Eq. 10.
#include <catch2/catch.hpp>

#include "firmware/model/contextual_vigilance.hpp"
#include "tests/support/small_capacity.hpp"

using namespace leash;
using leash::test::SmallCapacity;
using Catch::Matchers::WithinAbs;
using Vigilance = ContextualVigilance<SmallCapacity>;

TEST_CASE("Eq. 10: each new correction in a context moves V toward PC^I_{i_M} at eps_V") {
  Vigilance vigilance(ContextualVigilanceParameters{0.5F});
  CHECK(vigilance.vigilance(2) == 0.0F);
  vigilance.learn(2, true, 0.8F);
  CHECK_THAT(vigilance.vigilance(2), WithinAbs(0.4, 1e-6));
  vigilance.learn(2, false, 0.8F);  // no NC: no change
  CHECK_THAT(vigilance.vigilance(2), WithinAbs(0.4, 1e-6));
  vigilance.learn(2, true, 0.8F);
  CHECK_THAT(vigilance.vigilance(2), WithinAbs(0.6, 1e-6));
  CHECK(vigilance.vigilance(1) == 0.0F);
  CHECK(vigilance.vigilance(kNone) == 0.0F);
}

TEST_CASE("Eq. 10: V^PC = H0(V - PC^I_{i_M}), and recruitment resets V for the context") {
  CHECK(Vigilance::recruitment_needed(0.6F, 0.5F));
  CHECK_FALSE(Vigilance::recruitment_needed(0.5F, 0.5F));  // H0(0) = 0
  CHECK_FALSE(Vigilance::recruitment_needed(0.0F, 0.0F));
  Vigilance vigilance;
  vigilance.learn(0, true, 0.9F);
  vigilance.reset_context(0);
  CHECK(vigilance.vigilance(0) == 0.0F);
}

TEST_CASE("Eq. 10 as written (eps_V = 1): one new correction takes V to PC^I_{i_M}, and the next failure recruits") {
  Vigilance vigilance(ContextualVigilanceParameters{1.0F});
  vigilance.learn(1, true, 0.7F);
  CHECK(vigilance.vigilance(1) == 0.7F);
  CHECK(Vigilance::recruitment_needed(vigilance.vigilance(1), 0.69F));
}
