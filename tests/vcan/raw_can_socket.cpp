#include "tests/vcan/raw_can_socket.hpp"

#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>

#include <catch2/catch.hpp>

namespace leash::vcan_test {
namespace {

void require_success(bool succeeded, const std::string& call) {
  if (!succeeded) {
    FAIL(call << ": " << std::strerror(errno));
  }
}

}  // namespace

RawCanSocket::RawCanSocket(const char* interface_name)
    : descriptor_(socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW)) {
  require_success(descriptor_ >= 0, "socket(PF_CAN, SOCK_RAW, CAN_RAW)");
  const unsigned int index = if_nametoindex(interface_name);
  require_success(index != 0, std::string("if_nametoindex(") + interface_name + ")");
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  require_success(bind(descriptor_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0,
                  std::string("bind to ") + interface_name);
}

RawCanSocket::~RawCanSocket() {
  if (descriptor_ >= 0) {
    close(descriptor_);
  }
}

void RawCanSocket::set_filters(std::span<const can_filter> filters) {
  require_success(setsockopt(descriptor_, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                             static_cast<socklen_t>(filters.size_bytes())) == 0,
                  "setsockopt(CAN_RAW_FILTER)");
}

void RawCanSocket::set_error_mask(can_err_mask_t mask) {
  require_success(setsockopt(descriptor_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &mask, sizeof(mask)) == 0,
                  "setsockopt(CAN_RAW_ERR_FILTER)");
}

can_err_mask_t RawCanSocket::error_mask() const {
  can_err_mask_t mask = 0;
  socklen_t size = sizeof(mask);
  require_success(getsockopt(descriptor_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &mask, &size) == 0,
                  "getsockopt(CAN_RAW_ERR_FILTER)");
  return mask;
}

void RawCanSocket::enable_fd_frames() {
  const int enabled = 1;
  require_success(setsockopt(descriptor_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &enabled, sizeof(enabled)) == 0,
                  "setsockopt(CAN_RAW_FD_FRAMES)");
}

void RawCanSocket::send(const can_frame& frame) {
  require_success(write(descriptor_, &frame, CAN_MTU) == static_cast<ssize_t>(CAN_MTU), "write(can_frame)");
}

void RawCanSocket::send(const canfd_frame& frame) {
  require_success(write(descriptor_, &frame, CANFD_MTU) == static_cast<ssize_t>(CANFD_MTU),
                  "write(canfd_frame)");
}

std::optional<ReceivedFrame> RawCanSocket::receive(int timeout_ms) {
  pollfd readable{descriptor_, POLLIN, 0};
  const int ready = poll(&readable, 1, timeout_ms);
  require_success(ready >= 0, "poll");
  if (ready == 0) {
    return std::nullopt;
  }
  ReceivedFrame received;
  const ssize_t size = read(descriptor_, &received.frame, sizeof(received.frame));
  require_success(size > 0, "read");
  received.size_bytes = static_cast<std::size_t>(size);
  return received;
}

bool RawCanSocket::nothing_queued() {
  canfd_frame frame{};
  const ssize_t size = recv(descriptor_, &frame, sizeof(frame), MSG_DONTWAIT);
  if (size < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
    return true;
  }
  require_success(size >= 0, "recv");
  return false;
}

can_frame classic_frame(canid_t id, std::span<const unsigned char> data) {
  if (data.size() > CAN_MAX_DLEN) {
    FAIL("a classic frame carries at most " << CAN_MAX_DLEN << " bytes, not " << data.size());
  }
  can_frame frame{};
  frame.can_id = id;
  frame.len = static_cast<unsigned char>(data.size());
  std::copy(data.begin(), data.end(), frame.data);
  return frame;
}

}  // namespace leash::vcan_test
