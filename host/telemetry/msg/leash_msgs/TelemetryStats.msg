# leash_msgs/TelemetryStats: the publisher's own accounting.
# Topic rt/leash/telemetry_stats, reliable, keep-last 1, transient-local; once a second and at shutdown.
std_msgs/Header header
uint64 streams_queued
uint64 streams_dropped           # the control thread found the stream ring full
uint64 events_queued
uint64 events_dropped            # the control thread found the event ring full
uint64 write_errors              # dds_write failures
# remote teaching: the RemoteJoystick's counters, zeros while it is off
uint64 remote_received
uint64 remote_refused_out_of_range
uint64 remote_accepted
uint64 remote_ignored_stale
