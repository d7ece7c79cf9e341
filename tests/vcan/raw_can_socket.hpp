#pragma once
// A raw SocketCAN socket for the vcan tests: the test's own view of the bus, independent of hal/can, so a test
// can play the far end or inject frames (error frames included) the driver under test must cope with.
// Every failing system call fails the running test with the call and errno's text.

#include <linux/can.h>

#include <cstddef>
#include <optional>
#include <span>

namespace leash::vcan_test {

/// A frame as read(): classic frames come back in the first CAN_MTU bytes of a canfd_frame.
struct ReceivedFrame {
  canfd_frame frame{};
  std::size_t size_bytes = 0;  ///< CAN_MTU (16) for a classic frame, CANFD_MTU (72) for an FD frame
};

class RawCanSocket {
 public:
  /// Non-blocking raw socket bound to the interface (vcan0 or vcan1 in the VM).
  explicit RawCanSocket(const char* interface_name);
  ~RawCanSocket();
  RawCanSocket(const RawCanSocket&) = delete;
  RawCanSocket& operator=(const RawCanSocket&) = delete;

  void set_filters(std::span<const can_filter> filters);
  void set_error_mask(can_err_mask_t mask);
  [[nodiscard]] can_err_mask_t error_mask() const;
  void enable_fd_frames();

  void send(const can_frame& frame);
  void send(const canfd_frame& frame);

  /// The next frame, waiting at most timeout_ms; nothing when none came in time.
  [[nodiscard]] std::optional<ReceivedFrame> receive(int timeout_ms);

  /// True when no frame is queued right now. Frames from one sender are delivered in the order sent, so once a
  /// later frame was received, an earlier one that is not queued was dropped, with no need to wait for it.
  [[nodiscard]] bool nothing_queued();

 private:
  int descriptor_ = -1;
};

/// A classic data frame; id may carry CAN_EFF_FLAG or CAN_RTR_FLAG.
[[nodiscard]] can_frame classic_frame(canid_t id, std::span<const unsigned char> data);

}  // namespace leash::vcan_test
