// Frame ids from node ids (hal/can/codec/node_ids.hpp): ODrive's (node_id << 5) | message_id for every node.
#include <catch2/catch.hpp>

#include "hal/can/codec/node_ids.hpp"

using namespace leash::hal::can;

TEST_CASE("Node ids: a frame id is the node id above the five message id bits") {
  CHECK(frame_id(0, 0x09) == 0x009);
  CHECK(frame_id(1, 0x0D) == 0x02D);
  CHECK(frame_id(8, 0x05) == 0x105);
  CHECK(frame_id(63, 0x1F) == 0x7FF);
  CHECK(node_id_of(0x02D) == 1);
  CHECK(message_id_of(0x02D) == 0x0D);
  CHECK(node_id_of(0x105) == 8);
  CHECK(message_id_of(0x105) == 0x05);
}

TEST_CASE("Node ids: the defaults are left 0, right 1, IO node 8, and valid") {
  const CanNodeIds ids;
  CHECK(ids.left_axis == 0);
  CHECK(ids.right_axis == 1);
  CHECK(ids.io_node == 8);
  CHECK(valid(ids));
}

TEST_CASE("Node ids: two devices on one id, or an id above 63, are invalid") {
  CHECK_FALSE(valid(CanNodeIds{.left_axis = 3, .right_axis = 3, .io_node = 8}));
  CHECK_FALSE(valid(CanNodeIds{.left_axis = 0, .right_axis = 1, .io_node = 1}));
  CHECK_FALSE(valid(CanNodeIds{.left_axis = 8, .right_axis = 1, .io_node = 8}));
  CHECK_FALSE(valid(CanNodeIds{.left_axis = 0, .right_axis = 64, .io_node = 8}));
  CHECK(valid(CanNodeIds{.left_axis = 5, .right_axis = 6, .io_node = 63}));
}
