#pragma once
// The runtime's log levels: syslog's priorities that a robot's operator needs, most severe first, so that
// `journalctl -p warning -u leash@can0` shows what went wrong and nothing else. The config key `log.level` names
// the least severe level written (docs/runtime.md#logging).

#include <cstdint>
#include <optional>
#include <string_view>

namespace leash::runtime {

enum class LogLevel : std::uint8_t {
  error,    ///< the runtime cannot go on as asked: a device that does not come up, a memory that does not load or save
  warning,  ///< it goes on, degraded: a latched safety stop (loop stalled, motor fault), no real-time scheduling
  notice,   ///< a normal but significant event: the shutdown, a save asked for by SIGUSR1, an operator's reset
  info,     ///< the start-up steps and what was loaded and saved (the default level)
  debug,    ///< every supervisor transition, the stops that recover by themselves included, for finding out why
};

/// syslog(3)'s priority (LOG_ERR ... LOG_DEBUG), the journal's PRIORITY field.
int syslog_priority(LogLevel level);

const char* to_string(LogLevel level);

/// The level named `name` (the to_string names), or nothing.
std::optional<LogLevel> parse_log_level(std::string_view name);

/// Whether a line at `level` is written when the config's level is `threshold`.
constexpr bool log_enabled(LogLevel level, LogLevel threshold) {
  return static_cast<std::uint8_t>(level) <= static_cast<std::uint8_t>(threshold);
}

}  // namespace leash::runtime
