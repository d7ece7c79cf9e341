// The runtime's log (host/runtime/log): a line is written only at or above the config's level, with its level
// named on stderr and as the journal's priority; the journal is chosen only when stderr is the stream
// $JOURNAL_STREAM names.
#include <catch2/catch.hpp>

#include <syslog.h>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "host/runtime/log/logger.hpp"

using namespace leash::runtime;

namespace {

class RecordingSink final : public LogSink {
 public:
  std::vector<std::pair<LogLevel, std::string>> lines;
  void write(LogLevel level, std::string_view message) noexcept override { lines.emplace_back(level, message); }
};

/// What StreamSink writes for one line, read back from a temporary file.
std::string streamed(LogLevel level, std::string_view message) {
  std::FILE* file = std::tmpfile();
  REQUIRE(file != nullptr);
  StreamSink(file).write(level, message);
  std::rewind(file);
  char text[256] = {};
  const std::size_t size = std::fread(text, 1, sizeof text - 1, file);
  std::fclose(file);
  return std::string(text, size);
}

}  // namespace

TEST_CASE("At level warning, errors and warnings are written and notices, info and debug are not") {
  RecordingSink sink;
  const Logger log(LogLevel::warning, sink);
  log.error("e");
  log.warning("w");
  log.notice("n");
  log.info("i");
  log.debug("d");
  REQUIRE(sink.lines.size() == 2);
  CHECK(sink.lines[0] == std::pair<LogLevel, std::string>{LogLevel::error, "e"});
  CHECK(sink.lines[1] == std::pair<LogLevel, std::string>{LogLevel::warning, "w"});
  CHECK(log.enabled(LogLevel::warning));
  CHECK_FALSE(log.enabled(LogLevel::notice));
}

TEST_CASE("At level debug every line is written, at level error only errors") {
  RecordingSink everything;
  const Logger debug(LogLevel::debug, everything);
  for (const LogLevel level : {LogLevel::error, LogLevel::warning, LogLevel::notice, LogLevel::info, LogLevel::debug}) {
    debug.log(level, to_string(level));
  }
  CHECK(everything.lines.size() == 5);
  RecordingSink errors;
  const Logger error(LogLevel::error, errors);
  error.warning("not written");
  error.error("written");
  REQUIRE(errors.lines.size() == 1);
  CHECK(errors.lines[0].second == "written");
}

TEST_CASE("Levels have syslog's priorities and their names, and only those names parse") {
  CHECK(syslog_priority(LogLevel::error) == LOG_ERR);
  CHECK(syslog_priority(LogLevel::warning) == LOG_WARNING);
  CHECK(syslog_priority(LogLevel::notice) == LOG_NOTICE);
  CHECK(syslog_priority(LogLevel::info) == LOG_INFO);
  CHECK(syslog_priority(LogLevel::debug) == LOG_DEBUG);
  for (const LogLevel level : {LogLevel::error, LogLevel::warning, LogLevel::notice, LogLevel::info, LogLevel::debug}) {
    CHECK(parse_log_level(to_string(level)) == level);
  }
  CHECK_FALSE(parse_log_level("loud").has_value());
  CHECK_FALSE(parse_log_level("INFO").has_value());
  CHECK_FALSE(parse_log_level("").has_value());
}

TEST_CASE("On stderr a line names the program and its level, info without one") {
  CHECK(streamed(LogLevel::info, "devices: every first sample ok") == "leash_runtime: devices: every first sample ok\n");
  CHECK(streamed(LogLevel::warning, "supervisor: running -> loop_stalled") ==
        "leash_runtime: warning: supervisor: running -> loop_stalled\n");
  CHECK(streamed(LogLevel::error, "memory: save failed") == "leash_runtime: error: memory: save failed\n");
}

TEST_CASE("The journal is used only when $JOURNAL_STREAM names stderr's device and inode") {
  CHECK(journal_sink_wanted("2049:123456", 2049, 123456));
  CHECK_FALSE(journal_sink_wanted(nullptr, 2049, 123456));        // not under systemd
  CHECK_FALSE(journal_sink_wanted("2049:123457", 2049, 123456));  // stderr redirected elsewhere (a terminal, a pipe)
  CHECK_FALSE(journal_sink_wanted("2048:123456", 2049, 123456));
  CHECK_FALSE(journal_sink_wanted("", 2049, 123456));
  CHECK_FALSE(journal_sink_wanted("journal", 2049, 123456));
  CHECK_FALSE(journal_sink_wanted("2049:123456x", 2049, 123456));
}
