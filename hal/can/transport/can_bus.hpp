#pragma once
// What a driver sees of the bus: send a frame before a deadline, learn whether the controller is bus-off, and
// subscribe to the frame ids it reads. SocketCanTransport implements it on a raw socket; unit tests use a fake.

#include <cstdint>

#include "hal/can/codec/can_frame.hpp"
#include "hal/can/codec/codec_result.hpp"

namespace leash::hal::can {

/// A driver's receive side. The transport calls it from poll() with every frame of a subscribed id.
class CanReceiver {
 public:
  virtual ~CanReceiver() = default;
  /// The bus keeps a pointer to a subscribed receiver, so a receiver never moves.
  CanReceiver(const CanReceiver&) = delete;
  CanReceiver& operator=(const CanReceiver&) = delete;

  /// Takes one frame that arrived at now_s (the clock of poll()). Returns none when the frame was used, or why it was
  /// not (wrong_length, out_of_range, not_finite, wrong_id for a frame the receiver does not read), so the transport
  /// counts it. Never throws.
  virtual CodecError receive(const CanFrame& frame, double now_s) noexcept = 0;

 protected:
  CanReceiver() = default;
};

class CanBus {
 public:
  virtual ~CanBus() = default;

  /// Hands `frame` to the bus; it must be on the wire before deadline_s (poll()'s clock) or it is dropped and counted.
  /// Returns false when it was dropped at once (queue full, bus-off past the deadline, a write error). Never blocks.
  virtual bool send(const CanFrame& frame, double deadline_s) noexcept = 0;

  /// True between a bus-off error frame and the controller's restart.
  virtual bool bus_off() const noexcept = 0;

  /// Routes frames with this id to `receiver`, which must outlive the bus. False when the table is full or the id is
  /// taken. Set-up time only, not the real-time path.
  virtual bool subscribe(std::uint32_t frame_id, CanReceiver& receiver) noexcept = 0;
};

}  // namespace leash::hal::can
