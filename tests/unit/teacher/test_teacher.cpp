// The simulated teacher and its tasks, without physics: poses are set by hand.
#include <catch2/catch.hpp>

#include <cmath>

#include "firmware/common/angles.hpp"
#include "sim/teacher/circuit_task.hpp"
#include "sim/teacher/heading_teacher.hpp"
#include "sim/teacher/pick_and_place_task.hpp"

using namespace leash;
using namespace leash::sim;
using Catch::Matchers::WithinAbs;

TEST_CASE("the teacher corrects a heading wrong for longer than its reaction time, until aligned") {
  HeadingTeacherParameters parameters;  // beyond 0.45 rad for 0.5 s; release within 0.08 rad; axis 0.8
  HeadingTeacher teacher(parameters);
  // 1 rad to the right of the wanted heading (the robot must turn left, counter-clockwise: positive axis).
  CHECK(teacher.turn_axis(0.0F, 1.0F, 0.00) == 0.0F);
  CHECK(teacher.turn_axis(0.0F, 1.0F, 0.45) == 0.0F);  // not yet: reaction time
  CHECK(teacher.turn_axis(0.0F, 1.0F, 0.55) == parameters.deflection);
  CHECK(teacher.corrections() == 1);
  CHECK(teacher.turn_axis(0.5F, 1.0F, 0.60) == parameters.deflection);  // held while still off by 0.5 rad
  CHECK(teacher.turn_axis(0.95F, 1.0F, 0.65) == 0.0F);                  // aligned within 0.08: released
  CHECK_FALSE(teacher.correcting());
  CHECK(teacher.corrections() == 1);
  // Wrong the other way: a negative axis, and a second correction.
  teacher.turn_axis(2.0F, 1.0F, 1.0);
  CHECK(teacher.turn_axis(2.0F, 1.0F, 1.6) == -parameters.deflection);
  CHECK(teacher.corrections() == 2);
}

TEST_CASE("the teacher leaves alone a robot already turning the right way, or turning around either way") {
  HeadingTeacher teacher;
  // The error shrinks by 0.05 rad per 0.05 s (1 rad/s, above the 0.3 rad/s of progress it waits for).
  float heading_rad = 0.0F;
  for (int step = 0; step <= 20; ++step) {
    CHECK(teacher.turn_axis(heading_rad, 1.5F, 0.05 * step) == 0.0F);
    heading_rad += 0.05F;
  }
  // A U-turn (error about pi) the "long" way round: the error grows at first, but the robot is turning.
  HeadingTeacher patient;
  heading_rad = 0.0F;
  for (int step = 0; step <= 20; ++step) {
    CHECK(patient.turn_axis(heading_rad, kPi + 0.1F, 0.05 * step) == 0.0F);
    heading_rad = wrap_to_two_pi(heading_rad - 0.05F);
  }
  CHECK(patient.corrections() == 0);
}

TEST_CASE("the circuit counts a round per turn around its centre, in the gripper's direction") {
  CircuitTaskParameters parameters;  // centre (3, 3), radius 1.5; open: counter-clockwise, small: clockwise
  CircuitTask task(parameters);
  const auto on_circle = [&](float polar_rad) {
    return Pose2D{3.0F + 1.5F * std::cos(polar_rad), 3.0F + 1.5F * std::sin(polar_rad), 0.0F};
  };
  // On the circle the wanted heading is the tangent: counter-clockwise at polar 0 is +y (pi / 2).
  CHECK_THAT(task.desired_heading_rad(on_circle(0.0F), GripperWidthClass::open), WithinAbs(kPi / 2.0F, 1e-5));
  CHECK_THAT(task.desired_heading_rad(on_circle(0.0F), GripperWidthClass::small_object), WithinAbs(3.0F * kPi / 2.0F, 1e-5));
  // Outside the circle it leans back toward it.
  const Pose2D outside{5.0F, 3.0F, 0.0F};
  CHECK(task.desired_heading_rad(outside, GripperWidthClass::open) > kPi / 2.0F);

  int rounds = 0;
  for (int step = 0; step <= 720; ++step) {  // two turns counter-clockwise, half a degree a step
    if (task.update(on_circle(kTwoPi * static_cast<float>(step) / 360.0F), GripperWidthClass::open).round_completed) ++rounds;
  }
  CHECK(rounds == 2);
  // Going the wrong way round counts nothing.
  task.restart_round();
  rounds = 0;
  for (int step = 0; step <= 720; ++step) {
    if (task.update(on_circle(-kTwoPi * static_cast<float>(step) / 360.0F), GripperWidthClass::open).round_completed) ++rounds;
  }
  CHECK(rounds == 0);
}

TEST_CASE("pick-and-place: P, then A for a small object or B for a big one, back to P, buttons after the dwell") {
  WorldDescription world;
  world.blocks = {{"P", {}, 3.0F, 5.0F}, {"A", {}, 1.0F, 2.5F}, {"B", {}, 4.8F, 1.0F}};
  PickAndPlaceParameters parameters;  // arrival within 0.6 m, dwell 1 s
  PickAndPlaceTask task(world, parameters);
  REQUIRE(task.valid());
  const Pose2D start{3.0F, 3.0F, 0.0F};
  const Pose2D at_p{3.0F, 4.5F, 0.0F};
  const Pose2D at_a{1.0F, 3.0F, 0.0F};
  const Pose2D at_b{4.8F, 1.5F, 0.0F};

  CHECK_THAT(task.update(start, 0.0, ObjectSize::small).desired_heading_rad, WithinAbs(kPi / 2.0F, 1e-5));
  CHECK(task.update(at_p, 10.0, ObjectSize::small).press == GripperAction::hold_current);  // arrived: dwell
  CHECK(task.update(at_p, 11.1, ObjectSize::small).press == GripperAction::close_small);
  CHECK(task.phase() == PickAndPlacePhase::to_drop);
  // Now heading for A, to the south-west of P.
  const float toward_a_rad = task.update(at_p, 11.2, ObjectSize::small).desired_heading_rad;
  CHECK_THAT(toward_a_rad, WithinAbs(wrap_to_two_pi(std::atan2(2.5F - 4.5F, 1.0F - 3.0F)), 1e-5));
  task.update(at_a, 20.0, ObjectSize::big);
  CHECK(task.update(at_a, 21.1, ObjectSize::big).press == GripperAction::open);
  CHECK(task.rounds_completed() == 0);
  task.update(at_a, 21.2, ObjectSize::big);
  CHECK(task.update(at_p, 30.0, ObjectSize::big).round_completed);
  CHECK(task.rounds_completed() == 1);
  // The next object is big: B.
  CHECK(task.update(at_p, 31.1, ObjectSize::big).press == GripperAction::close_big);
  task.update(at_b, 40.0, ObjectSize::big);
  CHECK(task.update(at_b, 41.1, ObjectSize::big).press == GripperAction::open);
  CHECK(task.object() == ObjectSize::big);

  WorldDescription without_b = world;
  without_b.blocks.pop_back();
  CHECK_FALSE(PickAndPlaceTask(without_b, parameters).valid());
}
