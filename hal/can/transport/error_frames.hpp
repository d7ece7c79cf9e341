#pragma once
// Reading SocketCAN error frames (CAN_ERR_FLAG set in the id, the classes as bits of the id; linux/can/error.h):
// which classes a frame reports, and whether the controller went bus-off or restarted.

#include <cstdint>

#include "hal/can/transport/transport_counters.hpp"

namespace leash::hal::can {

/// Counts one error frame by its id's class bits. Bus-off sets `bus_off` (and counts an event when it was clear), a
/// restart clears it; a frame reporting both is a bus-off after the restart. Classes beyond ErrorClass are counted
/// in error_frames only.
void count_error_frame(std::uint32_t can_id, BusCounters& counters, bool& bus_off) noexcept;

}  // namespace leash::hal::can
