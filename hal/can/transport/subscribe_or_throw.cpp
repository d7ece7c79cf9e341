#include "hal/can/transport/subscribe_or_throw.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "hal/can/codec/node_ids.hpp"

namespace leash::hal::can {

void subscribe_or_throw(CanBus& bus, std::uint8_t node_id, const MessageLayout& message, CanReceiver& receiver) {
  if (node_id > kMaxNodeId) throw std::runtime_error("CAN node id " + std::to_string(node_id) + " is above 63");
  const std::uint32_t id = frame_id(node_id, message.message_id);
  if (!bus.subscribe(id, receiver)) {
    char hex[8];
    std::snprintf(hex, sizeof(hex), "0x%03X", static_cast<unsigned>(id));
    throw std::runtime_error(std::string("cannot subscribe to CAN frame ") + hex + " (" + std::string(message.name) +
                             "): the id is taken or the table is full");
  }
}

}  // namespace leash::hal::can
