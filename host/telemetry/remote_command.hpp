#pragma once
// What the robot makes of a remote-teaching command (sensor_msgs/Joy on rt/leash/remote_joy, docs/telemetry.md):
// the checks of hal/joystick.hpp's status contract, apart from DDS so they are tested without it.
//
// A command is refused (out_of_range) unless it has axes and every one is finite and within [-1, 1]; it is
// ignored (stale) unless its stamp, on the teaching host's wall clock, is at most max_age_s old against the
// robot's wall clock when read() looks at it. The joystick reads ok only while the newest command is valid and
// fresh: after a refused one it reads out_of_range, and once the newest is older than max_age_s (silence, or
// old commands) it reads stale, so the controller ignores it and the robot stops turning by itself. Not ok, it
// keeps the last accepted value and its stamp.

#include <array>
#include <cstdint>

#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"
#include "host/telemetry/telemetry_snapshot.hpp"
#include "leash_types.h"

namespace leash::telemetry {

struct RemoteCommandLimits {
  /// Older than this when read() judges it: ignored. Four periods of the 20 Hz sender.
  double max_age_s = 0.2;
  /// Stamped further ahead of the robot's clock than this: ignored too. A sender whose clock runs ahead would
  /// otherwise keep the robot turning for longer than max_age_s after it fell silent.
  double max_lead_s = 0.05;
};

/// A received command, before judgement; trivially copyable, to cross threads in a LatestValue.
struct RemoteCommand {
  JoystickState state{};      ///< the first kJoystickAxes axes and kJoystickButtons buttons; connected = true
  double stamp_wall_s = 0.0;  ///< header.stamp: the teaching host's wall clock (CLOCK_REALTIME), s
  bool has_axes = false;      ///< false: an empty axes sequence (malformed)
  bool in_range = false;      ///< every axis finite and within [-1, 1]
};

RemoteCommand command_from_joy(const sensor_msgs_msg_dds__Joy_& joy);

/// RemoteJoystick's counts (also on rt/leash/telemetry_stats when the publisher is given them).
struct RemoteJoystickCounters {
  std::uint64_t received = 0;              ///< Joy samples the reader delivered
  std::uint64_t refused_out_of_range = 0;  ///< of those: an axis not finite or outside [-1, 1], or no axes
  std::uint64_t accepted = 0;              ///< read() found them valid and fresh
  std::uint64_t ignored_stale = 0;         ///< read() found them older than max_age_s (or too far ahead)
  // A command replaced by a newer one before read() looked is neither accepted nor ignored.
};

enum class CommandVerdict { accepted, refused, stale };

/// The judgement of the control thread's read(); not thread-safe (one reader).
class RemoteCommandGate {
 public:
  explicit RemoteCommandGate(const RemoteCommandLimits& limits = {}) : limits_(limits) {}

  /// A command read() took (the newest since the previous one): what became of it. An accepted command's stamp
  /// moves to the control clock: now_control_s minus its age.
  CommandVerdict take(const RemoteCommand& command, double now_wall_s, double now_control_s);

  /// The joystick at now_wall_s, as hal/joystick.hpp reports it: stale with neutral axes before any command.
  Sample<JoystickState> sample(double now_wall_s) const;

 private:
  bool fresh(double stamp_wall_s, double now_wall_s) const;

  RemoteCommandLimits limits_;
  bool have_newest_ = false;
  RemoteCommand newest_{};
  Sample<JoystickState> last_accepted_{};
};

}  // namespace leash::telemetry
