#include "hal/linux/evdev_decoder.hpp"

#include <algorithm>

namespace leash::hal {

float scale_axis(std::int32_t value, const AbsRange& range, bool inverted) {
  const double span = static_cast<double>(range.maximum) - static_cast<double>(range.minimum);
  if (span <= 0.0) return 0.0F;
  const double centre = (static_cast<double>(range.maximum) + static_cast<double>(range.minimum)) / 2.0;
  const double offset = static_cast<double>(value) - centre;
  if (offset >= -range.flat && offset <= range.flat) return 0.0F;
  const double scaled = std::clamp(2.0 * offset / span, -1.0, 1.0);
  return static_cast<float>(inverted ? -scaled : scaled);
}

EvdevDecoder::EvdevDecoder(const EvdevMapping& mapping) : mapping_(mapping) {}

bool EvdevDecoder::apply(const input_event& event) {
  if (event.type == EV_SYN) {
    if (event.code == SYN_DROPPED) {
      discarding_ = true;
      ++drops_;
      pending_ = state_;
      return false;
    }
    if (event.code != SYN_REPORT) return false;
    if (discarding_) {
      discarding_ = false;
      pending_ = state_;
      return false;
    }
    state_ = pending_;
    ++reports_;
    return true;
  }
  if (discarding_) return false;
  if (event.type == EV_ABS) {
    for (std::size_t i = 0; i < mapping_.axes.size(); ++i) {
      if (mapping_.axes[i].code == event.code) pending_.axes[i] = scale_axis(event.value, ranges_[i], mapping_.axes[i].inverted);
    }
  } else if (event.type == EV_KEY) {
    for (std::size_t i = 0; i < mapping_.buttons.size(); ++i) {
      if (mapping_.buttons[i] != event.code) continue;
      const std::uint32_t bit = 1U << i;
      // value 2 is autorepeat: still pressed
      pending_.buttons = event.value != 0 ? (pending_.buttons | bit) : (pending_.buttons & ~bit);
    }
  }
  return false;
}

void EvdevDecoder::reset() {
  state_ = {};
  pending_ = {};
  discarding_ = false;
}

}  // namespace leash::hal
