#pragma once
// Every frame the transport reads or writes ends in exactly one of these counters, so a drop is always visible.

#include <array>
#include <cstdint>

namespace leash::hal::can {

/// The classes of a SocketCAN error frame, one bit each in its id (linux/can/error.h, CAN_ERR_TX_TIMEOUT ...
/// CAN_ERR_RESTARTED), in bit order.
enum class ErrorClass : std::uint8_t {
  tx_timeout,
  lost_arbitration,
  controller,  ///< controller problems: RX/TX overflow, error warning or passive (data[1])
  protocol,    ///< protocol violations: bit, form, stuff errors (data[2], data[3])
  transceiver,
  no_ack,
  bus_off,
  bus_error,
  restarted,
};
inline constexpr std::size_t kErrorClassCount = 9;

const char* to_string(ErrorClass error_class) noexcept;

struct RxCounters {
  std::uint64_t frames = 0;        ///< data frames read from the socket, every one counted below or dispatched
  std::uint64_t dispatched = 0;    ///< taken by a driver
  std::uint64_t unknown_id = 0;    ///< an id of a node we own that no driver reads; extended or remote frames
  std::uint64_t wrong_length = 0;  ///< a dlc other than the message's
  std::uint64_t decode_errors = 0; ///< a value out of range or not finite
  std::uint64_t read_errors = 0;   ///< read() failed with other than EAGAIN (e.g. ENETDOWN when the link went down)
  /// Frames the kernel dropped because the socket's queue was full (SO_RXQ_OVFL). The kernel reports the count with
  /// each frame it queues, so drops show once the next frame after them is read.
  std::uint64_t kernel_dropped = 0;
};

struct TxCounters {
  std::uint64_t sent = 0;                ///< written to the socket
  std::uint64_t queued = 0;              ///< could not be written at once and waited in the TX ring
  std::uint64_t dropped_deadline = 0;    ///< still unsent at its deadline
  std::uint64_t dropped_queue_full = 0;  ///< the TX ring was full
  std::uint64_t errors = 0;              ///< write() failed for good (not a transient EAGAIN, ENOBUFS, ENETDOWN)
};

struct BusCounters {
  std::uint64_t error_frames = 0;
  std::array<std::uint64_t, kErrorClassCount> by_class{};  ///< indexed by ErrorClass; one frame may set several
  std::uint64_t bus_off = 0;    ///< bus-off events (transitions into bus-off)
  std::uint64_t restarts = 0;   ///< restarts reported by the controller after a bus-off

  std::uint64_t count(ErrorClass error_class) const noexcept {
    return by_class[static_cast<std::size_t>(error_class)];
  }
};

struct TransportCounters {
  RxCounters rx;
  TxCounters tx;
  BusCounters bus;
};

}  // namespace leash::hal::can
