#include "hal/linux/evdev_gamepad.hpp"

#include <fcntl.h>
#include <libevdev/libevdev.h>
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
  if (device_ != nullptr) libevdev_free(device_);
  device_ = nullptr;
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
  libevdev* device = nullptr;
  if (is_device) {
    // libevdev reads the device's description and state now, and keeps the state from then on.
    const int rc = libevdev_new_from_fd(fd, &device);
    if (rc < 0) {
      open_errno_ = -rc;
      ::close(fd);
      return OpenFailure::system;
    }
  }
  const auto& axes = parameters_.mapping.axes;
  std::array<AbsRange, JoystickState::kAxisCount> ranges{};
  for (std::size_t i = 0; i < axes.size(); ++i) {
    // A pad without this axis never reports it, so the fallback range is as good as any there; without the turn
    // axis, though, it cannot teach.
    const input_absinfo* info = device != nullptr ? libevdev_get_abs_info(device, axes[i].code) : nullptr;
    const bool known = info != nullptr && info->maximum > info->minimum;
    if (device != nullptr && !known && i == JoystickState::kTurnAxis) {
      libevdev_free(device);
      ::close(fd);
      return OpenFailure::no_turn_axis;
    }
    ranges[i] = known ? AbsRange{info->minimum, info->maximum, info->flat} : parameters_.fallback_range;
  }
  fd_ = fd;
  device_ = device;
  failed_ = false;
  partial_bytes_ = 0;
  ++opens_;
  // A new stream: what the decoder held of the old one is void.
  decoder_.reset();
  for (std::size_t i = 0; i < ranges.size(); ++i) decoder_.set_range(static_cast<int>(i), ranges[i]);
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

Sample<JoystickState> EvdevGamepad::closed_sample(double now_s) const noexcept {
  if (failed_) return last_;
  // Unplugged or never there: the teacher let go, which is no error (hal/joystick.hpp).
  return {JoystickState{}, now_s, SampleStatus::ok};
}

void EvdevGamepad::read_failed(int error, double now_s) noexcept {
  if (error != ENODEV) {
    ++read_errors_;
    failed_ = true;
    last_.status = SampleStatus::fault;
  }
  close_device();
  closed_at_s_ = now_s;
}

bool EvdevGamepad::drain_device(double now_s) noexcept {
  while (true) {
    input_event event{};
    // In normal mode, after a SYN_DROPPED libevdev brings its state up to the device's and drops the difference
    // events it would otherwise hand over: the state is all this reader wants.
    const int rc = libevdev_next_event(device_, LIBEVDEV_READ_FLAG_NORMAL, &event);
    if (rc == LIBEVDEV_READ_STATUS_SUCCESS || rc == LIBEVDEV_READ_STATUS_SYNC) {
      ++events_;
      if (event.type == EV_SYN && event.code == SYN_REPORT) ++device_reports_;
      if (event.type == EV_SYN && event.code == SYN_DROPPED) ++device_sync_drops_;
      continue;
    }
    if (rc == -EAGAIN) return true;
    if (rc == -EINTR) continue;
    read_failed(-rc, now_s);
    return false;
  }
}

bool EvdevGamepad::drain_stream(double now_s) noexcept {
  unsigned char buffer[64 * sizeof(input_event)];
  while (true) {
    std::memcpy(buffer, partial_, partial_bytes_);
    const ssize_t got = ::read(fd_, buffer + partial_bytes_, sizeof buffer - partial_bytes_);
    if (got < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN) return true;
      read_failed(errno, now_s);
      return false;
    }
    if (got == 0) return true;  // end of a pipe or file: no more events for now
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
}

JoystickState EvdevGamepad::device_state() const noexcept {
  // The kernel hands a client whole reports, so once the queue is drained the state is a whole report's.
  JoystickState state{};
  const EvdevMapping& mapping = decoder_.mapping();
  for (std::size_t i = 0; i < mapping.axes.size(); ++i) {
    if (!libevdev_has_event_code(device_, EV_ABS, mapping.axes[i].code)) continue;
    state.axes[i] = scale_axis(libevdev_get_event_value(device_, EV_ABS, mapping.axes[i].code),
                               decoder_.range(static_cast<int>(i)), mapping.axes[i].inverted);
  }
  for (std::size_t i = 0; i < mapping.buttons.size(); ++i) {
    if (libevdev_get_event_value(device_, EV_KEY, mapping.buttons[i]) != 0) state.buttons |= 1U << i;
  }
  return state;
}

Sample<JoystickState> EvdevGamepad::read() noexcept {
  const double now_s = clock_.now_s();
  if (fd_ < 0) {
    if (now_s - closed_at_s_ < parameters_.reopen_after_s) return closed_sample(now_s);
    closed_at_s_ = now_s;
    if (open_device() != OpenFailure::none) return closed_sample(now_s);
  }
  const bool device = device_ != nullptr;
  if (!(device ? drain_device(now_s) : drain_stream(now_s))) return closed_sample(now_s);
  last_ = {device ? device_state() : decoder_.state(), now_s, SampleStatus::ok};
  last_.value.connected = true;
  return last_;
}

EvdevCounters EvdevGamepad::counters() const {
  return {events_, decoder_.reports() + device_reports_, decoder_.drops() + device_sync_drops_, read_errors_, opens_};
}

}  // namespace leash::hal
