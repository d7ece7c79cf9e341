#pragma once
// The SocketCAN transport: one non-blocking raw socket bound to an interface, filtered to the nodes whose frames the
// subscribed drivers read, with error frames on. The real-time API is send() (from the drivers' commands) and poll():
// it sends what waits, drops what is past its deadline, and drains the socket into the drivers. Neither blocks, and
// both use fixed memory.
//
//   SocketCanTransport bus;
//   CanWheelMotors wheels(bus, clock);                 // drivers subscribe their frame ids
//   if (const OpenResult opened = bus.open("can0"); !opened.ok()) die(opened.message);
//   for (;;) { bus.poll(clock.now_s()); io.apply(controller.step(io.read_snapshot())); }

#include <cstdint>
#include <string>

#include "hal/can/transport/bound_can_socket.hpp"
#include "hal/can/transport/can_bus.hpp"
#include "hal/can/transport/frame_dispatcher.hpp"
#include "hal/can/transport/transport_counters.hpp"
#include "hal/can/transport/tx_queue.hpp"

namespace leash::hal::can {

struct SocketCanParameters {
  /// Frames one poll() reads at most, so a flooded bus cannot hold up the control loop; the rest wait for the next
  /// poll (the kernel queues them, and counts what it must drop in rx.kernel_dropped).
  int max_frames_per_poll = 256;
  /// The error classes reported as error frames (CAN_RAW_ERR_FILTER); the default is every class (CAN_ERR_MASK).
  std::uint32_t error_mask = 0x1FFFFFFFU;
};


class SocketCanTransport final : public CanBus {
 public:
  explicit SocketCanTransport(const SocketCanParameters& parameters = {}) noexcept : parameters_(parameters) {}
  ~SocketCanTransport() override;
  SocketCanTransport(const SocketCanTransport&) = delete;
  SocketCanTransport& operator=(const SocketCanTransport&) = delete;

  /// Opens and binds the socket and sets its filters from the subscriptions so far (subscribe() after open() sets
  /// them again). On failure nothing is open, send() drops and counts, poll() does nothing.
  OpenResult open(const char* interface_name);
  bool is_open() const noexcept { return descriptor_ >= 0; }

  /// Sends what waits in the TX ring (dropping frames past their deadline), then reads up to max_frames_per_poll
  /// frames and hands each to its driver, stamped now_s. Never blocks.
  void poll(double now_s) noexcept;

  bool send(const CanFrame& frame, double deadline_s) noexcept override;
  bool bus_off() const noexcept override { return bus_off_; }
  bool subscribe(std::uint32_t frame_id, CanReceiver& receiver) noexcept override;

  const TransportCounters& counters() const noexcept { return counters_; }
  /// The socket, for a runtime that waits for frames in poll(2); -1 when not open.
  int descriptor() const noexcept { return descriptor_; }

 private:
  bool apply_filters() noexcept;
  WriteResult write(const CanFrame& frame) noexcept;
  void read_frames(double now_s) noexcept;

  SocketCanParameters parameters_;
  int descriptor_ = -1;
  bool bus_off_ = false;
  FrameDispatcher dispatcher_;
  TxQueue tx_queue_;
  TransportCounters counters_;
};

}  // namespace leash::hal::can
