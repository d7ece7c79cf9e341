#include "host/telemetry/telemetry_publisher.hpp"

#include <chrono>
#include <stdexcept>
#include <thread>

#include "host/telemetry/message_mapping.hpp"

namespace leash::telemetry {

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

TelemetryPublisher::TelemetryPublisher(const PublisherParameters& parameters)
    : parameters_(parameters),
      participant_(parameters.participant),
      own_rings_(std::make_unique<TelemetryRings>()),
      rings_(own_rings_.get()) {
  start();
}

TelemetryPublisher::TelemetryPublisher(const PublisherParameters& parameters, TelemetryRings& rings)
    : parameters_(parameters), participant_(parameters.participant), rings_(&rings) {
  start();
}

void TelemetryPublisher::start() {
  for (const TopicInfo& info : topics()) {
    const dds_entity_t topic = create_topic(participant_.handle(), info);
    dds_qos_t* qos = create_qos(info.qos);
    const dds_entity_t writer = dds_create_writer(participant_.handle(), topic, qos, nullptr);
    dds_delete_qos(qos);
    if (writer < 0) {
      throw std::runtime_error(dds_error(("cannot create the writer of " + std::string(info.name)).c_str(), writer));
    }
    writers_[static_cast<std::size_t>(info.topic)] = writer;
  }
  thread_ = std::thread([this] { run(); });
}

TelemetryPublisher::~TelemetryPublisher() {
  {
    const std::lock_guard lock(stop_mutex_);
    stop_ = true;
  }
  stop_signal_.notify_one();
  thread_.join();
}

PublisherStats TelemetryPublisher::stats() const {
  PublisherStats stats = rings_->counts();
  stats.write_errors = write_errors_.load();
  return stats;
}

std::uint32_t TelemetryPublisher::matched_readers(Topic topic) const {
  dds_publication_matched_status_t status{};
  if (dds_get_publication_matched_status(writers_[static_cast<std::size_t>(topic)], &status) < 0) return 0;
  return status.current_count;
}

bool TelemetryPublisher::wait_for_subscribers(double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  const auto every_topic_matched = [this] {
    for (const TopicInfo& info : topics()) {
      if (matched_readers(info.topic) == 0) return false;
    }
    return true;
  };
  while (!every_topic_matched()) {
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  static_assert(static_cast<std::size_t>(Topic::telemetry_stats) == kTopicCount - 1,
                "the acknowledgement proves the readers' matches only if telemetry_stats's writer is created last");
  write_stats(0.0);
  const auto left_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now()).count();
  return left_ns > 0 && dds_wait_for_acks(writers_[static_cast<std::size_t>(Topic::telemetry_stats)], left_ns) == DDS_RETCODE_OK;
}

bool TelemetryPublisher::wait_until_drained(double timeout_s) const {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  const auto queued = [this] {
    const PublisherStats counts = rings_->counts();
    return counts.streams_queued + counts.events_queued;
  };
  while (written_.load() < queued()) {
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

void TelemetryPublisher::run() {
  const auto stats_period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(parameters_.stats_period_s));
  const auto poll_period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(parameters_.poll_period_s));
  auto next_stats = Clock::now() + stats_period;
  std::unique_lock lock(stop_mutex_);
  while (!stop_) {
    lock.unlock();
    passes_.fetch_add(1, std::memory_order_relaxed);
    drain();
    if (Clock::now() >= next_stats) {
      write_stats(last_time_s_);
      next_stats = Clock::now() + stats_period;
    }
    lock.lock();
    stop_signal_.wait_for(lock, poll_period, [this] { return stop_; });
  }
  lock.unlock();
  drain();
  write_stats(last_time_s_);
}

void TelemetryPublisher::drain() {
  TelemetryEvent event;
  StreamSample sample;
  bool any = true;
  while (any) {
    any = false;
    // Events first: a recruitment reaches a subscriber before the state that follows it.
    while (rings_->pop(event)) {
      write_event(event);
      any = true;
    }
    if (rings_->pop(sample)) {
      write_stream(sample);
      any = true;
    }
  }
}

void TelemetryPublisher::write(Topic topic, const void* message) {
  if (dds_write(writers_[static_cast<std::size_t>(topic)], message) < 0) {
    write_errors_.fetch_add(1, std::memory_order_relaxed);
  }
}

void TelemetryPublisher::write_stream(StreamSample& sample) {
  StreamMessages messages;
  map_stream(sample, parameters_.frame_id.data(), RangeSensorInfo{}, messages);
  write(Topic::model_state, &messages.model);
  write(Topic::ultrasonic, &messages.range);
  write(Topic::joystick, &messages.joy);
  write(Topic::command, &messages.command);
  if (sample.has_true_pose) write(Topic::true_pose, &messages.true_pose);
  if (!counts_sent_ || !(sample.counts == last_counts_)) {
    write(Topic::learning_counts, &messages.counts);
    last_counts_ = sample.counts;
    counts_sent_ = true;
  }
  last_time_s_ = sample.time_s;
  written_.fetch_add(1);
}

void TelemetryPublisher::write_event(const TelemetryEvent& event) {
  char* frame_id = parameters_.frame_id.data();
  switch (event.kind) {
    case EventKind::place_cell_recruited: {
      const auto message = map_place_cell_recruited(event, frame_id);
      write(Topic::place_cell_recruited, &message);
      break;
    }
    case EventKind::context_recruited: {
      const auto message = map_context_recruited(event, frame_id);
      write(Topic::context_recruited, &message);
      break;
    }
    case EventKind::correction_started:
    case EventKind::correction_ended: {
      const auto message = map_correction_phase(event, frame_id);
      write(Topic::correction_phase, &message);
      break;
    }
  }
  written_.fetch_add(1);
}

void TelemetryPublisher::write_stats(double time_s) {
  const PublisherStats stats = this->stats();
  const RemoteJoystickCounters remote =
      parameters_.remote_teaching_counters ? parameters_.remote_teaching_counters() : RemoteJoystickCounters{};
  leash_msgs_msg_dds__TelemetryStats_ message{{to_time(time_s), parameters_.frame_id.data()},
                                              stats.streams_queued, stats.streams_dropped, stats.events_queued,
                                              stats.events_dropped, stats.write_errors, remote.received,
                                              remote.refused_out_of_range, remote.accepted, remote.ignored_stale};
  write(Topic::telemetry_stats, &message);
}

}  // namespace leash::telemetry
