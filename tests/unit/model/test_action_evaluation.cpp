// The action evaluation's order of Eq. 1-10 within a step, where it decides between two readings of the paper.
#include <catch2/catch.hpp>

#include <memory>

#include "firmware/model/action_evaluation.hpp"
#include "tests/support/small_capacity.hpp"

using namespace leash;
using leash::test::SmallCapacity;

namespace {

/// One step in which the winner, couple 0 (theta_d = 0) at raw winner 0, is detected wrong during an interaction
/// with no context known yet: the step recruits the context of the situation.
EvaluationResult first_wrong_step(const ActionEvaluationParameters& parameters) {
  auto network = std::make_unique<Network<SmallCapacity>>();
  ActionEvaluation<SmallCapacity> evaluation(parameters);
  EvaluationInput input;
  input.dt_s = 0.05F;
  input.previous_heading_rad = 2.0F;
  input.heading_rad = 2.1F;  // turning away from theta_d = 0, far from it
  input.interaction = true;
  input.raw_winner = 0;
  input.competition = Competition{0, 0.8F, 0.0F};
  return evaluation.step(*network, input);
}

}  // namespace

TEST_CASE("C^C: recruiting a context is not a change of context (ours), while as written it empties M^W at once") {
  const EvaluationResult ours = first_wrong_step(ActionEvaluationParameters{});
  REQUIRE(ours.wrong_winner == 0);
  REQUIRE(ours.context.recruited);
  CHECK_FALSE(ours.context_changed);
  CHECK(ours.memory_active);
  CHECK(ours.new_correction);

  ActionEvaluationParameters literal;
  literal.context_change_ignores_recruitment = false;
  const EvaluationResult paper = first_wrong_step(literal);
  REQUIRE(paper.context.recruited);
  CHECK(paper.context_changed);  // C^a went from none to the new context
  CHECK_FALSE(paper.memory_active);
  CHECK_FALSE(paper.new_correction);
}
