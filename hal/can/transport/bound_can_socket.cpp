#include "hal/can/transport/bound_can_socket.hpp"

#include <linux/can.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace leash::hal::can {

OpenResult open_failure(OpenError error, const std::string& what) {
  const int saved = errno;
  return {error, saved, what + ": " + std::strerror(saved)};
}

OpenResult open_bound_can_socket(const char* interface_name, int& descriptor) {
  descriptor = -1;
  if (std::strlen(interface_name) >= IFNAMSIZ) {
    return {OpenError::no_such_interface, ENAMETOOLONG, std::string("interface name too long: ") + interface_name};
  }
  const int opened = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (opened < 0) return open_failure(OpenError::socket_failed, "socket(PF_CAN, SOCK_RAW, CAN_RAW)");
  const auto give_up = [opened](OpenError error, const std::string& what) {
    OpenResult result = open_failure(error, what);
    close(opened);
    return result;
  };
  const unsigned int index = if_nametoindex(interface_name);
  if (index == 0) {
    return give_up(OpenError::no_such_interface, std::string("no CAN interface named ") + interface_name + " (if_nametoindex)");
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (bind(opened, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
    return give_up(OpenError::bind_failed, std::string("bind to ") + interface_name);
  }
  descriptor = opened;
  return {};
}

can_frame to_raw_frame(const CanFrame& frame) noexcept {
  can_frame raw{};
  raw.can_id = frame.id & CAN_SFF_MASK;
  raw.len = std::min<std::uint8_t>(frame.dlc, CAN_MAX_DLEN);
  std::copy_n(frame.data.begin(), raw.len, raw.data);
  return raw;
}

}  // namespace leash::hal::can
