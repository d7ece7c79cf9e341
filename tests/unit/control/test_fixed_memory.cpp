// Fixed memory: after construction, the controller's step allocates nothing, over thousands of steps that
// exercise the vision, place-cell, context and couple recruitment and the teacher's corrections.
#include <catch2/catch.hpp>

#include <cstdio>
#include <memory>

#include <Eigen/Core>

#include "firmware/control/controller.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/support/controller_rig.hpp"

using namespace leash;

TEST_CASE("10,000 controller steps at default capacity allocate nothing after init") {
  auto controller = std::make_unique<Controller<DefaultCapacity>>();
  leash::test::ControllerRig rig;
  ControllerCommand command;
  std::printf("controller footprint: %zu bytes (Controller<DefaultCapacity>)\n", sizeof(Controller<DefaultCapacity>));

  // Warm-up outside the count: the first steps are still "init" for the caller's own buffers.
  command = controller->step(rig.respond(command, 0, 0.0F));

  constexpr int kSteps = 12000;
  Eigen::internal::set_is_malloc_allowed(false);
  leash::test::start_counting_allocations();
  for (int step = 0; step < kSteps; ++step) {
    const int place = (step / 400) % leash::test::ControllerRig::kPlaces;
    // The teacher turns the robot for 1.5 s out of every 6 s.
    const float turn_axis = (step % 120) < 30 ? 0.8F : 0.0F;
    rig.buttons = (step % 1000) == 500 ? 1U : 0U;
    command = controller->step(rig.respond(command, place, turn_axis));
  }
  const std::size_t allocations = leash::test::stop_counting_allocations();
  Eigen::internal::set_is_malloc_allowed(true);

  const auto& navigator = controller->navigator();
  CHECK(allocations == 0);
  // The window did exercise learning: place cells, contexts and prototypes were recruited during it.
  CHECK(navigator.network().place_cells.size() > 1);
  CHECK(navigator.network().contexts.size() > 1);
  CHECK(navigator.network().landmarks.size() > 10);
  CHECK(navigator.state().counters.corrections > 1);
  std::printf("after %d steps: %zu place cells, %zu contexts, %zu prototypes, %u correction phases\n", kSteps,
              navigator.network().place_cells.size(), navigator.network().contexts.size(),
              navigator.network().landmarks.size(), navigator.state().counters.corrections);
}

TEST_CASE("the allocation counter does count allocations") {
  leash::test::start_counting_allocations();
  auto value = std::make_unique<int>(3);
  const std::size_t allocations = leash::test::stop_counting_allocations();
  CHECK(*value == 3);
  CHECK(allocations == 1);
}
