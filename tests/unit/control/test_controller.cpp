// The control step: safety, pan sweep, teacher primacy, gripper buttons, obstacle slowing, couple orientation.
#include <algorithm>
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>

#include "firmware/control/controller.hpp"
#include "firmware/control/pan_sweep.hpp"
#include "tests/support/controller_rig.hpp"
#include "tests/support/small_capacity.hpp"

using namespace leash;
using Catch::Matchers::WithinAbs;

namespace {
struct RigCapacity {
  static constexpr std::size_t place_cells = 16;
  static constexpr std::size_t landmark_prototypes = 256;
  static constexpr std::size_t contexts = 16;
  static constexpr std::size_t landmarks_per_panorama = 96;
  static constexpr std::size_t landmarks_per_place = 32;
};
using RigController = Controller<RigCapacity>;

bool wheels_stopped(const ControllerCommand& command) {
  return command.wheels.left_radps == 0.0F && command.wheels.right_radps == 0.0F;
}
}  // namespace

TEST_CASE("heading control: omega = K sin(theta_d - theta), clipped, and speed falls to zero near obstacles") {
  const HeadingControlParameters parameters;  // gain 1.5, clip 0.6, cruise 0.15, slow 0.6, stop 0.2
  CHECK_THAT(heading_turn_rate(0.3F, 0.0F, parameters), WithinAbs(1.5 * std::sin(0.3), 1e-6));
  CHECK_THAT(heading_turn_rate(0.5F, 0.0F, parameters), WithinAbs(0.6, 1e-6));
  CHECK_THAT(heading_turn_rate(-2.0F, 0.0F, parameters), WithinAbs(-0.6, 1e-6));
  CHECK_THAT(heading_turn_rate(0.1F, kTwoPi - 0.1F, parameters), WithinAbs(1.5 * std::sin(0.2), 1e-5));
  CHECK_THAT(obstacle_limited_speed(2.0F, parameters), WithinAbs(0.15, 1e-6));
  CHECK_THAT(obstacle_limited_speed(0.4F, parameters), WithinAbs(0.075, 1e-6));
  CHECK(obstacle_limited_speed(0.1F, parameters) == 0.0F);
}

TEST_CASE("heading control: past the clip's far end a turn-around goes at the clip, keeping its side") {
  HeadingControlParameters parameters;  // gain 1.5, clip 0.6: the sin law falls below the clip beyond 2.73 rad
  REQUIRE(parameters.full_rate_turn_around);
  const float beyond_rad = kPi - 0.2F;  // 1.5 sin(pi - 0.2) = 0.298 rad/s, half the clip
  SECTION("more than a quarter turn away is turning around") {
    CHECK(turning_around(beyond_rad, 0.0F, parameters));
    CHECK(turning_around(1.6F, 0.0F, parameters));
    CHECK_FALSE(turning_around(1.5F, 0.0F, parameters));
    CHECK_FALSE(turning_around(0.1F, kTwoPi - 0.1F, parameters));
  }
  SECTION("from a standstill or a slow turn, on the error's side") {
    CHECK_THAT(heading_turn_rate(beyond_rad, 0.0F, parameters), WithinAbs(0.6, 1e-6));
    CHECK_THAT(heading_turn_rate(-beyond_rad, 0.0F, parameters), WithinAbs(-0.6, 1e-6));
    CHECK_THAT(heading_turn_rate(-beyond_rad, 0.0F, parameters, 0.05F), WithinAbs(-0.6, 1e-6));
    CHECK(heading_turn_rate(kPi, 0.0F, parameters) != 0.0F);
  }
  SECTION("a turn already at the clip keeps its side, though the error has wrapped to the other") {
    CHECK_THAT(heading_turn_rate(beyond_rad, 0.0F, parameters, -0.6F), WithinAbs(-0.6, 1e-6));
    CHECK_THAT(heading_turn_rate(-beyond_rad, 0.0F, parameters, 0.6F), WithinAbs(0.6, 1e-6));
  }
  SECTION("within the clip's range the sin law is unchanged, whichever way the robot turned before") {
    CHECK_THAT(heading_turn_rate(2.0F, 0.0F, parameters, -0.6F), WithinAbs(0.6, 1e-6));
    CHECK_THAT(heading_turn_rate(0.3F, 0.0F, parameters, -0.6F), WithinAbs(1.5 * std::sin(0.3), 1e-6));
  }
  SECTION("off: the sin law all the way round, 0 at pi") {
    parameters.full_rate_turn_around = false;
    CHECK_FALSE(turning_around(beyond_rad, 0.0F, parameters));
    CHECK_THAT(heading_turn_rate(beyond_rad, 0.0F, parameters, -0.6F), WithinAbs(1.5 * std::sin(0.2), 1e-5));
    CHECK_THAT(heading_turn_rate(kPi, 0.0F, parameters), WithinAbs(0.0, 1e-5));
  }
}

TEST_CASE("drive kinematics: body motion to wheel speeds, scaled together at the wheel limit") {
  const DriveGeometry geometry;  // r = 0.035 m, track 0.2 m, max 12 rad/s
  const WheelCommand straight = wheel_command({0.14F, 0.0F}, geometry);
  CHECK_THAT(straight.left_radps, WithinAbs(4.0, 1e-5));
  CHECK_THAT(straight.right_radps, WithinAbs(4.0, 1e-5));
  const WheelCommand turning = wheel_command({0.0F, 0.7F}, geometry);
  CHECK_THAT(turning.left_radps, WithinAbs(-2.0, 1e-5));
  CHECK_THAT(turning.right_radps, WithinAbs(2.0, 1e-5));
  const WheelCommand saturated = wheel_command({0.7F, 0.7F}, geometry);  // 18 and 22 rad/s wanted
  CHECK_THAT(saturated.right_radps, WithinAbs(12.0, 1e-4));
  CHECK_THAT(saturated.left_radps, WithinAbs(12.0 * 18.0 / 22.0, 1e-4));
}

TEST_CASE("the pan sweep goes back and forth and completes a panorama every K shots") {
  PanSweepParameters parameters;
  parameters.angle_count = 3;
  parameters.azimuths_rad = {-1.0F, 0.0F, 1.0F};
  PanSweep sweep(parameters);
  sweep.align(0.0F);
  // Each panorama is one pass over the three angles; the next pass starts on the angle the last one ended on.
  const float expected[] = {-1.0F, 0.0F, 1.0F, 1.0F, 0.0F, -1.0F, -1.0F};
  int panoramas = 0;
  for (float angle : expected) {
    sweep.align(0.0F);
    CHECK_THAT(sweep.target_rad(), WithinAbs(angle, 1e-6));
    CHECK_FALSE(sweep.wants({nullptr, angle + 0.1F}, {angle + 0.1F, false}));  // not there yet
    CHECK_FALSE(sweep.wants({nullptr, angle}, {angle, true}));                 // still moving
    CHECK(sweep.wants({nullptr, angle}, {angle, false}));
    if (sweep.advance()) ++panoramas;
  }
  CHECK(panoramas == 2);
}

TEST_CASE("the pan sweep aims at the same compass azimuths whatever the heading, and keeps a started pass") {
  const PanSweepParameters parameters;  // six azimuths, 60 degrees apart, from 0
  for (const float heading_rad : {0.0F, 0.5F, 2.0F, 4.4F}) {
    PanSweep sweep(parameters);
    sweep.align(heading_rad);
    std::array<float, 6> azimuths_rad{};
    for (float& azimuth_rad : azimuths_rad) {
      azimuth_rad = leash::wrap_to_two_pi(heading_rad + sweep.target_rad());
      sweep.advance();
    }
    std::sort(azimuths_rad.begin(), azimuths_rad.end());
    for (std::size_t k = 0; k < azimuths_rad.size(); ++k) {
      // Behind the robot, beyond the 170 degree travel, a shot comes from the end stop: at most 10 degrees off.
      const float wanted_rad = parameters.azimuths_rad[k];
      const float off_rad = std::fabs(leash::wrap_to_pi(azimuths_rad[k] - wanted_rad));
      CHECK(off_rad <= 0.1746F);
      if (std::fabs(leash::wrap_to_pi(wanted_rad - heading_rad)) < parameters.travel_limit_rad) CHECK(off_rad < 1e-5F);
    }
  }
  // Heading 0.5 rad: pan angles -0.5 - 2 pi / 3 and so on, ascending; once the first is shot, a turn of the robot
  // does not move the rest of the pass.
  PanSweep sweep(parameters);
  sweep.align(0.5F);
  CHECK_THAT(sweep.target_rad(), WithinAbs(leash::wrap_to_pi(4.1887902F - 0.5F), 1e-5));
  sweep.advance();
  const float second_rad = sweep.target_rad();
  sweep.align(1.5F);
  CHECK(sweep.target_rad() == second_rad);
}

TEST_CASE("a range sensor too close to measure blocks forward motion but lets the teacher turn the robot") {
  auto controller = std::make_unique<RigController>();
  leash::test::ControllerRig rig;
  ControllerCommand command;
  for (int i = 0; i < 10; ++i) command = controller->step(rig.respond(command, 0, 0.0F));
  REQUIRE(command.wheels.left_radps + command.wheels.right_radps > 0.1F);  // driving forward
  SECTION("out of range: closer than the minimum") {
    for (int i = 0; i < 5; ++i) {
      SensorSnapshot snapshot = rig.respond(command, 0, 1.0F);
      snapshot.ultrasonic_range_m.status = SampleStatus::out_of_range;
      command = controller->step(snapshot);
    }
  }
  SECTION("a value that is not a number") {
    for (int i = 0; i < 5; ++i) {
      SensorSnapshot snapshot = rig.respond(command, 0, 1.0F);
      snapshot.ultrasonic_range_m.value = std::numeric_limits<float>::quiet_NaN();
      command = controller->step(snapshot);
    }
  }
  CHECK(command.safety_stop == SafetyStop::none);
  CHECK(command.blocked_ahead);
  CHECK_THAT(command.wheels.left_radps + command.wheels.right_radps, WithinAbs(0.0, 1e-5));  // no forward speed
  CHECK(command.wheels.right_radps > 1.0F);  // turning left, as the joystick says
}

TEST_CASE("a required sensor stale, faulted, old or not finite stops the wheels and says which and why") {
  auto controller = std::make_unique<RigController>();
  leash::test::ControllerRig rig;
  ControllerCommand command;
  for (int i = 0; i < 10; ++i) command = controller->step(rig.respond(command, 0, 0.0F));
  REQUIRE(command.safety_stop == SafetyStop::none);
  REQUIRE_FALSE(wheels_stopped(command));

  SensorSnapshot snapshot = rig.respond(command, 0, 0.0F);
  SECTION("compass stale") {
    snapshot.compass_heading_rad.status = SampleStatus::stale;
    command = controller->step(snapshot);
    CHECK(command.safety_stop == SafetyStop::compass);
    CHECK(command.safety_stop_status == static_cast<std::uint8_t>(SampleStatus::stale));
  }
  SECTION("ultrasonic faulted") {
    snapshot.ultrasonic_range_m.status = SampleStatus::fault;
    command = controller->step(snapshot);
    CHECK(command.safety_stop == SafetyStop::ultrasonic);
    CHECK(command.safety_stop_status == static_cast<std::uint8_t>(SampleStatus::fault));
  }
  SECTION("wheels faulted") {
    snapshot.wheels.status = SampleStatus::fault;
    command = controller->step(snapshot);
    CHECK(command.safety_stop == SafetyStop::wheels);
    CHECK(command.safety_stop_status == static_cast<std::uint8_t>(SampleStatus::fault));
  }
  SECTION("pan servo sample too old") {
    snapshot.pan_servo.stamp_s = snapshot.time_s - 1.0;
    command = controller->step(snapshot);
    CHECK(command.safety_stop == SafetyStop::pan_servo);
    CHECK(command.safety_stop_status == static_cast<std::uint8_t>(SampleStatus::stale));
  }
  SECTION("camera silent for longer than its timeout") {
    for (int i = 0; i < 30; ++i) {
      snapshot = rig.respond(command, 0, 0.0F);
      snapshot.camera.status = SampleStatus::stale;
      command = controller->step(snapshot);
    }
    CHECK(command.safety_stop == SafetyStop::camera);
  }
  CHECK(wheels_stopped(command));
  // The sensor comes back: the robot drives again.
  for (int i = 0; i < 3; ++i) command = controller->step(rig.respond(command, 0, 0.0F));
  CHECK(command.safety_stop == SafetyStop::none);
  CHECK_FALSE(wheels_stopped(command));
}

TEST_CASE("the teacher is primary: a deflected joystick sets the turn rate") {
  auto controller = std::make_unique<RigController>();
  leash::test::ControllerRig rig;
  ControllerCommand command;
  for (int i = 0; i < 12; ++i) command = controller->step(rig.respond(command, 0, 0.0F));
  command = controller->step(rig.respond(command, 0, 0.5F));
  const ControllerParameters parameters;
  const float turn_radps = (command.wheels.right_radps - command.wheels.left_radps) * parameters.drive.wheel_radius_m /
                           parameters.drive.track_width_m;
  CHECK_THAT(turn_radps, WithinAbs(0.5 * parameters.teaching.max_turn_rate_radps, 1e-4));
  CHECK(controller->navigator().state().interaction);
  // Inside the dead zone, not an interaction.
  command = controller->step(rig.respond(command, 0, 0.1F));
  CHECK_FALSE(controller->navigator().state().interaction);
}

TEST_CASE("an obstacle ahead slows the robot to a stop") {
  auto controller = std::make_unique<RigController>();
  leash::test::ControllerRig rig;
  ControllerCommand command;
  rig.range_m = 0.15F;
  for (int i = 0; i < 5; ++i) command = controller->step(rig.respond(command, 0, 0.0F));
  CHECK(command.wheels.left_radps + command.wheels.right_radps == 0.0F);
}

TEST_CASE("gripper buttons act once per press") {
  auto controller = std::make_unique<RigController>();
  leash::test::ControllerRig rig;
  ControllerCommand command;
  const ControllerParameters parameters;
  rig.buttons = 1U << parameters.teaching.close_big_button;
  command = controller->step(rig.respond(command, 0, 0.0F));
  CHECK(command.gripper.action == GripperAction::close_big);
  CHECK(command.gripper.width_m == parameters.gripper.big_object_width_m);
  command = controller->step(rig.respond(command, 0, 0.0F));  // still held
  CHECK(command.gripper.action == GripperAction::hold_current);
  rig.buttons = 0;
  command = controller->step(rig.respond(command, 0, 0.0F));
  rig.buttons = 1U << parameters.teaching.open_button;
  command = controller->step(rig.respond(command, 0, 0.0F));
  CHECK(command.gripper.action == GripperAction::open);
}

TEST_CASE("the gripper state changes only once the jaws are at rest, so closing on a small object never reads big") {
  const GripperParameters parameters;  // open 0.10 m, big 0.06 m, small 0.03 m; settle 0.2 s within 2 mm
  GripperClass gripper;
  double time_s = 0.0;
  float width_m = parameters.open_width_m;
  for (; time_s < 1.0; time_s += 0.05) CHECK(gripper.update(time_s, width_m, parameters) == GripperWidthClass::open);
  // Jaws closing at 0.1 m/s, through the big object's width, onto the small object.
  bool read_big = false;
  for (; width_m > parameters.small_object_width_m; time_s += 0.05) {
    width_m = std::max(parameters.small_object_width_m, width_m - 0.005F);
    read_big = read_big || gripper.update(time_s, width_m, parameters) == GripperWidthClass::big_object;
  }
  CHECK_FALSE(read_big);
  CHECK(gripper.value() == GripperWidthClass::open);  // just arrived: not settled yet
  const double arrived_s = time_s;
  for (; time_s < arrived_s + 0.15; time_s += 0.05) gripper.update(time_s, width_m, parameters);
  CHECK(gripper.value() == GripperWidthClass::open);
  for (; time_s < arrived_s + 0.3; time_s += 0.05) gripper.update(time_s, width_m, parameters);
  CHECK(gripper.value() == GripperWidthClass::small_object);
  // A width that is not a number changes nothing.
  CHECK(gripper.update(time_s + 1.0, std::numeric_limits<float>::quiet_NaN(), parameters) == GripperWidthClass::small_object);
}

TEST_CASE("images become a panorama, and a couple recruited while teaching keeps the heading the phase ends on") {
  auto controller = std::make_unique<RigController>();
  leash::test::ControllerRig rig;
  ControllerCommand command;
  command = controller->step(rig.respond(command, 0, 0.0F));  // the servo receives its first target
  int panoramas = 0;
  for (int i = 0; i < 12; ++i) {  // 6 pan angles, every frame accepted: 2 panoramas
    command = controller->step(rig.respond(command, 0, 0.0F));
    if (controller->navigator().state().panorama_updated) ++panoramas;
  }
  CHECK(panoramas == 2);
  CHECK(controller->navigator().network().place_cells.size() == 0);

  // The teacher turns the robot: with no place cell yet, the correction recruits one, pending (and, as the turn
  // moves the azimuths, maybe more).
  for (int i = 0; i < 10; ++i) command = controller->step(rig.respond(command, 0, 0.8F));
  const auto& network = controller->navigator().network();
  REQUIRE(network.place_cells.size() >= 1);
  for (std::size_t i = 0; i < network.place_cells.size(); ++i) CHECK(network.couples.pending(i));
  CHECK(network.landmarks.size() >= PlaceCellParameters{}.min_landmarks_per_place);
  command = controller->step(rig.respond(command, 0, 0.0F));  // released
  for (std::size_t i = 0; i < network.place_cells.size(); ++i) {
    CHECK_FALSE(network.couples.pending(i));
    // The heading as the controller estimates it: the odometry's trapezoid misses half a step's turn when the
    // rig's ideal motors start turning (0.02 rad), and the compass has pulled it back a little since.
    CHECK(network.couples.orientation_rad(i) == controller->navigator().state().heading_rad);
    CHECK_THAT(network.couples.orientation_rad(i), WithinAbs(rig.heading_rad(), 0.02));
  }
  // And one of them now leads the robot.
  command = controller->step(rig.respond(command, 0, 0.0F));
  CHECK(controller->navigator().state().competition.winner != kNone);
}

TEST_CASE("GS read as the jaws move (settle 0 s, the paper's GS): closing on a small object reads big on the way") {
  GripperParameters parameters;
  parameters.settle_s = 0.0F;
  GripperClass gripper;
  double time_s = 0.0;
  float width_m = parameters.open_width_m;
  CHECK(gripper.update(time_s, width_m, parameters) == GripperWidthClass::open);
  bool read_big = false;
  for (; width_m > parameters.small_object_width_m; time_s += 0.05) {
    width_m = std::max(parameters.small_object_width_m, width_m - 0.005F);
    const GripperWidthClass read = gripper.update(time_s, width_m, parameters);
    read_big = read_big || read == GripperWidthClass::big_object;
  }
  CHECK(read_big);
  CHECK(gripper.value() == GripperWidthClass::small_object);  // at once, no settling
}
