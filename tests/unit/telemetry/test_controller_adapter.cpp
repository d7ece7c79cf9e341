#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "host/telemetry/controller_adapter.hpp"

using namespace leash;
using namespace leash::telemetry;

namespace {

NavigatorState state_at(double time_s, bool interaction) {
  NavigatorState state;
  state.time_s = time_s;
  state.interaction = interaction;
  return state;
}

}  // namespace

TEST_CASE("The adapter copies the model state, sensors and the command's body motion") {
  NavigatorState state;
  state.heading_rad = 0.5F;
  state.raw_winner = 2;
  state.raw_winner_activity = 0.9F;
  state.competition = {1, 0.7F, -1.25F};
  state.interaction = true;
  state.obstacle_ahead = true;
  state.gripper = GripperWidthClass::big_object;
  state.evaluation.action = {0.4F, 0.1F, 0.6F};
  state.evaluation.wrong_winner = 1;
  state.evaluation.any_wrong = true;
  state.evaluation.context.active = 7;
  state.evaluation.context.recognised = 6;
  state.inhibited_in_active = 4;
  state.evaluation.new_correction = true;
  state.evaluation.vigilance = 0.3F;
  state.counters.place_cells = 3;
  state.counters.contexts = 8;
  state.counters.contexts_full = 2;
  state.motion = {0.2F, -0.4F};
  const std::vector<float> activities{0.1F, 0.2F, 0.9F, 0.5F};
  SensorSnapshot snapshot;
  snapshot.time_s = 12.5;
  snapshot.ultrasonic_range_m = {1.5F, 12.4, SampleStatus::ok};
  snapshot.joystick.status = SampleStatus::ok;
  snapshot.joystick.value.connected = true;
  snapshot.joystick.value.axes = {0.25F, -1.0F, 0.0F, 0.5F};
  snapshot.joystick.value.buttons = 0b101U;
  ControllerCommand command;
  const DriveGeometry drive;  // r 0.035 m, track 0.20 m
  command.wheels = {10.0F, 20.0F};

  StreamSample sample;
  fill_stream_sample(state, activities, 3, snapshot, command, drive, sample);

  CHECK(sample.time_s == 12.5);
  CHECK(sample.model.place_cell_count == 3);
  CHECK(sample.model.place_cell_activities[2] == 0.9F);
  CHECK(sample.model.place_cell_activities[3] == 0.0F);  // beyond the recruited cells
  CHECK(sample.model.raw_winner == 2);
  CHECK(sample.model.winner == 1);
  CHECK(sample.model.theta_d_rad == -1.25F);
  CHECK(sample.model.active_context == 7);
  CHECK(sample.model.recognised_context == 6);
  CHECK(sample.model.active_context_inhibits == 4);
  CHECK(sample.model.gripper == 2);
  CHECK(sample.model.wrong_action == 0.6F);
  CHECK(sample.model.vigilance == 0.3F);
  CHECK(sample.model.interaction);
  CHECK(sample.model.new_correction);
  CHECK(sample.counts.place_cells == 3);
  CHECK(sample.counts.contexts == 8);
  CHECK(sample.counts.contexts_full == 2);
  CHECK(sample.range_m == 1.5F);
  CHECK(sample.joystick_axes[3] == 0.5F);
  CHECK(sample.joystick_buttons == 0b101U);
  // v = r (l + r) / 2 = 0.035 * 15; w = r (r - l) / track = 0.035 * 10 / 0.2
  CHECK(sample.command_forward_mps == Approx(0.525F));
  CHECK(sample.command_turn_radps == Approx(1.75F));
  CHECK_FALSE(sample.has_true_pose);
}

TEST_CASE("A range sample that is not ok becomes NaN, a disconnected joystick zero axes") {
  SensorSnapshot snapshot;
  snapshot.ultrasonic_range_m = {1.5F, 0.0, SampleStatus::fault};
  snapshot.joystick.status = SampleStatus::ok;
  snapshot.joystick.value.axes = {1.0F, 1.0F, 1.0F, 1.0F};
  snapshot.joystick.value.buttons = 1U;
  snapshot.joystick.value.connected = false;
  StreamSample sample;
  fill_stream_sample(NavigatorState{}, std::span<const float>{}, 5, snapshot, ControllerCommand{}, DriveGeometry{},
                     sample);
  CHECK(std::isnan(sample.range_m));
  CHECK(sample.joystick_axes[0] == 0.0F);
  CHECK(sample.joystick_buttons == 0U);
  CHECK(sample.model.place_cell_count == 0);  // no activities given: none claimed
}

TEST_CASE("The event detector reports recruitments and correction phases once each") {
  EventDetector detector;
  CHECK(detector.detect(state_at(0.0, false)).count == 0);

  NavigatorState start = state_at(0.05, true);
  start.evaluation.context.recruited = true;
  start.evaluation.context.active = 4;
  start.recruited_place_cell = 9;
  start.raw_winner = 3;
  StepEvents events = detector.detect(start);
  REQUIRE(events.count == 3);
  CHECK(events.events[0].kind == EventKind::correction_started);
  CHECK(events.events[0].index == 1);
  CHECK(events.events[1].kind == EventKind::context_recruited);
  CHECK(events.events[1].index == 4);
  CHECK(events.events[1].raw_winner == 3);
  CHECK(events.events[2].kind == EventKind::place_cell_recruited);
  CHECK(events.events[2].index == 9);
  CHECK(events.events[2].active_context == 4);

  // The same state again (a safety stop ran no navigator step): nothing new.
  CHECK(detector.detect(start).count == 0);
  CHECK(detector.detect(state_at(0.10, true)).count == 0);

  events = detector.detect(state_at(0.15, false));
  REQUIRE(events.count == 1);
  CHECK(events.events[0].kind == EventKind::correction_ended);
  CHECK(events.events[0].index == 1);
  CHECK(events.events[0].time_s == 0.15);

  events = detector.detect(state_at(0.20, true));
  REQUIRE(events.count == 1);
  CHECK(events.events[0].index == 2);
}
