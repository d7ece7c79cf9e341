// The frame id -> driver table: one subscriber per id, every frame counted by its outcome, the nodes for the filter.
#include <array>

#include <catch2/catch.hpp>

#include "hal/can/transport/frame_dispatcher.hpp"

using leash::hal::can::CanFrame;
using leash::hal::can::CanReceiver;
using leash::hal::can::CodecError;
using leash::hal::can::FrameDispatcher;
using leash::hal::can::RxCounters;

namespace {

class ScriptedReceiver final : public CanReceiver {
 public:
  CodecError answer = CodecError::none;
  int frames = 0;
  double last_s = -1.0;

  CodecError receive(const CanFrame&, double now_s) noexcept override {
    ++frames;
    last_s = now_s;
    return answer;
  }
};

CanFrame frame_with_id(std::uint32_t id) {
  CanFrame frame;
  frame.id = id;
  return frame;
}

}  // namespace

TEST_CASE("FrameDispatcher hands a frame to its subscriber with the time and counts the outcome") {
  FrameDispatcher dispatcher;
  ScriptedReceiver receiver;
  REQUIRE(dispatcher.subscribe(0x105, receiver));
  RxCounters counters;

  dispatcher.dispatch(frame_with_id(0x105), 2.5, counters);
  CHECK(receiver.frames == 1);
  CHECK(receiver.last_s == 2.5);
  receiver.answer = CodecError::wrong_length;
  dispatcher.dispatch(frame_with_id(0x105), 2.6, counters);
  receiver.answer = CodecError::out_of_range;
  dispatcher.dispatch(frame_with_id(0x105), 2.7, counters);
  receiver.answer = CodecError::not_finite;
  dispatcher.dispatch(frame_with_id(0x105), 2.8, counters);
  dispatcher.dispatch(frame_with_id(0x11F), 2.9, counters);

  CHECK(counters.frames == 5);
  CHECK(counters.dispatched == 1);
  CHECK(counters.wrong_length == 1);
  CHECK(counters.decode_errors == 2);
  CHECK(counters.unknown_id == 1);
  CHECK(receiver.frames == 4);
}

TEST_CASE("FrameDispatcher refuses a taken id, an id beyond 11 bits and subscriptions past its capacity") {
  FrameDispatcher dispatcher;
  ScriptedReceiver receiver;
  CHECK(dispatcher.subscribe(0x001, receiver));
  CHECK_FALSE(dispatcher.subscribe(0x001, receiver));
  CHECK_FALSE(dispatcher.subscribe(0x800, receiver));
  for (std::uint32_t id = 2; id <= FrameDispatcher::kMaxSubscriptions; ++id) CHECK(dispatcher.subscribe(id, receiver));
  CHECK_FALSE(dispatcher.subscribe(0x7FF, receiver));
}

TEST_CASE("FrameDispatcher lists each subscribed node once, in subscription order") {
  FrameDispatcher dispatcher;
  ScriptedReceiver receiver;
  dispatcher.subscribe(0x109, receiver);  // node 8
  dispatcher.subscribe(0x001, receiver);  // node 0
  dispatcher.subscribe(0x105, receiver);  // node 8 again
  dispatcher.subscribe(0x029, receiver);  // node 1
  std::array<std::uint8_t, FrameDispatcher::kMaxSubscriptions> nodes{};
  REQUIRE(dispatcher.nodes(nodes) == 3);
  CHECK(nodes[0] == 8);
  CHECK(nodes[1] == 0);
  CHECK(nodes[2] == 1);
}
