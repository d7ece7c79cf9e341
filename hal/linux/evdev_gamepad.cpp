#include "hal/linux/evdev_gamepad.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace leash::hal {

EvdevGamepad::EvdevGamepad(std::string path, const Clock& clock, const EvdevParameters& parameters)
    : path_(std::move(path)), clock_(clock), parameters_(parameters), decoder_(parameters.mapping) {}

EvdevGamepad::~EvdevGamepad() { close_device(); }

void EvdevGamepad::close_device() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

EvdevGamepad::OpenFailure EvdevGamepad::open_device() noexcept {
  close_device();
  struct stat status {};
  if (::stat(path_.c_str(), &status) != 0) return OpenFailure::missing;
  const int fd = ::open(path_.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    open_errno_ = errno;
    return OpenFailure::system;
  }
  int version = 0;
  const bool is_device = ::ioctl(fd, EVIOCGVERSION, &version) == 0;
  if (!is_device && !parameters_.accept_streams) {
    ::close(fd);
    return OpenFailure::not_input;
  }
  const auto& axes = parameters_.mapping.axes;
  std::array<AbsRange, JoystickState::kAxisCount> ranges{};
  for (std::size_t i = 0; i < axes.size(); ++i) {
    // A pad without this axis never reports it, so the fallback range is as good as any there; without the turn
    // axis, though, it cannot teach.
    input_absinfo info{};
    const bool known = is_device && ::ioctl(fd, EVIOCGABS(axes[i].code), &info) == 0 && info.maximum > info.minimum;
    if (is_device && !known && i == JoystickState::kTurnAxis) {
      ::close(fd);
      return OpenFailure::no_turn_axis;
    }
    ranges[i] = known ? AbsRange{info.minimum, info.maximum, info.flat} : parameters_.fallback_range;
  }
  fd_ = fd;
  is_device_ = is_device;
  failed_ = false;
  partial_bytes_ = 0;
  ++opens_;
  // A new stream: what the decoder held of the old one is void.
  decoder_.reset();
  for (std::size_t i = 0; i < ranges.size(); ++i) decoder_.set_range(static_cast<int>(i), ranges[i]);
  if (is_device_) resync();
  return OpenFailure::none;
}

std::string EvdevGamepad::open() {
  const OpenFailure failure = open_device();
  if (failure != OpenFailure::none) closed_at_s_ = clock_.now_s();
  const std::string prefix = "joystick " + path_ + ": ";
  switch (failure) {
    case OpenFailure::none: return {};
    case OpenFailure::missing: return prefix + "no such device";
    case OpenFailure::system: return prefix + std::strerror(open_errno_);
    case OpenFailure::not_input: return prefix + "not an input device";
    case OpenFailure::no_turn_axis:
      return prefix + "has no absolute axis " + std::to_string(parameters_.mapping.axes[JoystickState::kTurnAxis].code) +
             " (the turn axis)";
  }
  return prefix + "cannot be opened";
}

void EvdevGamepad::resync() noexcept {
  std::array<std::int32_t, JoystickState::kAxisCount> values{};
  const auto& axes = decoder_.mapping().axes;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    input_absinfo info{};
    if (::ioctl(fd_, EVIOCGABS(axes[i].code), &info) == 0) values[i] = info.value;
  }
  unsigned char keys[KEY_MAX / 8 + 1] = {};
  std::uint32_t buttons = 0;
  if (::ioctl(fd_, EVIOCGKEY(sizeof keys), keys) >= 0) {
    const auto& codes = decoder_.mapping().buttons;
    for (std::size_t i = 0; i < codes.size(); ++i) {
      if ((keys[codes[i] / 8] >> (codes[i] % 8)) & 1U) buttons |= 1U << i;
    }
  }
  decoder_.resync(values, buttons);
}

Sample<JoystickState> EvdevGamepad::closed_sample(double now_s) const noexcept {
  if (failed_) return last_;
  // Unplugged or never there: the teacher let go, which is no error (hal/joystick.hpp).
  return {JoystickState{}, now_s, SampleStatus::ok};
}

Sample<JoystickState> EvdevGamepad::read() noexcept {
  const double now_s = clock_.now_s();
  if (fd_ < 0) {
    if (now_s - closed_at_s_ < parameters_.reopen_after_s) return closed_sample(now_s);
    closed_at_s_ = now_s;
    if (open_device() != OpenFailure::none) return closed_sample(now_s);
  }
  unsigned char buffer[64 * sizeof(input_event)];
  while (true) {
    std::memcpy(buffer, partial_, partial_bytes_);
    const ssize_t got = ::read(fd_, buffer + partial_bytes_, sizeof buffer - partial_bytes_);
    if (got < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN) break;
      if (errno != ENODEV) {
        ++read_errors_;
        failed_ = true;
        last_.status = SampleStatus::fault;
      }
      close_device();
      closed_at_s_ = now_s;
      return closed_sample(now_s);
    }
    if (got == 0) break;  // end of a pipe or file: no more events for now
    const std::size_t bytes = partial_bytes_ + static_cast<std::size_t>(got);
    const std::size_t whole = bytes / sizeof(input_event);
    for (std::size_t i = 0; i < whole; ++i) {
      input_event event{};
      std::memcpy(&event, buffer + i * sizeof(input_event), sizeof event);
      ++events_;
      decoder_.apply(event);
    }
    partial_bytes_ = bytes - whole * sizeof(input_event);
    std::memcpy(partial_, buffer + whole * sizeof(input_event), partial_bytes_);
  }
  if (decoder_.needs_resync() && is_device_) resync();
  last_ = {decoder_.state(), now_s, SampleStatus::ok};
  last_.value.connected = true;
  return last_;
}

EvdevCounters EvdevGamepad::counters() const {
  return {events_, decoder_.reports(), decoder_.drops(), read_errors_, opens_};
}

}  // namespace leash::hal
