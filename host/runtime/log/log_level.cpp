#include "host/runtime/log/log_level.hpp"

#include <syslog.h>

#include <array>

namespace leash::runtime {
namespace {

constexpr std::array<LogLevel, 5> kLevels{LogLevel::error, LogLevel::warning, LogLevel::notice, LogLevel::info,
                                          LogLevel::debug};

}  // namespace

int syslog_priority(LogLevel level) {
  switch (level) {
    case LogLevel::error: return LOG_ERR;
    case LogLevel::warning: return LOG_WARNING;
    case LogLevel::notice: return LOG_NOTICE;
    case LogLevel::info: return LOG_INFO;
    case LogLevel::debug: return LOG_DEBUG;
  }
  return LOG_ERR;
}

const char* to_string(LogLevel level) {
  switch (level) {
    case LogLevel::error: return "error";
    case LogLevel::warning: return "warning";
    case LogLevel::notice: return "notice";
    case LogLevel::info: return "info";
    case LogLevel::debug: return "debug";
  }
  return "?";
}

std::optional<LogLevel> parse_log_level(std::string_view name) {
  for (const LogLevel level : kLevels) {
    if (name == to_string(level)) return level;
  }
  return std::nullopt;
}

}  // namespace leash::runtime
