#include "hal/linux/evdev_gamepad.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace leash::hal {

EvdevGamepad::EvdevGamepad(const std::string& path, const Clock& clock, const EvdevParameters& parameters)
    : clock_(clock), decoder_(parameters.mapping) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("cannot open the gamepad " + path + ": " + std::strerror(errno));
  int version = 0;
  is_device_ = ::ioctl(fd_, EVIOCGVERSION, &version) == 0;
  const auto& axes = parameters.mapping.axes;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    // A pad without this axis never reports it, so the fallback range is as good as any there.
    input_absinfo info{};
    const bool known = is_device_ && ::ioctl(fd_, EVIOCGABS(axes[i].code), &info) == 0;
    decoder_.set_range(static_cast<int>(i), known ? AbsRange{info.minimum, info.maximum, info.flat}
                                                  : parameters.fallback_range);
  }
  if (is_device_) resync();
  last_ = {JoystickState{}, clock_.now_s(), SampleStatus::ok};
  last_.value.connected = true;
}

EvdevGamepad::~EvdevGamepad() {
  if (fd_ >= 0) ::close(fd_);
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

Sample<JoystickState> EvdevGamepad::read() noexcept {
  if (unplugged_ || failed_) return last_;
  unsigned char buffer[64 * sizeof(input_event)];
  while (true) {
    std::memcpy(buffer, partial_, partial_bytes_);
    const ssize_t got = ::read(fd_, buffer + partial_bytes_, sizeof buffer - partial_bytes_);
    if (got < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN) break;
      if (errno == ENODEV) {
        // The pad was unplugged: the teacher let go, which is no error (hal/joystick.hpp).
        unplugged_ = true;
        last_ = {JoystickState{}, clock_.now_s(), SampleStatus::ok};
        return last_;
      }
      ++read_errors_;
      failed_ = true;
      last_.status = SampleStatus::fault;
      return last_;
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
  last_ = {decoder_.state(), clock_.now_s(), SampleStatus::ok};
  last_.value.connected = true;
  return last_;
}

EvdevCounters EvdevGamepad::counters() const {
  return {events_, decoder_.reports(), decoder_.drops(), read_errors_};
}

}  // namespace leash::hal
