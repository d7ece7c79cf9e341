#pragma once
// Publishes leash's telemetry over Cyclone DDS without ever blocking the control loop.
//
//   control thread: publish(stream) / publish(event)  --copy-->  bounded SPSC rings (fixed memory)
//   publisher thread: every poll_period_s, drains the rings, maps to the ROS-layout messages, dds_write()s them
//
// The control thread makes no system call: waking the publisher thread on each push cost about 5 us (a futex
// wake) and let the woken thread preempt the control thread (docs/telemetry.md has the numbers); polling adds
// at most poll_period_s of latency instead.
//
// A full ring refuses the sample and counts a drop; the counts go out on rt/leash/telemetry_stats (reliable,
// transient-local) once a second and at shutdown. Topics and QoS: host/telemetry/dds_topics.hpp,
// docs/telemetry.md. One control thread only: publish() must always be called from the same thread.

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "host/telemetry/dds_participant.hpp"
#include "host/telemetry/dds_topics.hpp"
#include "host/telemetry/remote_command.hpp"
#include "host/telemetry/telemetry_rings.hpp"
#include "host/telemetry/telemetry_snapshot.hpp"

namespace leash::telemetry {

struct PublisherParameters {
  ParticipantParameters participant;
  /// std_msgs/Header frame_id of every message.
  std::string frame_id = "leash";
  /// How often the drop counts are published, s.
  double stats_period_s = 1.0;
  /// How often the publisher thread looks into the rings, s (at most this much latency is added).
  double poll_period_s = 0.002;
  /// Remote teaching's counters for the stats (RemoteJoystick::counters): called on the publisher thread, and once
  /// on the caller's by wait_for_subscribers(), so it must be thread-safe; empty while remote teaching is off: zeros.
  std::function<RemoteJoystickCounters()> remote_teaching_counters;
};

class TelemetryPublisher {
 public:
  static constexpr std::size_t kStreamSlots = TelemetryRings::kStreamSlots;
  static constexpr std::size_t kEventSlots = TelemetryRings::kEventSlots;

  /// Creates the participant, topics and writers, and starts the publisher thread on rings of its own. Throws
  /// std::runtime_error with the reason when DDS cannot be set up.
  explicit TelemetryPublisher(const PublisherParameters& parameters);
  /// The same on `rings` that another process fills (shared memory, telemetry_bridge.hpp): this one only drains
  /// them. They must outlive the publisher.
  TelemetryPublisher(const PublisherParameters& parameters, TelemetryRings& rings);
  /// Publishes what is still queued and the final stats, then stops the thread.
  ~TelemetryPublisher();
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  /// Control thread: copies `sample` into the ring; false (and a counted drop) when the ring is full.
  bool publish(const StreamSample& sample) { return rings_->push(sample); }
  bool publish(const TelemetryEvent& event) { return rings_->push(event); }
  /// The rings publish() fills, for a control loop that only needs to push.
  TelemetryRings& rings() { return *rings_; }

  /// Any thread: the counts so far.
  PublisherStats stats() const;
  /// How many readers the writer of `topic` has matched (for tests and tools that wait for subscribers).
  std::uint32_t matched_readers(Topic topic) const;
  /// Setup, before the first publish(): waits until every topic has a subscriber that will receive what is
  /// written from now on, or `timeout_s` passes; true when one does. A writer's match says nothing of the
  /// reader's: discovery matches each side separately, and a best-effort reader drops what comes from a writer
  /// it has not matched yet. So this also writes the stats (all zero) and waits for their acknowledgement: the
  /// telemetry_stats writer is created last, and discovery announces a participant's writers in order over a
  /// reliable channel, so a reader that acknowledges it has matched every writer before it.
  bool wait_for_subscribers(double timeout_s);
  /// Control thread: the stream ring is full, so publish(stream) would drop. A producer that owns its clock (the
  /// simulator) may wait for room instead; a robot's control loop never does.
  bool streams_full() const { return rings_->streams_full(); }
  /// Blocks until `publish()`ed samples have all been written, or timeout_s passes; true when drained.
  bool wait_until_drained(double timeout_s) const;
  /// Any thread: how many times the publisher thread has gone round (drain, stats, wait); one that stops
  /// counting is stuck, in DDS or stopped (the DDS process's heartbeat, telemetry_bridge.hpp).
  std::uint64_t passes() const { return passes_.load(std::memory_order_relaxed); }

 private:
  /// The constructors' common part: the writers, then the publisher thread.
  void start();
  void run();
  void drain();
  /// `sample` is the publisher thread's own copy: the messages point into it.
  void write_stream(StreamSample& sample);
  void write_event(const TelemetryEvent& event);
  void write_stats(double time_s);
  void write(Topic topic, const void* message);

  PublisherParameters parameters_;
  Participant participant_;
  std::array<dds_entity_t, kTopicCount> writers_{};
  // On the heap: the rings are large, and must not move once the thread runs. Null with external rings.
  std::unique_ptr<TelemetryRings> own_rings_;
  TelemetryRings* rings_;
  std::atomic<std::uint64_t> write_errors_{0};
  std::atomic<std::uint64_t> written_{0};  ///< streams and events written (or failed), for wait_until_drained
  std::atomic<std::uint64_t> passes_{0};
  std::mutex stop_mutex_;
  std::condition_variable stop_signal_;
  bool stop_ = false;  ///< guarded by stop_mutex_
  // Publisher thread only.
  LearningCounts last_counts_{};
  bool counts_sent_ = false;
  double last_time_s_ = 0.0;
  std::thread thread_;
};

}  // namespace leash::telemetry
