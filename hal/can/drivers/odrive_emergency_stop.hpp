#pragma once
// Stopping the wheels from another thread than the control loop's. The runtime's watchdog acts when the loop has
// stalled, so it can neither wait for the loop's next bus poll to send nor touch the loop's wheel driver (its axis
// state and the transport's TX ring belong to the loop thread). This sender has a raw socket of its own on the same
// interface and its frames encoded once at set-up, so send() is four write(2) calls: safe from any thread, no
// allocation, no lock.
//
// The frames, for each axis: Set_Input_Vel 0 (the axis decelerates under its own control), then Set_Axis_State
// IDLE (the motor is no longer driven), the same stop CanWheelMotors::stop() sends. The loop's own driver does
// not know the watchdog stopped the axes: the runtime latches loop_stalled in its supervisor and re-arms the
// motors only on an operator's reset.

#include <array>
#include <atomic>
#include <cstdint>

#include "hal/can/codec/can_frame.hpp"
#include "hal/can/codec/node_ids.hpp"
#include "hal/can/transport/bound_can_socket.hpp"

namespace leash::hal::can {

class OdriveEmergencyStop {
 public:
  OdriveEmergencyStop() = default;
  ~OdriveEmergencyStop();
  OdriveEmergencyStop(const OdriveEmergencyStop&) = delete;
  OdriveEmergencyStop& operator=(const OdriveEmergencyStop&) = delete;

  /// Opens the socket (it receives nothing: no filter) and encodes the frames for the two axes of `ids`.
  OpenResult open(const char* interface_name, const CanNodeIds& ids);
  bool is_open() const noexcept { return descriptor_ >= 0; }

  /// Any thread: writes the stop frames now. True when every one reached the socket; a frame the socket refused
  /// (a full queue, the interface down) is counted in failures().
  bool send() noexcept;

  std::uint64_t sends() const noexcept { return sends_.load(); }
  std::uint64_t failures() const noexcept { return failures_.load(); }

 private:
  static constexpr std::size_t kFrames = 4;
  int descriptor_ = -1;
  std::array<can_frame, kFrames> frames_{};
  std::atomic<std::uint64_t> sends_{0};
  std::atomic<std::uint64_t> failures_{0};
};

}  // namespace leash::hal::can
