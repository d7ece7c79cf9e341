#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "host/telemetry/message_mapping.hpp"

using namespace leash::telemetry;

TEST_CASE("Seconds become builtin_interfaces Time and back") {
  const auto time = to_time(12.25);
  CHECK(time.sec == 12);
  CHECK(time.nanosec == 250000000U);
  CHECK(from_time(time) == Approx(12.25));
  CHECK(to_time(0.9999999999).sec == 1);  // rounding up carries into the seconds
  CHECK(to_time(0.9999999999).nanosec == 0U);
  CHECK(to_time(-3.0).sec == 0);
  CHECK(to_time(std::numeric_limits<double>::quiet_NaN()).nanosec == 0U);
}

TEST_CASE("A stream sample maps to the ROS layouts without copying its sequences") {
  StreamSample sample;
  sample.time_s = 3.5;
  sample.model.place_cell_count = 2;
  sample.model.place_cell_activities[0] = 0.25F;
  sample.model.place_cell_activities[1] = 0.75F;
  sample.model.winner = 1;
  sample.range_m = 0.8F;
  sample.joystick_axes = {0.5F, 0.0F, 0.0F, -0.5F};
  sample.joystick_buttons = 0b10U;
  sample.command_forward_mps = 0.3F;
  sample.command_turn_radps = -0.2F;
  sample.true_x_m = 1.0;
  sample.true_y_m = 2.0;
  sample.true_heading_rad = 0.5;
  sample.counts.place_cells = 2;
  char frame[] = "leash";
  StreamMessages messages;
  map_stream(sample, frame, RangeSensorInfo{}, messages);

  CHECK(messages.model.header.stamp.sec == 3);
  CHECK(messages.model.header.stamp.nanosec == 500000000U);
  CHECK(messages.model.header.frame_id == frame);
  CHECK(messages.model.place_cell_activities._length == 2);
  CHECK(messages.model.place_cell_activities._buffer == sample.model.place_cell_activities.data());
  CHECK(messages.model.winner == 1);
  CHECK(messages.range.range == 0.8F);
  CHECK(messages.range.radiation_type == 0);
  CHECK(messages.joy.axes._length == 4);
  CHECK(messages.joy.axes._buffer[3] == -0.5F);
  CHECK(messages.joy.buttons._length == 8);
  CHECK(messages.joy.buttons._buffer[0] == 0);
  CHECK(messages.joy.buttons._buffer[1] == 1);
  CHECK(messages.command.linear.x == Approx(0.3));
  CHECK(messages.command.angular.z == Approx(-0.2));
  CHECK(messages.true_pose.theta == 0.5);
  CHECK(messages.counts.place_cells == 2);
}

TEST_CASE("A place-cell count beyond the wire bound is cut to the bound") {
  StreamSample sample;
  sample.model.place_cell_count = 1000;
  char frame[] = "f";
  StreamMessages messages;
  map_stream(sample, frame, RangeSensorInfo{}, messages);
  CHECK(messages.model.place_cell_activities._length == kMaxPlaceCells);
  CHECK(messages.model.place_cell_count == 1000);
}
