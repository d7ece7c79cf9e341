#include "hal/linux/evdev_joystick.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <utility>

namespace leash::hal {

EvdevDecoder::EvdevDecoder(const EvdevJoystickParameters& parameters, const input_absinfo& turn_range)
    : parameters_(parameters), range_(turn_range) {}

void EvdevDecoder::apply(const input_event& event) noexcept {
  if (event.type == EV_ABS && event.code == parameters_.turn_axis_code) {
    const double centre = 0.5 * (static_cast<double>(range_.minimum) + static_cast<double>(range_.maximum));
    const double half = 0.5 * (static_cast<double>(range_.maximum) - static_cast<double>(range_.minimum));
    const double offset = static_cast<double>(event.value) - centre;
    double axis = 0.0;
    if (half > 0.0 && std::abs(offset) > static_cast<double>(range_.flat)) axis = std::clamp(offset / half, -1.0, 1.0);
    if (parameters_.invert_turn) axis = -axis;
    state_.axes[JoystickState::kTurnAxis] = static_cast<float>(axis);
  } else if (event.type == EV_KEY) {
    for (std::size_t button = 0; button < parameters_.button_codes.size(); ++button) {
      if (event.code != parameters_.button_codes[button]) continue;
      const std::uint32_t bit = 1U << button;
      state_.buttons = event.value != 0 ? (state_.buttons | bit) : (state_.buttons & ~bit);
    }
  }
}

EvdevJoystick::EvdevJoystick(std::string device, const Clock& clock, const EvdevJoystickParameters& parameters)
    : device_(std::move(device)), clock_(clock), parameters_(parameters), decoder_(parameters, input_absinfo{}) {}

EvdevJoystick::~EvdevJoystick() { close_device(); }

void EvdevJoystick::close_device() noexcept {
  if (descriptor_ >= 0) ::close(descriptor_);
  descriptor_ = -1;
}

std::string EvdevJoystick::try_open() {
  struct stat status {};
  if (::stat(device_.c_str(), &status) != 0) return "joystick " + device_ + ": no such device";
  const int descriptor = ::open(device_.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (descriptor < 0) return "joystick " + device_ + ": " + std::strerror(errno);
  int version = 0;
  if (::ioctl(descriptor, EVIOCGVERSION, &version) != 0) {
    ::close(descriptor);
    return "joystick " + device_ + ": not an input device";
  }
  input_absinfo range{};
  if (::ioctl(descriptor, EVIOCGABS(parameters_.turn_axis_code), &range) != 0 || range.maximum <= range.minimum) {
    ::close(descriptor);
    return "joystick " + device_ + ": has no absolute axis " + std::to_string(parameters_.turn_axis_code);
  }
  descriptor_ = descriptor;
  closed_status_ = SampleStatus::ok;
  decoder_ = EvdevDecoder(parameters_, range);
  return {};
}

std::string EvdevJoystick::open() { return try_open(); }

Sample<JoystickState> EvdevJoystick::read() noexcept {
  const double now_s = clock_.now_s();
  if (descriptor_ < 0) {
    if (now_s - closed_at_s_ >= parameters_.reopen_after_s) {
      closed_at_s_ = now_s;
      try {
        try_open();
      } catch (...) {  // the message could not be built: still closed, looked for again later
      }
    }
    // Unplugged: ok with connected = false; after a read error: fault, until it opens again.
    if (descriptor_ < 0) return {JoystickState{}, now_s, closed_status_};
  }
  input_event events[64];
  while (true) {
    const ssize_t got = ::read(descriptor_, events, sizeof events);
    if (got < 0) {
      if (errno == EAGAIN || errno == EINTR) break;
      closed_status_ = errno == ENODEV ? SampleStatus::ok : SampleStatus::fault;
      close_device();
      closed_at_s_ = now_s;
      return {JoystickState{}, now_s, closed_status_};
    }
    if (got == 0) break;
    for (std::size_t i = 0; i < static_cast<std::size_t>(got) / sizeof(input_event); ++i) decoder_.apply(events[i]);
  }
  JoystickState state = decoder_.state();
  state.connected = true;
  return {state, now_s, SampleStatus::ok};
}

}  // namespace leash::hal
