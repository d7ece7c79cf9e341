#include "host/runtime/log/logger.hpp"

#include <sys/stat.h>
#include <systemd/sd-journal.h>
#include <unistd.h>

#include <cstdlib>

namespace leash::runtime {

void StreamSink::write(LogLevel level, std::string_view message) noexcept {
  const int length = static_cast<int>(message.size());
  if (level == LogLevel::info) {
    std::fprintf(out_, "leash_runtime: %.*s\n", length, message.data());
  } else {
    std::fprintf(out_, "leash_runtime: %s: %.*s\n", to_string(level), length, message.data());
  }
  std::fflush(out_);
}

void JournalSink::write(LogLevel level, std::string_view message) noexcept {
  sd_journal_send("MESSAGE=%.*s", static_cast<int>(message.size()), message.data(), "PRIORITY=%d",
                  syslog_priority(level), "SYSLOG_IDENTIFIER=leash_runtime", nullptr);
}

bool journal_sink_wanted(const char* journal_stream, dev_t device, ino_t inode) {
  if (journal_stream == nullptr) return false;
  unsigned long long stream_device = 0;
  unsigned long long stream_inode = 0;
  char rest = '\0';
  if (std::sscanf(journal_stream, "%llu:%llu%c", &stream_device, &stream_inode, &rest) != 2) return false;
  return stream_device == static_cast<unsigned long long>(device) && stream_inode == static_cast<unsigned long long>(inode);
}

std::unique_ptr<LogSink> make_log_sink() {
  struct stat status {};
  if (fstat(STDERR_FILENO, &status) == 0 && journal_sink_wanted(std::getenv("JOURNAL_STREAM"), status.st_dev, status.st_ino)) {
    return std::make_unique<JournalSink>();
  }
  return std::make_unique<StreamSink>(stderr);
}

}  // namespace leash::runtime
