#pragma once
// The runtime's log: lines with a level, filtered by the config's level (log.level), written to a sink.
//
// Under systemd the sink is the journal (sd_journal_send, with PRIORITY, so `journalctl -p` filters by level);
// elsewhere, a terminal or a test reading a pipe, plain lines on stderr: "leash_runtime: warning: ...", the
// prefix naming the level except for info. journal_sink_wanted() decides as sd-journal's documentation says: stderr
// is the journal when $JOURNAL_STREAM names its device and inode.
//
// A line is one write (one syscall, no lock held across it): the control loop logs only on rare events (a
// supervisor transition), never per step.

#include <sys/types.h>

#include <cstdio>
#include <memory>
#include <string_view>

#include "host/runtime/log/log_level.hpp"

namespace leash::runtime {

class LogSink {
 public:
  virtual ~LogSink() = default;
  virtual void write(LogLevel level, std::string_view message) noexcept = 0;
};

/// "leash_runtime: [<level>: ]message\n" on `out`, the level named unless it is info.
class StreamSink final : public LogSink {
 public:
  explicit StreamSink(std::FILE* out) : out_(out) {}
  void write(LogLevel level, std::string_view message) noexcept override;

 private:
  std::FILE* out_;
};

/// sd_journal_send: MESSAGE, PRIORITY and SYSLOG_IDENTIFIER=leash_runtime.
class JournalSink final : public LogSink {
 public:
  void write(LogLevel level, std::string_view message) noexcept override;
};

/// Whether stderr, of device `device` and inode `inode`, is the journal's stream: `journal_stream` is
/// $JOURNAL_STREAM ("<device>:<inode>", decimal), or nullptr when it is unset.
bool journal_sink_wanted(const char* journal_stream, dev_t device, ino_t inode);

/// The journal when this process's stderr is connected to it, else a StreamSink on stderr.
std::unique_ptr<LogSink> make_log_sink();

class Logger {
 public:
  /// `sink` must outlive the logger.
  Logger(LogLevel threshold, LogSink& sink) : threshold_(threshold), sink_(sink) {}

  bool enabled(LogLevel level) const { return log_enabled(level, threshold_); }
  void log(LogLevel level, std::string_view message) const noexcept {
    if (enabled(level)) sink_.write(level, message);
  }
  void error(std::string_view message) const noexcept { log(LogLevel::error, message); }
  void warning(std::string_view message) const noexcept { log(LogLevel::warning, message); }
  void notice(std::string_view message) const noexcept { log(LogLevel::notice, message); }
  void info(std::string_view message) const noexcept { log(LogLevel::info, message); }
  void debug(std::string_view message) const noexcept { log(LogLevel::debug, message); }

 private:
  LogLevel threshold_;
  LogSink& sink_;
};

}  // namespace leash::runtime
