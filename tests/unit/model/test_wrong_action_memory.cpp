// Eq. 7-8 and NC.
#include <catch2/catch.hpp>

#include <cmath>

#include "firmware/model/wrong_action_memory.hpp"
#include "tests/support/small_capacity.hpp"

using namespace leash;
using leash::test::SmallCapacity;
using Memory = WrongActionMemory<SmallCapacity>;

namespace {
WrongActionMemoryUpdate step(Memory& memory, int detected, bool no_interaction, bool context_changed, float dt_s) {
  return memory.update_memory(context_changed, dt_s, memory.compute_wrong(detected, no_interaction));
}
}  // namespace

TEST_CASE("Eq. 7: W is silent without interaction (NI = 1), even for a detected wrong couple") {
  Memory memory;
  const WrongActionMemoryUpdate update = step(memory, 3, true, false, 0.05F);
  CHECK_FALSE(update.any_wrong);
  CHECK(memory.wrong()[3] == 0.0F);
  CHECK_FALSE(update.new_correction);
}

TEST_CASE("Eq. 7-8: a detection during interaction enters W and M^W and starts a correction phase (NC)") {
  Memory memory;
  const WrongActionMemoryUpdate first = step(memory, 3, false, false, 0.05F);
  CHECK(first.any_wrong);
  CHECK(first.new_correction);
  CHECK(memory.memory()[3] == 1.0F);
  // It stays in W for the rest of the interaction without further detections, and NC is not repeated.
  const WrongActionMemoryUpdate second = step(memory, kNone, false, false, 0.05F);
  CHECK(memory.wrong()[3] == 1.0F);
  CHECK_FALSE(second.new_correction);
}

TEST_CASE("Eq. 8: the memory empties within the time gamma sets once the interaction ends") {
  const float forget_time_s = 3.0F;
  const float dt_s = 0.05F;
  Memory memory(WrongActionMemoryParameters{forget_time_s});
  step(memory, 2, false, false, dt_s);
  // gamma = dt / forget_time = 1/60: from 1, the memory reaches 0 after 60 steps (3 s); the float rounding of
  // 1/60 may leave a residue of a few 1e-7 for one more step.
  int steps_until_empty = 1;
  while (step(memory, kNone, true, false, dt_s).memory_active) ++steps_until_empty;
  const int expected_steps = static_cast<int>(std::lround(forget_time_s / dt_s));
  CHECK(steps_until_empty >= expected_steps);
  CHECK(steps_until_empty <= expected_steps + 1);
  CHECK(memory.memory()[2] == 0.0F);
}

TEST_CASE("Eq. 8: a split interaction within the memory time is one correction phase") {
  Memory memory;
  CHECK(step(memory, 1, false, false, 0.05F).new_correction);
  for (int i = 0; i < 10; ++i) step(memory, kNone, true, false, 0.05F);  // the teacher lets go for 0.5 s
  const WrongActionMemoryUpdate resumed = step(memory, kNone, false, false, 0.05F);
  CHECK(memory.wrong()[1] == 1.0F);  // remembered, not re-detected
  CHECK_FALSE(resumed.new_correction);
}

TEST_CASE("Eq. 8: a change of context (C^C = 1) empties the memory") {
  Memory memory;
  step(memory, 4, false, false, 0.05F);
  const WrongActionMemoryUpdate changed = step(memory, kNone, false, true, 0.05F);
  CHECK(memory.memory()[4] == 0.0F);
  CHECK_FALSE(changed.memory_active);
  // The next detection starts a new phase.
  CHECK(step(memory, 4, false, false, 0.05F).new_correction);
}

TEST_CASE("Eq. 8 as written (clamp_sum off): [x]+ bounds only the decayed memory, so M^W ranges over [-2, 2]") {
  Memory literal(WrongActionMemoryParameters{.forget_time_s = 3.0F, .clamp_sum = false});
  step(literal, 3, false, false, 0.05F);
  step(literal, kNone, false, false, 0.05F);  // M = [1 - gamma]+ + W = 2 - gamma
  CHECK(literal.memory()[3] == Approx(2.0F - 0.05F / 3.0F));
  step(literal, kNone, false, true, 0.05F);  // C^C: [M - gamma]+ + W - 2 = 1 + 1 - 2
  CHECK(literal.memory()[3] == 0.0F);
  CHECK(literal.memory()[5] == -2.0F);  // [0 - gamma]+ + 0 - 2
  // Held at -2, a couple detected wrong the next step does not enter W: H0(-2 + 1) = 0.
  CHECK_FALSE(literal.compute_wrong(5, false).any_wrong);

  Memory ours;
  step(ours, 3, false, false, 0.05F);
  step(ours, kNone, false, false, 0.05F);
  CHECK(ours.memory()[3] == 1.0F);
  step(ours, kNone, false, true, 0.05F);
  CHECK(ours.memory()[3] == 0.0F);
}
