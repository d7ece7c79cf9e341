#include "hal/can/transport/error_frames.hpp"

#include <linux/can/error.h>

namespace leash::hal::can {
namespace {

static_assert(CAN_ERR_TX_TIMEOUT == 1U << static_cast<unsigned>(ErrorClass::tx_timeout));
static_assert(CAN_ERR_BUSOFF == 1U << static_cast<unsigned>(ErrorClass::bus_off));
static_assert(CAN_ERR_RESTARTED == 1U << static_cast<unsigned>(ErrorClass::restarted));

}  // namespace

void count_error_frame(std::uint32_t can_id, BusCounters& counters, bool& bus_off) noexcept {
  ++counters.error_frames;
  for (std::size_t bit = 0; bit < kErrorClassCount; ++bit) {
    if ((can_id >> bit) & 1U) ++counters.by_class[bit];
  }
  if ((can_id & CAN_ERR_RESTARTED) != 0U) {
    if (bus_off) ++counters.restarts;
    bus_off = false;
  }
  if ((can_id & CAN_ERR_BUSOFF) != 0U) {
    if (!bus_off) ++counters.bus_off;
    bus_off = true;
  }
}

const char* to_string(ErrorClass error_class) noexcept {
  switch (error_class) {
    case ErrorClass::tx_timeout: return "tx_timeout";
    case ErrorClass::lost_arbitration: return "lost_arbitration";
    case ErrorClass::controller: return "controller";
    case ErrorClass::protocol: return "protocol";
    case ErrorClass::transceiver: return "transceiver";
    case ErrorClass::no_ack: return "no_ack";
    case ErrorClass::bus_off: return "bus_off";
    case ErrorClass::bus_error: return "bus_error";
    case ErrorClass::restarted: return "restarted";
  }
  return "unknown";
}

}  // namespace leash::hal::can
