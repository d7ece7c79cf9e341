// Error frames by class, bus-off and restart.
#include <linux/can/error.h>

#include <string>

#include <catch2/catch.hpp>

#include "hal/can/transport/error_frames.hpp"

using leash::hal::can::BusCounters;
using leash::hal::can::count_error_frame;
using leash::hal::can::ErrorClass;

TEST_CASE("count_error_frame counts every class a frame reports") {
  BusCounters counters;
  bool bus_off = false;
  count_error_frame(CAN_ERR_CRTL | CAN_ERR_PROT, counters, bus_off);
  count_error_frame(CAN_ERR_ACK, counters, bus_off);
  CHECK(counters.error_frames == 2);
  CHECK(counters.count(ErrorClass::controller) == 1);
  CHECK(counters.count(ErrorClass::protocol) == 1);
  CHECK(counters.count(ErrorClass::no_ack) == 1);
  CHECK(counters.count(ErrorClass::bus_off) == 0);
  CHECK_FALSE(bus_off);
}

TEST_CASE("count_error_frame enters bus-off once per event and leaves it on a restart") {
  BusCounters counters;
  bool bus_off = false;
  count_error_frame(CAN_ERR_BUSOFF, counters, bus_off);
  CHECK(bus_off);
  count_error_frame(CAN_ERR_BUSOFF, counters, bus_off);
  CHECK(counters.bus_off == 1);
  CHECK(counters.count(ErrorClass::bus_off) == 2);
  count_error_frame(CAN_ERR_RESTARTED, counters, bus_off);
  CHECK_FALSE(bus_off);
  CHECK(counters.restarts == 1);
  count_error_frame(CAN_ERR_RESTARTED | CAN_ERR_BUSOFF, counters, bus_off);
  CHECK(bus_off);
  CHECK(counters.bus_off == 2);
}

TEST_CASE("ErrorClass names read like the kernel's") {
  CHECK(std::string(to_string(ErrorClass::bus_off)) == "bus_off");
  CHECK(std::string(to_string(ErrorClass::restarted)) == "restarted");
}
