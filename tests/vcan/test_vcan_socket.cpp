// The SocketCAN behaviour hal/can's transport relies on, checked on the VM's vcan0 and vcan1 (tests/vcan/vm):
// delivery between raw sockets, CAN_RAW_FILTER, error frames through CAN_RAW_ERR_FILTER, CAN FD at MTU 72 and
// separate buses. On a kernel without CAN every test fails at socket(); none can pass without a working bus.
#include <linux/can.h>
#include <linux/can/error.h>

#include <algorithm>
#include <array>

#include <catch2/catch.hpp>

#include "tests/vcan/raw_can_socket.hpp"

using leash::vcan_test::classic_frame;
using leash::vcan_test::RawCanSocket;
using leash::vcan_test::ReceivedFrame;

namespace {

// Generous: the VM emulates its CPU (TCG), and a frame that is coming arrives within microseconds anyway.
constexpr int kReceiveTimeout_ms = 2000;

constexpr std::array<unsigned char, 4> kPayload{0xDE, 0xAD, 0xBE, 0xEF};

ReceivedFrame require_frame(RawCanSocket& socket) {
  const std::optional<ReceivedFrame> received = socket.receive(kReceiveTimeout_ms);
  REQUIRE(received.has_value());
  return *received;
}

}  // namespace

TEST_CASE("vcan: a classic frame sent on one raw socket arrives on another with its id, length and data") {
  RawCanSocket sender("vcan0");
  RawCanSocket receiver("vcan0");
  sender.send(classic_frame(0x123, kPayload));

  const ReceivedFrame received = require_frame(receiver);
  CHECK(received.size_bytes == CAN_MTU);
  CHECK(received.frame.can_id == 0x123U);
  REQUIRE(received.frame.len == kPayload.size());
  CHECK(std::equal(kPayload.begin(), kPayload.end(), received.frame.data));
  CHECK(receiver.nothing_queued());
  // CAN_RAW_RECV_OWN_MSGS is off by default: a driver does not read back what it sent.
  CHECK(sender.nothing_queued());
}

TEST_CASE("vcan: CAN_RAW_FILTER passes the ids of one ODrive node and drops other nodes, extended and RTR frames") {
  RawCanSocket sender("vcan0");
  RawCanSocket receiver("vcan0");
  // ODrive CAN Simple: id = node_id << 5 | cmd_id. Node 1 owns 0x020..0x03F. The flags in the mask make the
  // filter reject an extended or remote frame whose low 11 bits happen to match.
  const std::array<can_filter, 1> node_1{{{0x020, 0x7E0 | CAN_EFF_FLAG | CAN_RTR_FLAG}}};
  receiver.set_filters(node_1);

  sender.send(classic_frame(0x041, kPayload));                 // node 2's encoder estimates
  sender.send(classic_frame(0x021 | CAN_EFF_FLAG, kPayload));  // extended id, same low bits
  sender.send(classic_frame(0x021 | CAN_RTR_FLAG, {}));        // remote request for node 1's heartbeat
  sender.send(classic_frame(0x021, kPayload));                 // node 1's heartbeat

  const ReceivedFrame received = require_frame(receiver);
  CHECK(received.frame.can_id == 0x021U);
  CHECK(receiver.nothing_queued());
}

TEST_CASE("vcan: CAN_RAW_ERR_FILTER is set and read back, and only a socket that set it receives error frames") {
  RawCanSocket injector("vcan0");
  RawCanSocket watching("vcan0");
  RawCanSocket not_watching("vcan0");
  CHECK(not_watching.error_mask() == 0U);
  const can_err_mask_t mask = CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED;
  watching.set_error_mask(mask);
  CHECK(watching.error_mask() == mask);

  // What a controller reports when it goes bus-off (as can-utils' canerrsim injects it on vcan).
  injector.send(classic_frame(CAN_ERR_FLAG | CAN_ERR_BUSOFF, std::array<unsigned char, CAN_ERR_DLC>{}));
  injector.send(classic_frame(0x123, kPayload));

  const ReceivedFrame error = require_frame(watching);
  CHECK((error.frame.can_id & CAN_ERR_FLAG) != 0U);
  CHECK((error.frame.can_id & CAN_ERR_MASK) == CAN_ERR_BUSOFF);
  CHECK(error.frame.len == CAN_ERR_DLC);
  CHECK(require_frame(watching).frame.can_id == 0x123U);

  const ReceivedFrame first_seen = require_frame(not_watching);
  CHECK(first_seen.frame.can_id == 0x123U);
  CHECK(not_watching.nothing_queued());
}

TEST_CASE("vcan: a 64-byte CAN FD frame passes at MTU 72 to a socket with CAN_RAW_FD_FRAMES") {
  RawCanSocket sender("vcan0");
  RawCanSocket receiver("vcan0");
  sender.enable_fd_frames();
  receiver.enable_fd_frames();
  canfd_frame frame{};
  frame.can_id = 0x1F5;
  frame.len = CANFD_MAX_DLEN;
  frame.flags = CANFD_BRS;
  for (unsigned char index = 0; index < CANFD_MAX_DLEN; ++index) {
    frame.data[index] = static_cast<unsigned char>(index * 3U);
  }
  sender.send(frame);

  const ReceivedFrame received = require_frame(receiver);
  CHECK(received.size_bytes == CANFD_MTU);
  CHECK(received.frame.can_id == 0x1F5U);
  CHECK(received.frame.len == CANFD_MAX_DLEN);
  CHECK((received.frame.flags & CANFD_BRS) != 0);
  CHECK(std::equal(frame.data, frame.data + CANFD_MAX_DLEN, received.frame.data));
}

TEST_CASE("vcan: vcan0 and vcan1 are separate buses") {
  RawCanSocket sender_0("vcan0");
  RawCanSocket sender_1("vcan1");
  RawCanSocket receiver_1("vcan1");
  sender_0.send(classic_frame(0x123, kPayload));
  sender_1.send(classic_frame(0x456, kPayload));

  // Both frames were sent from one thread on the guest's one CPU, 0x123 first: had it crossed over to vcan1, it
  // would be queued before 0x456.
  CHECK(require_frame(receiver_1).frame.can_id == 0x456U);
  CHECK(receiver_1.nothing_queued());
}
