#pragma once
// Every packet on the loopback interface, through a packet socket (needs CAP_NET_RAW, i.e. root, as the tests
// run), read by a thread of its own: for tests that check what DDS puts on the wire. lo carries every DDS test
// of the machine, and a socket read now and then overflowed within half a second (its first version saw 300
// packets and then none), so the thread reads all the time into a large buffer and the kernel's drop count is
// kept: a capture that dropped anything proves nothing.

#include <arpa/inet.h>
#include <linux/if_ether.h>
#include <linux/if_packet.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace leash::test {

class LoopbackCapture {
 public:
  /// Starts counting the packets, and those that contain `needle` anywhere.
  explicit LoopbackCapture(std::vector<std::uint8_t> needle) : needle_(std::move(needle)) {
    fd_ = ::socket(AF_PACKET, SOCK_RAW | SOCK_CLOEXEC, htons(ETH_P_ALL));
    if (fd_ < 0) throw std::runtime_error(std::string("packet socket (needs root): ") + std::strerror(errno));
    const int buffer_bytes = 16 << 20;
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &buffer_bytes, sizeof buffer_bytes);
    sockaddr_ll address{};
    address.sll_family = AF_PACKET;
    address.sll_protocol = htons(ETH_P_ALL);
    address.sll_ifindex = static_cast<int>(::if_nametoindex("lo"));
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
      ::close(fd_);
      throw std::runtime_error(std::string("cannot capture on lo: ") + std::strerror(errno));
    }
    reader_ = std::thread([this] { run(); });
  }
  ~LoopbackCapture() {
    stop();
    ::close(fd_);
  }
  LoopbackCapture(const LoopbackCapture&) = delete;
  LoopbackCapture& operator=(const LoopbackCapture&) = delete;

  /// Reads what is left and stops; the counts are final after it.
  void stop() {
    stopping_ = true;
    if (reader_.joinable()) reader_.join();
  }

  std::uint64_t packets() const { return packets_; }
  std::uint64_t matches() const { return matches_; }
  std::uint64_t drops() const { return drops_; }

 private:
  void run() {
    std::vector<std::uint8_t> packet(65536);
    while (true) {
      const bool last = stopping_;
      pollfd descriptor{fd_, POLLIN, 0};
      while (::poll(&descriptor, 1, last ? 0 : 20) > 0) {
        const ssize_t got = ::recv(fd_, packet.data(), packet.size(), MSG_DONTWAIT);
        if (got <= 0) break;
        ++packets_;
        if (std::search(packet.begin(), packet.begin() + got, needle_.begin(), needle_.end()) != packet.begin() + got) {
          ++matches_;
        }
      }
      tpacket_stats stats{};  // reading them resets them
      socklen_t length = sizeof stats;
      if (::getsockopt(fd_, SOL_PACKET, PACKET_STATISTICS, &stats, &length) == 0) drops_ += stats.tp_drops;
      if (last) return;
    }
  }

  std::vector<std::uint8_t> needle_;
  int fd_ = -1;
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> packets_{0};
  std::atomic<std::uint64_t> matches_{0};
  std::atomic<std::uint64_t> drops_{0};
  std::thread reader_;
};

}  // namespace leash::test
