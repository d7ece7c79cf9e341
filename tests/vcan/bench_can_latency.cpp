// The time from a frame written on vcan to the driver's sample, inside the VM (it needs SocketCAN): a raw socket
// writes a Compass frame, leash's transport is polled at once and the driver's frame count goes up. Two ways to
// wait: polling in a loop (the control loop polls once per step, so in the robot the step adds up to 50 ms on top)
// and blocking in poll(2) on the transport's socket in a second thread (a receive thread). Prints median, p99, max.
// Under TCG these are an emulated CPU's numbers, slower than hardware; docs/can/drivers.md notes them.
#include <linux/can.h>
#include <poll.h>

#include <atomic>
#include <cstdio>
#include <span>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "hal/can/codec/io_node_messages.hpp"
#include "hal/can/drivers/can_compass.hpp"
#include "hal/can/transport/socketcan_transport.hpp"
#include "hal/linux/monotonic_clock.hpp"
#include "tests/support/percentiles.hpp"
#include "tests/vcan/can_rig.hpp"
#include "tests/vcan/raw_can_socket.hpp"

namespace can = leash::hal::can;
namespace io = leash::hal::can::io_node;

namespace {

constexpr int kSamples = 2000;
constexpr double kWait_s = 1.0;

can_frame compass_frame(std::uint8_t counter) {
  const can::Encoded encoded =
      io::encode(8, io::Compass{.heading_rad = 2.0F, .status = io::DeviceStatus::ok, .counter = counter});
  REQUIRE(encoded.ok());
  return leash::vcan_test::classic_frame(encoded.frame.id,
                                         std::span<const unsigned char>(encoded.frame.data.data(), 8));
}

void print(const char* what, std::vector<double>& latencies_s) {
  const leash::test::Percentiles p = leash::test::percentiles(latencies_s);
  std::printf("bench_can_latency %s: median %.1f us, p99 %.1f us, max %.1f us over %zu frames\n", what,
              p.median * 1e6, p.p99 * 1e6, p.max * 1e6, latencies_s.size());
}

}  // namespace

TEST_CASE("bench: frame on vcan to the driver's sample, polling in a loop") {
  leash::hal::MonotonicClock clock;
  can::SocketCanTransport bus;
  can::CanCompass compass(bus, clock);
  REQUIRE(bus.open("vcan0").ok());
  leash::vcan_test::RawCanSocket sender("vcan0");
  std::vector<double> latencies_s;
  latencies_s.reserve(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    const std::uint64_t before = compass.device().watch().frames();
    const can_frame frame = compass_frame(static_cast<std::uint8_t>(i));
    const double written_s = clock.now_s();
    sender.send(frame);
    double now_s = written_s;
    while (compass.device().watch().frames() == before && now_s - written_s < kWait_s) {
      now_s = clock.now_s();
      bus.poll(now_s);
    }
    REQUIRE(compass.device().watch().frames() == before + 1);
    latencies_s.push_back(clock.now_s() - written_s);
  }
  CHECK(compass.read().ok());
  CHECK(compass.device().watch().lost_frames() == 0);
  print("polling", latencies_s);
}

TEST_CASE("bench: frame on vcan to the driver's sample, a receive thread blocked in poll(2)") {
  leash::hal::MonotonicClock clock;
  can::SocketCanTransport bus;
  can::CanCompass compass(bus, clock);
  REQUIRE(bus.open("vcan0").ok());
  leash::vcan_test::RawCanSocket sender("vcan0");
  std::atomic<double> sample_s{0.0};
  std::atomic<bool> stop{false};
  std::thread receiver([&] {
    pollfd descriptor{bus.descriptor(), POLLIN, 0};
    while (!stop.load()) {
      if (::poll(&descriptor, 1, 100) > 0) {  // bounded: the loop checks stop at least every 100 ms
        bus.poll(clock.now_s());
        sample_s.store(compass.read().stamp_s);
      }
    }
  });
  std::vector<double> latencies_s;
  latencies_s.reserve(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    const double written_s = clock.now_s();
    sender.send(compass_frame(static_cast<std::uint8_t>(i)));
    while (sample_s.load() < written_s && clock.now_s() - written_s < kWait_s) std::this_thread::yield();
    if (sample_s.load() < written_s) break;
    latencies_s.push_back(sample_s.load() - written_s);
  }
  stop.store(true);
  receiver.join();
  REQUIRE(latencies_s.size() == static_cast<std::size_t>(kSamples));
  print("receive thread", latencies_s);
}
