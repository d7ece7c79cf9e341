#pragma once
// Opening a raw SocketCAN socket bound to one interface: the part every user of the bus shares (the transport,
// and the emergency stop that has a socket of its own). Set-up time only: the message is a string made once.

#include <linux/can.h>

#include <cstdint>
#include <string>

#include "hal/can/codec/can_frame.hpp"

namespace leash::hal::can {

enum class OpenError : std::uint8_t {
  none,
  already_open,
  socket_failed,      ///< socket(PF_CAN): no CAN support in the kernel (can, can-raw modules)
  no_such_interface,  ///< the name is not a network interface
  bind_failed,
  option_failed,      ///< a setsockopt (filters, error mask, overflow counter) was refused
};

/// The outcome of an open.
struct OpenResult {
  OpenError error = OpenError::none;
  int errno_value = 0;
  std::string message;  ///< e.g. "no CAN interface named can7 (if_nametoindex: No such device)"

  bool ok() const noexcept { return error == OpenError::none; }
};

/// `error` with errno's text after `what` (call it right after the failing system call).
OpenResult open_failure(OpenError error, const std::string& what);

/// A non-blocking, close-on-exec CAN_RAW socket bound to `interface_name`, in `descriptor`; on failure nothing is
/// left open and `descriptor` is -1.
OpenResult open_bound_can_socket(const char* interface_name, int& descriptor);

/// A codec frame as the kernel's struct can_frame (standard id, the dlc's bytes).
can_frame to_raw_frame(const CanFrame& frame) noexcept;

}  // namespace leash::hal::can
