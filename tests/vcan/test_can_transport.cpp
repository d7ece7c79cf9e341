// The SocketCAN transport on the VM's vcan: a missing interface, the node filters, unknown ids, wrong lengths and
// out-of-range values counted, error frames by class, bus-off and restart, TX deadlines while the link is down.
#include <linux/can.h>
#include <linux/can/error.h>

#include <array>
#include <cstdlib>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include <catch2/catch.hpp>

#include "hal/can/codec/io_node_messages.hpp"
#include "hal/can/drivers/can_compass.hpp"
#include "hal/can/transport/socketcan_transport.hpp"
#include "hal/linux/monotonic_clock.hpp"
#include "tests/vcan/can_rig.hpp"
#include "tests/vcan/raw_can_socket.hpp"

namespace can = leash::hal::can;
namespace io = leash::hal::can::io_node;
using leash::vcan_test::classic_frame;
using leash::vcan_test::RawCanSocket;
using leash::vcan_test::sleep_s;

namespace {

constexpr double kWait_s = 2.0;  // generous: the VM emulates its CPU; a frame that comes arrives in microseconds

/// Polls the transport until done() or kWait_s.
bool poll_until(can::SocketCanTransport& bus, const leash::hal::Clock& clock, const std::function<bool()>& done) {
  const double start_s = clock.now_s();
  while (clock.now_s() - start_s < kWait_s) {
    bus.poll(clock.now_s());
    if (done()) return true;
    sleep_s(0.0005);
  }
  return false;
}

can_frame raw_of(const can::CanFrame& frame) {
  return classic_frame(frame.id, std::span<const unsigned char>(frame.data.data(), frame.dlc));
}

can_frame compass_frame(std::uint8_t counter) {
  const can::Encoded encoded =
      io::encode(8, io::Compass{.heading_rad = 1.0F, .status = io::DeviceStatus::ok, .counter = counter});
  REQUIRE(encoded.ok());
  return raw_of(encoded.frame);
}

can_frame error_frame(canid_t classes) {
  return classic_frame(CAN_ERR_FLAG | classes, std::array<unsigned char, CAN_ERR_DLC>{});
}

int ip_link(const char* arguments) { return std::system((std::string("timeout 5 ip link set ") + arguments).c_str()); }

}  // namespace

TEST_CASE("transport: a missing interface is a clear error, and the closed transport drops and counts sends") {
  can::SocketCanTransport bus;
  const can::OpenResult opened = bus.open("can7");
  CHECK(opened.error == can::OpenError::no_such_interface);
  CHECK_THAT(opened.message, Catch::Contains("can7"));
  CHECK_FALSE(bus.is_open());
  CHECK_FALSE(bus.send(can::CanFrame{}, 1.0));
  CHECK(bus.counters().tx.errors == 1);
  bus.poll(0.0);
  CHECK(bus.open("an-interface-name-too-long").error == can::OpenError::no_such_interface);
}

TEST_CASE("transport: the filter passes only subscribed nodes, and an unknown id of one is counted, not dispatched") {
  leash::hal::MonotonicClock clock;
  can::SocketCanTransport bus;
  can::CanCompass compass(bus, clock);
  REQUIRE(bus.open("vcan0").ok());
  RawCanSocket sender("vcan0");
  const std::array<unsigned char, 8> payload{};
  sender.send(classic_frame(0x041, payload));                 // node 2: not ours
  sender.send(classic_frame(0x105 | CAN_EFF_FLAG, payload));  // extended id with our low bits
  sender.send(classic_frame(0x105 | CAN_RTR_FLAG, {}));       // remote request
  sender.send(classic_frame(0x11F, payload));                 // node 8, a message id nobody reads
  sender.send(compass_frame(0));

  REQUIRE(poll_until(bus, clock, [&] { return bus.counters().rx.dispatched == 1; }));
  CHECK(bus.counters().rx.frames == 2);
  CHECK(bus.counters().rx.unknown_id == 1);
  CHECK(compass.read().status == leash::SampleStatus::ok);
}

TEST_CASE("transport: a wrong length and an out-of-range value are counted and never read ok") {
  leash::hal::MonotonicClock clock;
  can::SocketCanTransport bus;
  can::CanCompass compass(bus, clock);
  REQUIRE(bus.open("vcan0").ok());
  RawCanSocket sender("vcan0");
  can_frame short_frame = compass_frame(0);
  short_frame.len = 5;
  sender.send(short_frame);
  REQUIRE(poll_until(bus, clock, [&] { return bus.counters().rx.wrong_length == 1; }));
  CHECK(compass.read().status == leash::SampleStatus::stale);

  can_frame beyond = compass_frame(1);
  beyond.data[0] = 0x70;  // raw heading 62832: 2 pi, one step past the range
  beyond.data[1] = 0xF5;
  sender.send(beyond);
  REQUIRE(poll_until(bus, clock, [&] { return bus.counters().rx.decode_errors == 1; }));
  CHECK(compass.read().status == leash::SampleStatus::out_of_range);
  CHECK(compass.device().counters().out_of_range == 1);
  CHECK(bus.counters().rx.dispatched == 0);
}

TEST_CASE("transport: injected error frames are counted by class, and bus-off holds sends until the restart") {
  leash::hal::MonotonicClock clock;
  can::SocketCanTransport bus;
  REQUIRE(bus.open("vcan0").ok());
  RawCanSocket injector("vcan0");
  RawCanSocket listener("vcan0");

  injector.send(error_frame(CAN_ERR_CRTL | CAN_ERR_PROT));
  injector.send(error_frame(CAN_ERR_BUSOFF));
  REQUIRE(poll_until(bus, clock, [&] { return bus.bus_off(); }));
  CHECK(bus.counters().bus.error_frames == 2);
  CHECK(bus.counters().bus.count(can::ErrorClass::controller) == 1);
  CHECK(bus.counters().bus.count(can::ErrorClass::protocol) == 1);
  CHECK(bus.counters().bus.bus_off == 1);

  can::CanFrame held;
  held.id = 0x102;
  held.dlc = 8;
  CHECK(bus.send(held, clock.now_s() + 0.01));
  sleep_s(0.02);
  bus.poll(clock.now_s());
  CHECK(bus.counters().tx.dropped_deadline == 1);
  CHECK(bus.counters().tx.sent == 0);

  injector.send(error_frame(CAN_ERR_RESTARTED));
  REQUIRE(poll_until(bus, clock, [&] { return !bus.bus_off(); }));
  CHECK(bus.counters().bus.restarts == 1);
  held.data[0] = 0x42;
  CHECK(bus.send(held, clock.now_s() + 0.01));
  CHECK(bus.counters().tx.sent == 1);
  const std::optional<leash::vcan_test::ReceivedFrame> received = listener.receive(2000);
  REQUIRE(received.has_value());  // the frame dropped at its deadline never went out: this is the later one
  CHECK(received->frame.can_id == 0x102U);
  CHECK(received->frame.data[0] == 0x42);
}

TEST_CASE("transport: while the link is down a frame waits and is dropped at its deadline, without blocking") {
  leash::hal::MonotonicClock clock;
  can::SocketCanTransport bus;
  REQUIRE(bus.open("vcan1").ok());
  REQUIRE(ip_link("vcan1 down") == 0);
  can::CanFrame frame;
  frame.id = 0x00D;
  frame.dlc = 8;
  const double before_s = clock.now_s();
  CHECK(bus.send(frame, before_s + 0.01));
  CHECK(bus.send(frame, before_s + 0.50));
  const double send_s = clock.now_s() - before_s;
  CHECK(bus.counters().tx.queued == 2);
  sleep_s(0.02);
  bus.poll(clock.now_s());
  CHECK(bus.counters().tx.dropped_deadline == 1);
  REQUIRE(ip_link("vcan1 up") == 0);
  bus.poll(clock.now_s());
  CHECK(bus.counters().tx.sent == 1);
  CHECK(bus.counters().tx.dropped_deadline == 1);
  WARN("two sends on a down link took " << send_s * 1e6 << " us");
}

TEST_CASE("transport: one poll reads at most max_frames_per_poll, and frames the kernel drops are counted") {
  leash::hal::MonotonicClock clock;
  can::SocketCanTransport bus(can::SocketCanParameters{.max_frames_per_poll = 16});
  can::CanCompass compass(bus, clock);
  REQUIRE(bus.open("vcan0").ok());
  RawCanSocket sender("vcan0");
  // Far more than the socket's receive buffer holds (about 200 kB, several hundred frames).
  constexpr int kFlood = 3000;
  for (int i = 0; i < kFlood; ++i) sender.send(compass_frame(static_cast<std::uint8_t>(i)));
  bus.poll(clock.now_s());
  CHECK(bus.counters().rx.frames == 16);
  const double start_s = clock.now_s();
  std::uint64_t frames_before = 0;
  while (frames_before != bus.counters().rx.frames && clock.now_s() - start_s < kWait_s) {
    frames_before = bus.counters().rx.frames;
    bus.poll(clock.now_s());
  }
  CHECK(bus.counters().rx.kernel_dropped == 0);
  // The kernel reports its drop count with each frame it queues (SO_RXQ_OVFL), so the drops show with the next one.
  sender.send(compass_frame(0));
  const std::uint64_t queued = bus.counters().rx.frames;
  REQUIRE(poll_until(bus, clock, [&] { return bus.counters().rx.frames == queued + 1; }));
  const can::RxCounters& rx = bus.counters().rx;
  CHECK(rx.kernel_dropped > 0);
  CHECK(rx.frames + rx.kernel_dropped == kFlood + 1);
  // The 8-bit counter sees a gap only modulo 256, so the driver's lost-frame count can only be a lower bound here.
  CHECK(compass.device().watch().lost_frames() <= rx.kernel_dropped);
  WARN("of " << kFlood << " frames the kernel queued " << rx.frames << " and dropped " << rx.kernel_dropped);
}

