// Staleness after two periods and lost frames from the rolling counter.
#include <catch2/catch.hpp>

#include "hal/can/codec/io_node_layouts.hpp"
#include "hal/can/drivers/periodic_frame_watch.hpp"

using leash::hal::can::PeriodicFrameWatch;
namespace layouts = leash::hal::can::io_node::layouts;

TEST_CASE("PeriodicFrameWatch is stale before the first frame and after two periods without one") {
  PeriodicFrameWatch watch(layouts::kCompass);  // 20 ms
  CHECK(watch.timeout_s() == Approx(0.040));
  CHECK(watch.stale(0.0));
  watch.arrived(1.0);
  CHECK_FALSE(watch.stale(1.039));
  CHECK(watch.stale(1.041));
  watch.arrived(1.05);
  CHECK_FALSE(watch.stale(1.06));
}

TEST_CASE("PeriodicFrameWatch counts skipped counters as lost frames, across the wrap, and repeats") {
  PeriodicFrameWatch watch(layouts::kJoystick);
  watch.arrived(0.00, 253);
  watch.arrived(0.02, 254);
  CHECK(watch.lost_frames() == 0);
  watch.arrived(0.06, 0);  // 255 is missing
  CHECK(watch.lost_frames() == 1);
  watch.arrived(0.08, 0);
  CHECK(watch.repeated_frames() == 1);
  watch.arrived(0.10, 4);  // 1, 2 and 3 are missing
  CHECK(watch.lost_frames() == 4);
  CHECK(watch.frames() == 5);
}
