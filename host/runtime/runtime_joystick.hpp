#pragma once
// The teacher's joystick the config names: the backend's own (the IO node's on CAN, the unplugged in-memory one)
// or a host gamepad through evdev, which then replaces it in the RobotIo.

#include <memory>
#include <string>

#include "hal/clock.hpp"
#include "hal/joystick.hpp"
#include "hal/linux/evdev_joystick.hpp"
#include "host/runtime/runtime_config.hpp"

namespace leash::runtime {

class RuntimeJoystick {
 public:
  /// `backend_joystick` is used unless the config asks for evdev; both must outlive this.
  RuntimeJoystick(const JoystickConfig& config, const hal::Clock& clock, hal::Joystick& backend_joystick)
      : evdev_(config.source == JoystickSource::evdev
                   ? std::make_unique<hal::EvdevJoystick>(config.device, clock, config.evdev)
                   : nullptr),
        joystick_(evdev_ ? static_cast<hal::Joystick&>(*evdev_) : backend_joystick) {}

  /// Opens the gamepad when there is one; empty on success, else "joystick DEVICE: why".
  std::string open() { return evdev_ ? evdev_->open() : std::string(); }
  hal::Joystick& joystick() noexcept { return joystick_; }

 private:
  std::unique_ptr<hal::EvdevJoystick> evdev_;
  hal::Joystick& joystick_;
};

}  // namespace leash::runtime
