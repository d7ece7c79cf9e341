// Eq. 1-3 with hand-computed values.
#include <catch2/catch.hpp>

#include "firmware/model/wrong_action_detection.hpp"

using namespace leash;
using Catch::Matchers::WithinAbs;

TEST_CASE("Eq. 1: similarity is 1 - E_r / pi, wrapping at 0 / 2 pi") {
  CHECK_THAT(orientation_similarity(1.0F, 1.0F), WithinAbs(1.0, 1e-6));
  CHECK_THAT(orientation_similarity(0.0F, kPi), WithinAbs(0.0, 1e-6));
  CHECK_THAT(orientation_similarity(0.0F, kPi / 2.0F), WithinAbs(0.5, 1e-6));
  // 0.1 rad and 2 pi - 0.1 rad are 0.2 rad apart, not 2 pi - 0.2: S = 1 - 0.2 / pi = 0.93634.
  CHECK_THAT(orientation_similarity(0.1F, kTwoPi - 0.1F), WithinAbs(0.936338, 1e-5));
}

TEST_CASE("Eq. 2-3: a couple is wrong when the heading moves away from theta_d and S < 1 - t_E") {
  const WrongActionParameters parameters{0.1F};
  SECTION("moving away, far enough: wrong") {
    // theta_d = 0; heading 0.5 -> 0.6 rad: S = 1 - 0.6/pi = 0.80901 < 0.9, and decreasing.
    const WrongActionEvaluation e = evaluate_action(0.0F, 0.5F, 0.6F, parameters);
    CHECK_THAT(e.similarity, WithinAbs(0.809014, 1e-5));
    CHECK(e.similarity_decreasing == 1.0F);
    CHECK(e.wrong == 1.0F);
  }
  SECTION("moving away, but still within t_E: not wrong") {
    // heading 0.1 -> 0.2 rad: S = 0.93634 >= 0.9.
    const WrongActionEvaluation e = evaluate_action(0.0F, 0.1F, 0.2F, parameters);
    CHECK(e.similarity_decreasing == 1.0F);
    CHECK(e.wrong == 0.0F);
  }
  SECTION("far off but coming back: not wrong") {
    const WrongActionEvaluation e = evaluate_action(0.0F, 1.0F, 0.9F, parameters);
    CHECK(e.similarity_decreasing == 0.0F);
    CHECK(e.wrong == 0.0F);
  }
  SECTION("H0(0) = 0: a heading that does not move is not moving away") {
    const WrongActionEvaluation e = evaluate_action(0.0F, 2.0F, 2.0F, parameters);
    CHECK(e.similarity_decreasing == 0.0F);
    CHECK(e.wrong == 0.0F);
  }
  SECTION("moving away across the 0 / 2 pi seam") {
    // theta_d = 0.2; heading 6.0 -> 5.9 rad is moving away clockwise through north.
    const WrongActionEvaluation e = evaluate_action(0.2F, 6.0F, 5.9F, parameters);
    CHECK(e.similarity_decreasing == 1.0F);
    CHECK(e.wrong == 1.0F);
  }
}
