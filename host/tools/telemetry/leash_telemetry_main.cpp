// leash_telemetry: the host's view of the robot's DDS telemetry (docs/telemetry.md).
//
//   leash_telemetry list   [--domain-id N] [--dds-config FILE] [--wait S]      the topics being published
//   leash_telemetry echo   [--topics rt/leash/a,rt/leash/b] [--timeout S]             every sample, a JSON line each
//   leash_telemetry record --out FILE [--format mcap|jsonl] [--topics ...] [--timeout S]
//                                                     the samples into FILE: MCAP (the default) or the JSON lines
//   leash_telemetry teach  --device /dev/input/eventN --credentials DIR [--rate 20] [--timeout S]
//                                                     remote teaching: the gamepad over DDS Security
//   leash_telemetry teach-listen --credentials DIR [--timeout S]   the robot's end of it, printed
//
// echo and record run until --timeout (0: until interrupted), until stdin closes (--until-stdin-closes), or
// Ctrl-C. --ready prints {"ready":true} once every reader has matched a writer (for scripts and tests).
// Exit code: 0 done, 1 no writer matched within --timeout with --ready (teach: the gamepad was unplugged),
// 2 bad arguments, a missing device or credential, or DDS set-up.

#include <CLI/CLI.hpp>
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <algorithm>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/telemetry/dds_participant.hpp"
#include "host/telemetry/dds_topics.hpp"
#include "host/tools/telemetry/mcap_recording.hpp"
#include "host/tools/telemetry/message_json.hpp"
#include "host/tools/telemetry/teach.hpp"

namespace {

using namespace leash::telemetry;
using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t interrupted = 0;
void on_signal(int) { interrupted = 1; }

struct Options {
  ParticipantParameters dds;
  std::string topics;  ///< comma-separated; empty: every leash topic
  double timeout_s = 0.0;
  double wait_s = 2.0;
  bool until_stdin_closes = false;
  bool ready = false;
  std::string out;
  std::string format = "mcap";  ///< record: mcap or jsonl
};

/// True once stdin reports end of file (or an error): the parent that started us is done.
bool stdin_closed() {
  pollfd descriptor{STDIN_FILENO, POLLIN, 0};
  if (::poll(&descriptor, 1, 0) <= 0) return false;
  if ((descriptor.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0) return true;
  char byte = 0;
  return ::read(STDIN_FILENO, &byte, 1) <= 0;
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (start <= list.size() && !list.empty()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    if (comma > start) items.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  return items;
}

/// Writes every sample the readers hold as a JSON line; returns how many.
std::size_t take_all(const std::vector<TopicReader>& subscriptions, std::ostream& out) {
  constexpr std::size_t kBatch = 64;
  std::size_t taken = 0;
  for (const TopicReader& subscription : subscriptions) {
    while (true) {
      void* samples[kBatch] = {};
      dds_sample_info_t infos[kBatch];
      const dds_return_t count = dds_take(subscription.reader, samples, infos, kBatch, kBatch);
      if (count <= 0) break;
      for (dds_return_t i = 0; i < count; ++i) {
        if (!infos[i].valid_data) continue;
        nlohmann::json line{{"topic", subscription.info->name},
                            {"type", subscription.info->descriptor->m_typename},
                            {"source_time_ns", infos[i].source_timestamp},
                            {"data", message_json(subscription.info->topic, samples[i])}};
        out << line.dump() << '\n';
        ++taken;
      }
      out.flush();
      dds_return_loan(subscription.reader, samples, count);
    }
  }
  return taken;
}

/// Where echo and record put the samples: JSON lines on stdout or in a file, or an MCAP file.
class SampleSink {
 public:
  SampleSink(const Options& options, const std::vector<TopicReader>& readers) : readers_(readers) {
    if (options.out.empty()) return;
    if (options.format == "mcap") {
      mcap_.emplace(options.out, readers);
      return;
    }
    file_.open(options.out);
    if (!file_) throw std::runtime_error("cannot open " + options.out + " for writing");
  }
  std::size_t take_all() {
    if (mcap_) {
      const std::size_t taken = mcap_->take_all();
      if (Clock::now() >= next_flush_) {
        mcap_->flush();
        next_flush_ = Clock::now() + std::chrono::seconds(1);
      }
      return taken;
    }
    return ::take_all(readers_, file_.is_open() ? static_cast<std::ostream&>(file_) : std::cout);
  }
  void finish() {
    if (mcap_) mcap_->finish();
  }

 private:
  const std::vector<TopicReader>& readers_;
  std::optional<McapRecording> mcap_;
  std::ofstream file_;
  Clock::time_point next_flush_ = Clock::now() + std::chrono::seconds(1);
};

int echo(const Options& options) {
  const Participant participant(options.dds);
  const std::vector<TopicReader> readers = create_topic_readers(participant, split(options.topics));
  SampleSink sink(options, readers);
  const dds_entity_t waitset = dds_create_waitset(participant.handle());
  for (const TopicReader& reader : readers) {
    dds_waitset_attach(waitset, dds_create_readcondition(reader.reader, DDS_ANY_STATE), 0);
  }
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeout_s));
  bool ready_sent = false;
  std::size_t samples = 0;
  while (interrupted == 0) {
    dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(20));
    samples += sink.take_all();
    if (options.ready && !ready_sent && all_matched(readers)) {
      std::cout << "{\"ready\":true}" << std::endl;
      ready_sent = true;
    }
    if (options.until_stdin_closes && stdin_closed()) break;
    if (options.timeout_s > 0.0 && Clock::now() >= deadline) break;
  }
  samples += sink.take_all();
  sink.finish();
  std::fprintf(stderr, "leash_telemetry: %zu samples\n", samples);
  return options.ready && !ready_sent ? 1 : 0;
}

int list(const Options& options) {
  const Participant participant(options.dds);
  const dds_entity_t reader = dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  if (reader < 0) throw std::runtime_error(dds_error("cannot read the discovered publications", reader));
  // Discovery takes a moment: collect what appears during --wait.
  std::map<std::string, std::string> found;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.wait_s));
  while (Clock::now() < deadline && interrupted == 0) {
    void* samples[16] = {};
    dds_sample_info_t infos[16];
    const dds_return_t count = dds_take(reader, samples, infos, 16, 16);
    for (dds_return_t i = 0; i < count; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* endpoint = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      found[endpoint->topic_name] = endpoint->type_name;
    }
    if (count > 0) dds_return_loan(reader, samples, count);
    dds_sleepfor(DDS_MSECS(50));
  }
  for (const auto& [topic, type] : found) std::printf("%-36s %s\n", topic.c_str(), type.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"leash telemetry on the host: list, echo and record the robot's DDS topics"};
  app.require_subcommand(1);
  auto add_dds = [&](CLI::App* command) {
    command->add_option("--domain-id", options.dds.domain_id, "DDS domain id")->check(CLI::Range(0, 232));
    command->add_option("--dds-config", options.dds.config_file, "Cyclone DDS config file")->check(CLI::ExistingFile);
  };
  auto add_run_limits = [&](CLI::App* command) {
    command->add_option("--timeout", options.timeout_s, "stop after this many seconds (0: run until interrupted)")
        ->check(CLI::NonNegativeNumber);
    command->add_flag("--until-stdin-closes", options.until_stdin_closes, "stop when stdin reaches end of file");
  };
  auto add_credentials = [](CLI::App* command, std::string& credentials_dir, std::string& identity) {
    command->add_option("--credentials", credentials_dir, "the folder host/telemetry/security/make-credentials.sh made")
        ->required()
        ->check(CLI::ExistingDirectory);
    command->add_option("--identity", identity, "whose credentials in that folder");
  };
  auto add_reading = [&](CLI::App* command) {
    add_dds(command);
    command->add_option("--topics", options.topics, "comma-separated topics to read (default: every leash topic)");
    add_run_limits(command);
    command->add_flag("--ready", options.ready, "print {\"ready\":true} once every reader matched a writer");
  };
  CLI::App* list_command = app.add_subcommand("list", "the topics and types published in the domain");
  add_dds(list_command);
  list_command->add_option("--wait", options.wait_s, "seconds to collect discovered publications")->check(CLI::PositiveNumber);
  CLI::App* echo_command = app.add_subcommand("echo", "print every sample as a JSON line");
  add_reading(echo_command);
  CLI::App* record_command = app.add_subcommand("record", "write every sample as a JSON line to a file");
  add_reading(record_command);
  record_command->add_option("--out", options.out, "the recording")->required();
  record_command->add_option("--format", options.format, "mcap (ROS 2 messages in CDR, docs/telemetry.md) or jsonl (a JSON line per sample)")
      ->check(CLI::IsMember({"mcap", "jsonl"}));
  TeachOptions teaching;
  CLI::App* teach_command = app.add_subcommand("teach", "remote teaching: publish a gamepad over DDS Security");
  add_dds(teach_command);
  teach_command->add_option("--device", teaching.device, "the gamepad, /dev/input/eventN")->required();
  add_credentials(teach_command, teaching.credentials_dir, teaching.identity);
  teach_command->add_option("--rate", teaching.rate_hz, "commands per second")->check(CLI::Range(1.0, 200.0));
  add_run_limits(teach_command);
  teach_command->add_flag("--ready", options.ready, "print {\"ready\":true} once the robot's reader matched");
  ListenOptions listening;
  CLI::App* listen_command = app.add_subcommand("teach-listen", "the robot's end of remote teaching, printed");
  add_dds(listen_command);
  add_credentials(listen_command, listening.credentials_dir, listening.identity);
  listen_command->add_option("--rate", listening.rate_hz, "reads per second")->check(CLI::Range(1.0, 1000.0));
  add_run_limits(listen_command);
  CLI11_PARSE(app, argc, argv);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    if (list_command->parsed()) return list(options);
    const auto stop = [&options] { return interrupted != 0 || (options.until_stdin_closes && stdin_closed()); };
    if (listen_command->parsed()) {
      listening.dds = options.dds;
      listening.timeout_s = options.timeout_s;
      return listen(listening, stop);
    }
    if (teach_command->parsed()) {
      teaching.dds = options.dds;
      teaching.timeout_s = options.timeout_s;
      teaching.ready = options.ready;
      return teach(teaching, stop);
    }
    return echo(options);
  } catch (const std::exception& failure) {
    std::fprintf(stderr, "leash_telemetry: %s\n", failure.what());
    return 2;
  }
}
