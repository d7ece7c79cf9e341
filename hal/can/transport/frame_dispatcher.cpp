#include "hal/can/transport/frame_dispatcher.hpp"

#include <algorithm>

#include "hal/can/codec/node_ids.hpp"

namespace leash::hal::can {

bool FrameDispatcher::subscribe(std::uint32_t frame_id, CanReceiver& receiver) noexcept {
  const auto end = subscriptions_.begin() + static_cast<std::ptrdiff_t>(count_);
  const bool taken = std::any_of(subscriptions_.begin(), end, [&](const Subscription& s) {
    return s.frame_id == frame_id;
  });
  if (taken || count_ == kMaxSubscriptions || frame_id > 0x7FFU) return false;
  subscriptions_[count_++] = {frame_id, &receiver};
  return true;
}

void FrameDispatcher::dispatch(const CanFrame& frame, double now_s, RxCounters& counters) const noexcept {
  ++counters.frames;
  const auto end = subscriptions_.begin() + static_cast<std::ptrdiff_t>(count_);
  const auto found = std::find_if(subscriptions_.begin(), end, [&](const Subscription& s) {
    return s.frame_id == frame.id;
  });
  if (found == end) {
    ++counters.unknown_id;
    return;
  }
  switch (found->receiver->receive(frame, now_s)) {
    case CodecError::none: ++counters.dispatched; return;
    case CodecError::wrong_length: ++counters.wrong_length; return;
    case CodecError::out_of_range:
    case CodecError::not_finite: ++counters.decode_errors; return;
    case CodecError::wrong_id:
    case CodecError::invalid_node_id: ++counters.unknown_id; return;
  }
  ++counters.unknown_id;
}

std::size_t FrameDispatcher::nodes(std::span<std::uint8_t, kMaxSubscriptions> nodes) const noexcept {
  std::size_t distinct = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    const std::uint8_t node = node_id_of(subscriptions_[i].frame_id);
    const auto known = nodes.begin() + static_cast<std::ptrdiff_t>(distinct);
    if (std::find(nodes.begin(), known, node) == known) nodes[distinct++] = node;
  }
  return distinct;
}

}  // namespace leash::hal::can
