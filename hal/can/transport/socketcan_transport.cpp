#include "hal/can/transport/socketcan_transport.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

#include "hal/can/codec/node_ids.hpp"
#include "hal/can/transport/error_frames.hpp"

namespace leash::hal::can {
namespace {

/// One node's ids: the node bits must match, and the flags in the mask keep out extended and remote frames whose low
/// 11 bits happen to match.
constexpr canid_t kNodeMask = 0x7E0U | CAN_EFF_FLAG | CAN_RTR_FLAG;

bool transient(int error) noexcept {
  return error == EAGAIN || error == EWOULDBLOCK || error == ENOBUFS || error == ENETDOWN;
}

}  // namespace

SocketCanTransport::~SocketCanTransport() {
  if (descriptor_ >= 0) close(descriptor_);
}

OpenResult SocketCanTransport::open(const char* interface_name) {
  if (descriptor_ >= 0) return {OpenError::already_open, 0, "the transport is already open"};
  int descriptor = -1;
  if (OpenResult bound = open_bound_can_socket(interface_name, descriptor); !bound.ok()) return bound;
  const auto give_up = [descriptor](OpenError error, const std::string& what) {
    OpenResult result = open_failure(error, what);
    close(descriptor);
    return result;
  };
  const can_err_mask_t error_mask = parameters_.error_mask;
  if (setsockopt(descriptor, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &error_mask, sizeof(error_mask)) != 0) {
    return give_up(OpenError::option_failed, "setsockopt(CAN_RAW_ERR_FILTER)");
  }
  const int on = 1;
  if (setsockopt(descriptor, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof(on)) != 0) {
    return give_up(OpenError::option_failed, "setsockopt(SO_RXQ_OVFL)");
  }
  descriptor_ = descriptor;
  if (!apply_filters()) {
    descriptor_ = -1;
    return give_up(OpenError::option_failed, "setsockopt(CAN_RAW_FILTER)");
  }
  return {};
}

bool SocketCanTransport::subscribe(std::uint32_t frame_id, CanReceiver& receiver) noexcept {
  if (!dispatcher_.subscribe(frame_id, receiver)) return false;
  return descriptor_ < 0 || apply_filters();
}

bool SocketCanTransport::apply_filters() noexcept {
  std::array<std::uint8_t, FrameDispatcher::kMaxSubscriptions> nodes{};
  const std::size_t count = dispatcher_.nodes(nodes);
  std::array<can_filter, FrameDispatcher::kMaxSubscriptions> filters{};
  for (std::size_t i = 0; i < count; ++i) filters[i] = {frame_id(nodes[i], 0), kNodeMask};
  // No subscription: an empty filter list, which lets no data frame through (error frames still come).
  return setsockopt(descriptor_, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                    static_cast<socklen_t>(count * sizeof(can_filter))) == 0;
}

bool SocketCanTransport::send(const CanFrame& frame, double deadline_s) noexcept {
  if (descriptor_ < 0) {
    ++counters_.tx.errors;
    return false;
  }
  // Frames leave in the order given: while any wait, a new one waits behind them.
  if (tx_queue_.size() == 0 && !bus_off_) {
    switch (write(frame)) {
      case WriteResult::written: ++counters_.tx.sent; return true;
      case WriteResult::failed: ++counters_.tx.errors; return false;
      case WriteResult::retry: break;
    }
  }
  return tx_queue_.push(frame, deadline_s, counters_.tx);
}

WriteResult SocketCanTransport::write(const CanFrame& frame) noexcept {
  if (bus_off_) return WriteResult::retry;
  const can_frame raw = to_raw_frame(frame);
  const ssize_t written = ::write(descriptor_, &raw, sizeof(raw));
  if (written == static_cast<ssize_t>(sizeof(raw))) return WriteResult::written;
  return written < 0 && transient(errno) ? WriteResult::retry : WriteResult::failed;
}

void SocketCanTransport::poll(double now_s) noexcept {
  if (descriptor_ < 0) return;
  tx_queue_.flush(now_s, [this](const CanFrame& frame) { return write(frame); }, counters_.tx);
  read_frames(now_s);
}

void SocketCanTransport::read_frames(double now_s) noexcept {
  for (int i = 0; i < parameters_.max_frames_per_poll; ++i) {
    can_frame raw{};
    iovec vector{&raw, sizeof(raw)};
    alignas(cmsghdr) std::array<char, CMSG_SPACE(sizeof(std::uint32_t))> control{};
    msghdr message{};
    message.msg_iov = &vector;
    message.msg_iovlen = 1;
    message.msg_control = control.data();
    message.msg_controllen = control.size();
    const ssize_t received = recvmsg(descriptor_, &message, MSG_DONTWAIT);
    if (received < 0) {
      if (errno != EAGAIN && errno != EWOULDBLOCK) ++counters_.rx.read_errors;
      return;
    }
    for (cmsghdr* header = CMSG_FIRSTHDR(&message); header != nullptr; header = CMSG_NXTHDR(&message, header)) {
      if (header->cmsg_level == SOL_SOCKET && header->cmsg_type == SO_RXQ_OVFL) {
        std::uint32_t dropped = 0;
        std::memcpy(&dropped, CMSG_DATA(header), sizeof(dropped));
        counters_.rx.kernel_dropped = dropped;
      }
    }
    if (received != static_cast<ssize_t>(sizeof(raw))) {
      ++counters_.rx.read_errors;
      continue;
    }
    if ((raw.can_id & CAN_ERR_FLAG) != 0U) {
      count_error_frame(raw.can_id & CAN_ERR_MASK, counters_.bus, bus_off_);
      continue;
    }
    CanFrame frame;
    frame.id = raw.can_id & CAN_SFF_MASK;
    frame.dlc = std::min<std::uint8_t>(raw.len, CAN_MAX_DLEN);
    std::copy_n(raw.data, frame.dlc, frame.data.begin());
    if ((raw.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG)) != 0U) {
      ++counters_.rx.frames;
      ++counters_.rx.unknown_id;
      continue;
    }
    dispatcher_.dispatch(frame, now_s, counters_.rx);
  }
}

}  // namespace leash::hal::can
