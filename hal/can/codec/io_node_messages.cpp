#include "hal/can/codec/io_node_messages.hpp"

namespace leash::hal::can::io_node {

namespace {

/// 2 pi as a float rounds up; a heading equal to it is still a full turn.
constexpr float kFullTurn_rad = 6.2831855F;
/// Headings from here to a full turn round to raw 62832, which is 2 pi.
constexpr float kRoundsToFullTurn_rad =
    static_cast<float>((static_cast<double>(signals::kHeading.raw_maximum) + 0.5) * signals::kHeading.factor);

}  // namespace

float heading_on_the_wire_rad(float heading_rad) noexcept {
  const bool full_turn = heading_rad >= kRoundsToFullTurn_rad && heading_rad <= kFullTurn_rad;
  return full_turn ? 0.0F : heading_rad;
}

}  // namespace leash::hal::can::io_node
