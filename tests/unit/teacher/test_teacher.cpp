// The simulated teacher and its tasks, without physics: poses are set by hand. And how it sees a robot stand still.
#include <catch2/catch.hpp>

#include <cmath>

#include "firmware/common/angles.hpp"
#include "sim/teacher/block_detour.hpp"
#include "sim/teacher/circuit_task.hpp"
#include "sim/teacher/heading_teacher.hpp"
#include "sim/teacher/pick_and_place_task.hpp"
#include "sim/teacher/route_follower.hpp"
#include "sim/teacher/standing_still.hpp"

using namespace leash;
using namespace leash::sim;
using Catch::Matchers::WithinAbs;

namespace {

/// The three blocks of the default world (sim/worlds/fig4.yaml), without walls, pictures or routes.
WorldDescription pick_and_place_world() {
  WorldDescription world;
  world.blocks = {{"P", {}, 3.0F, 5.0F}, {"A", {}, 1.0F, 2.5F}, {"B", {}, 4.8F, 1.0F}};
  return world;
}

}  // namespace

TEST_CASE("the teacher corrects a heading wrong for longer than its reaction time, until aligned") {
  HeadingTeacherParameters parameters;  // release within 0.08 rad; axis 0.8
  parameters.correct_above_rad = 0.45F;
  parameters.reaction_time_s = 0.5F;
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
  WorldDescription world = pick_and_place_world();
  PickAndPlaceParameters parameters;  // arrival within 0.8 m, dwell 1 s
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
  // For the handling time (1 s) the teacher is content with the robot's heading, whatever it is...
  CHECK_THAT(task.update({3.0F, 4.5F, 1.0F}, 11.5, ObjectSize::small).desired_heading_rad, WithinAbs(1.0, 1e-6));
  // ...then heads for A, to the south-west of P.
  const float toward_a_rad = task.update(at_p, 12.2, ObjectSize::small).desired_heading_rad;
  CHECK_THAT(toward_a_rad, WithinAbs(wrap_to_two_pi(std::atan2(2.5F - 4.5F, 1.0F - 3.0F)), 1e-5));
  task.update(at_a, 20.0, ObjectSize::big);
  CHECK(task.update(at_a, 21.1, ObjectSize::big).press == GripperAction::open);
  CHECK(task.rounds_completed() == 0);
  task.update(at_a, 22.2, ObjectSize::big);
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

TEST_CASE("pick-and-place: a robot within 0.8 m of the block has arrived, one farther away has not") {
  WorldDescription world = pick_and_place_world();
  PickAndPlaceTask near_task(world, {});
  const Pose2D near_p{3.0F, 4.22F, kPi / 2.0F};  // 0.78 m south of P's centre
  near_task.update(near_p, 0.0, ObjectSize::small);
  CHECK(near_task.update(near_p, 1.1, ObjectSize::small).press == GripperAction::close_small);
  PickAndPlaceTask far_task(world, {});
  const Pose2D far_p{3.0F, 4.18F, kPi / 2.0F};  // 0.82 m
  far_task.update(far_p, 0.0, ObjectSize::small);
  CHECK(far_task.update(far_p, 1.1, ObjectSize::small).press == GripperAction::hold_current);
  CHECK(far_task.phase() == PickAndPlacePhase::to_pick);
}

TEST_CASE("pick-and-place follows the world's route for a leg, through its via points") {
  WorldDescription world = pick_and_place_world();
  world.routes = {{"P", "A", {{1.0F, 4.5F}}}};
  PickAndPlaceTask task(world, {});
  const Pose2D at_p{3.0F, 4.5F, 0.0F};
  task.update(at_p, 0.0, ObjectSize::small);
  REQUIRE(task.update(at_p, 1.1, ObjectSize::small).press == GripperAction::close_small);
  // The route runs due west to (1, 4.5) first, then south to A: the teacher heads west, not south-west.
  CHECK_THAT(task.update(at_p, 2.2, ObjectSize::small).desired_heading_rad, WithinAbs(kPi, 1e-5));
  // Past the via point (reached in steps, as a robot drives), the look-ahead point is on the way south.
  for (const float x_m : {2.5F, 2.0F, 1.5F}) task.update({x_m, 4.5F, kPi}, 10.0, ObjectSize::small);
  const Pose2D turned{1.05F, 4.45F, kPi};
  CHECK_THAT(task.update(turned, 20.0, ObjectSize::small).desired_heading_rad, WithinAbs(1.5F * kPi, 0.1));
}

TEST_CASE("the route follower leads back onto the route at a slant and never goes back along it") {
  RouteFollowerParameters parameters;  // search 1 m beyond the progress
  parameters.look_ahead_m = 0.6F;      // the geometry below is worked out for 0.6 m
  RouteFollower route(parameters);
  route.start({0.0F, 0.0F}, {{2.0F, 0.0F}}, {2.0F, 2.0F});
  CHECK_THAT(route.length_m(), WithinAbs(4.0, 1e-6));
  // On the route: straight along it.
  CHECK_THAT(route.desired_heading_rad({0.5F, 0.0F, 0.0F}), WithinAbs(0.0, 1e-6));
  CHECK_THAT(route.progress_m(), WithinAbs(0.5, 1e-6));
  // 0.6 m to the side of it: toward the point 0.6 m ahead of the nearest one, 45 degrees back toward the route.
  CHECK_THAT(route.desired_heading_rad({1.0F, 0.6F, 0.0F}), WithinAbs(wrap_to_two_pi(-kPi / 4.0F), 1e-5));
  CHECK_THAT(route.progress_m(), WithinAbs(1.0, 1e-6));
  // Back near the start: progress stays where it was, so the robot is sent on, not back to the start.
  route.desired_heading_rad({0.2F, 0.0F, 0.0F});
  CHECK_THAT(route.progress_m(), WithinAbs(1.0, 1e-6));
  // Around the corner: the look-ahead point is on the second leg.
  CHECK_THAT(route.desired_heading_rad({2.0F, 0.5F, 0.0F}), WithinAbs(kPi / 2.0F, 1e-5));
  // Up the second leg in steps, then at the goal's doorstep: head for the goal itself.
  for (const float y_m : {1.0F, 1.5F}) route.desired_heading_rad({2.0F, y_m, 0.0F});
  CHECK_THAT(route.desired_heading_rad({2.1F, 1.8F, 0.0F}), WithinAbs(wrap_to_two_pi(std::atan2(0.2F, -0.1F)), 1e-5));
}

TEST_CASE("the teacher leads the robot around a block in the way, but not around the block it heads for") {
  // A 0.3 m block at (2, 0): bounding radius 0.212 m, plus 0.2 m of clearance.
  const std::vector<Block> blocks = {{"Q", {}, 2.0F, 0.0F, 0.3F, 0.3F}};
  const BlockDetour detour(blocks, {});
  const float radius_m = 0.5F * std::hypot(0.3F, 0.3F) + 0.2F;
  // Straight at it from 1 m away: swung to the tangent, on the side the wanted heading leans to.
  const float left_rad = detour.heading_rad({1.0F, 0.0F, 0.0F}, 0.01F, "P");
  CHECK_THAT(left_rad, WithinAbs(std::asin(radius_m / 1.0F), 1e-5));
  CHECK_THAT(detour.heading_rad({1.0F, 0.0F, 0.0F}, -0.01F, "P"), WithinAbs(wrap_to_two_pi(-std::asin(radius_m)), 1e-5));
  // A heading that clears it, or one toward the block it heads for, is left alone.
  CHECK_THAT(detour.heading_rad({1.0F, 0.0F, 0.0F}, 0.6F, "P"), WithinAbs(0.6, 1e-6));
  CHECK_THAT(detour.heading_rad({1.0F, 0.0F, 0.0F}, 0.0F, "Q"), WithinAbs(0.0, 1e-6));
  // Pressed against its west face, wanting to go east past it: led along it, a quarter turn off the bearing.
  CHECK_THAT(detour.heading_rad({1.75F, 0.0F, 0.0F}, 0.2F, "P"), WithinAbs(kPi / 2.0F, 1e-5));
  // Beyond the look-ahead (1.2 m plus its radius), it is not in the way yet.
  CHECK_THAT(detour.heading_rad({-0.5F, 0.0F, 0.0F}, 0.0F, "P"), WithinAbs(0.0, 1e-6));
}

TEST_CASE("the teacher sees a robot about to run its side into a block the sonar does not see") {
  // A 0.3 m block at (2, 0), its north-west corner at (1.85, 0.15). The body's radius is 0.12 m, 0.14 m with the
  // margin.
  const std::vector<Block> blocks = {{"Q", {}, 2.0F, 0.0F, 0.3F, 0.3F}};
  const BlockDetour detour(blocks, {});
  // Driving east 0.27 m north of the centre: the path's centre line passes the corner 0.12 m off, 0.2 m ahead.
  CHECK(detour.runs_into_block({1.65F, 0.27F, 0.0F}, "P"));
  // 0.30 m north: 0.15 m off the corner, the body clears it.
  CHECK_FALSE(detour.runs_into_block({1.65F, 0.30F, 0.0F}, "P"));
  // Heading for it is not running into it; nor is a robot facing away, nor one beyond the 0.45 m look-ahead.
  CHECK_FALSE(detour.runs_into_block({1.65F, 0.27F, 0.0F}, "Q"));
  CHECK_FALSE(detour.runs_into_block({1.65F, 0.27F, kPi}, "P"));
  CHECK_FALSE(detour.runs_into_block({1.2F, 0.27F, 0.0F}, "P"));
  // The task tells its teacher. P is at (3, 5), its north-west corner at (2.85, 5.15). With the object, on the way
  // to A, a robot driving south 0.1 m west of P's west face meets that corner; 0.25 m west, it passes.
  PickAndPlaceTask task(pick_and_place_world(), {});
  const Pose2D at_p{3.0F, 4.5F, 0.0F};
  task.update(at_p, 0.0, ObjectSize::small);
  task.update(at_p, 1.1, ObjectSize::small);  // picked: to A
  const Guidance into_p = task.update({2.75F, 5.45F, 1.5F * kPi}, 2.2, ObjectSize::small);
  CHECK(into_p.into_block);
  CHECK(into_p.overshoot_rad == PickAndPlaceParameters{}.into_block_overshoot_rad);
  const Guidance past_p = task.update({2.6F, 5.45F, 1.5F * kPi}, 2.3, ObjectSize::small);
  CHECK_FALSE(past_p.into_block);
  CHECK(past_p.overshoot_rad == 0.0F);
}

TEST_CASE("the teacher leads the robot around an occasional block only while it stands there and the sonar reads it") {
  // The detour world's O: 0.5 x 0.3 m at (4.45, 2.7), its north face at y = 2.85; the robot drives south past it.
  Block o{"O", {}, 4.45F, 2.7F, 0.5F, 0.3F};
  o.presence = 0.5F;
  BlockDetour detour({o}, {});
  const float south_rad = 1.5F * kPi;
  // The sonar, 0.12 m ahead, is 0.53 m from the face: beyond the 0.45 m the teacher waits for, straight on.
  CHECK_THAT(detour.heading_rad({4.6F, 3.5F, south_rad}, south_rad, "B"), WithinAbs(south_rad, 1e-6));
  // 0.38 m from it: led past it on the east, the side the robot is already on.
  const float led_rad = detour.heading_rad({4.6F, 3.35F, south_rad}, south_rad, "B");
  CHECK(wrap_to_pi(led_rad - south_rad) > 0.3F);
  // The same where the robot faces away: the sonar is then 0.62 m from it, and the robot cannot tell it is there.
  CHECK_THAT(detour.heading_rad({4.6F, 3.35F, 0.5F * kPi}, south_rad, "B"), WithinAbs(south_rad, 1e-6));
  // Taken out of the room: straight on.
  detour.set_present(0, false);
  CHECK_THAT(detour.heading_rad({4.6F, 3.35F, south_rad}, south_rad, "B"), WithinAbs(south_rad, 1e-6));
}

TEST_CASE("pick-and-place: a robot heading straight for the leg's goal is heading right, off the route or not") {
  WorldDescription world = pick_and_place_world();
  world.routes = {{"P", "A", {{1.3F, 4.2F}}}};
  PickAndPlaceTask task(world, {});
  const Pose2D at_p{3.0F, 4.5F, 0.0F};
  task.update(at_p, 0.0, ObjectSize::small);
  task.update(at_p, 1.1, ObjectSize::small);  // picked: to A, by its via point
  const Pose2D off_route{2.5F, 3.5F, 0.0F};
  const Guidance guidance = task.update(off_route, 3.0, ObjectSize::small);
  REQUIRE(guidance.goal_heading_rad.has_value());
  const float to_a_rad = wrap_to_two_pi(std::atan2(2.5F - 3.5F, 1.0F - 2.5F));
  CHECK_THAT(*guidance.goal_heading_rad, WithinAbs(to_a_rad, 1e-5));
  CHECK(std::fabs(wrap_to_pi(guidance.desired_heading_rad - to_a_rad)) > 0.3F);  // the route says otherwise
  // The teacher steers toward whichever right heading is nearer the robot's.
  CHECK(nearest_right_heading_rad(to_a_rad + 0.1F, guidance) == *guidance.goal_heading_rad);
  CHECK(nearest_right_heading_rad(guidance.desired_heading_rad - 0.1F, guidance) == guidance.desired_heading_rad);

  PickAndPlaceParameters route_only;
  route_only.accept_heading_to_goal = false;
  PickAndPlaceTask strict(world, route_only);
  CHECK_FALSE(strict.update(at_p, 0.0, ObjectSize::small).goal_heading_rad.has_value());
  Guidance route_guidance;
  route_guidance.desired_heading_rad = 1.0F;
  CHECK(nearest_right_heading_rad(3.0F, route_guidance) == 1.0F);
}

TEST_CASE("pick-and-place: from the arrival at a block to the press, the teacher starts no correction") {
  PickAndPlaceTask task(pick_and_place_world(), {});
  CHECK(task.update({3.0F, 3.0F, 0.0F}, 0.0, ObjectSize::small).may_correct);  // on the way
  const Guidance arrived = task.update({3.0F, 4.5F, 0.0F}, 5.0, ObjectSize::small);
  CHECK_FALSE(arrived.may_correct);
  CHECK_FALSE(arrived.goal_heading_rad.has_value());
  CHECK_THAT(arrived.desired_heading_rad, WithinAbs(kPi / 2.0F, 1e-5));  // a correction under way ends facing P

  PickAndPlaceParameters fussy;
  fussy.content_at_block = false;
  PickAndPlaceTask strict(pick_and_place_world(), fussy);
  CHECK(strict.update({3.0F, 4.5F, 0.0F}, 5.0, ObjectSize::small).may_correct);
}

TEST_CASE("a teacher told not to start a correction starts none, but finishes the one under way") {
  HeadingTeacherParameters parameters;  // 0.6 rad for 1 s, release within 0.08 rad
  HeadingTeacher held_back(parameters);
  for (int step = 0; step <= 40; ++step) CHECK(held_back.turn_axis(0.0F, 1.5F, 0.05 * step, false) == 0.0F);
  CHECK(held_back.corrections() == 0);

  HeadingTeacher teacher(parameters);
  teacher.turn_axis(0.0F, 1.5F, 0.0);
  CHECK(teacher.turn_axis(0.0F, 1.5F, 1.05) == parameters.deflection);  // a correction starts
  CHECK(teacher.turn_axis(0.5F, 1.5F, 1.10, false) == parameters.deflection);  // and goes on, held back or not
  CHECK(teacher.turn_axis(1.45F, 1.5F, 1.20, false) == 0.0F);  // until aligned
  CHECK(teacher.corrections() == 1);
}

TEST_CASE("a robot watched closely is corrected beyond 0.2 rad, one moving on only beyond the threshold") {
  HeadingTeacherParameters parameters;  // 0.6 rad for 1 s; standing still or about to run into a block, 0.2 rad
  HeadingTeacher moving(parameters);
  HeadingTeacher standing(parameters);
  for (int step = 0; step <= 40; ++step) {
    const double time_s = 0.05 * step;
    CHECK(moving.turn_axis(0.0F, 0.4F, time_s) == 0.0F);
    const float axis = standing.turn_axis(0.0F, 0.4F, time_s, true, true);
    CHECK(axis == (time_s >= 1.0 ? parameters.deflection : 0.0F));  // after the reaction time
  }
  CHECK(moving.corrections() == 0);
  CHECK(standing.corrections() == 1);
  // Within 0.2 rad even a robot standing still is left alone.
  HeadingTeacher close_enough(parameters);
  for (int step = 0; step <= 40; ++step) CHECK(close_enough.turn_axis(0.0F, 0.15F, 0.05 * step, true, true) == 0.0F);
}

TEST_CASE("a correction with an overshoot goes on past the right heading, on the side it turns to") {
  HeadingTeacherParameters parameters;  // 0.6 rad for 1 s, release within 0.08 rad
  constexpr float kOvershoot_rad = 0.35F;
  // Wanted 1.5 rad, the robot at 0: it must turn left (positive), and is held until 1.85 rad, not 1.5.
  HeadingTeacher left(parameters);
  left.turn_axis(0.0F, 1.5F, 0.0, true, false, kOvershoot_rad);
  CHECK(left.turn_axis(0.0F, 1.5F, 1.05, true, false, kOvershoot_rad) == parameters.deflection);
  CHECK(left.turn_axis(1.5F, 1.5F, 1.10, true, false, kOvershoot_rad) == parameters.deflection);  // on the heading: on
  CHECK(left.turn_axis(1.7F, 1.5F, 1.15, true, false, kOvershoot_rad) == parameters.deflection);
  CHECK(left.turn_axis(1.8F, 1.5F, 1.20, true, false, kOvershoot_rad) == 0.0F);  // within 0.08 of 1.85: released
  CHECK(left.corrections() == 1);
  // Wanted 4.0 rad, the robot at 5.0: it turns right (negative), and is held until 3.65 rad.
  HeadingTeacher right(parameters);
  right.turn_axis(5.0F, 4.0F, 0.0, true, false, kOvershoot_rad);
  CHECK(right.turn_axis(5.0F, 4.0F, 1.05, true, false, kOvershoot_rad) == -parameters.deflection);
  CHECK(right.turn_axis(3.8F, 4.0F, 1.10, true, false, kOvershoot_rad) == -parameters.deflection);
  CHECK(right.turn_axis(3.68F, 4.0F, 1.15, true, false, kOvershoot_rad) == 0.0F);
  // The overshoot is the one latched at the start: a later value does not move the aim.
  HeadingTeacher latched(parameters);
  latched.turn_axis(0.0F, 1.5F, 0.0);
  CHECK(latched.turn_axis(0.0F, 1.5F, 1.05) == parameters.deflection);  // started without one
  CHECK(latched.turn_axis(1.48F, 1.5F, 1.10, true, false, kOvershoot_rad) == 0.0F);
}

TEST_CASE("standing still: within 3 cm for 3 s, and moving on starts the count again") {
  StandingStill still;
  CHECK_FALSE(still.update({1.0F, 1.0F, 0.0F}, 0.0));
  CHECK_FALSE(still.update({1.02F, 1.0F, 2.0F}, 2.9));  // turning in place is standing still too
  CHECK(still.update({1.02F, 1.01F, 2.0F}, 3.0));
  CHECK_FALSE(still.update({1.1F, 1.0F, 2.0F}, 3.1));  // 10 cm away: moved
  CHECK_FALSE(still.update({1.1F, 1.0F, 2.0F}, 6.0));
  CHECK(still.update({1.1F, 1.0F, 2.0F}, 6.2));
}
