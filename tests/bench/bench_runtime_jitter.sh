#!/bin/sh
# The control loop's period jitter: leash_runtime at 20 Hz on in-memory devices and the synthetic camera (so the
# controller and its vision do their full work each step), telemetry on over Cyclone DDS on loopback, for SECONDS.
# Prints the wake-to-wake period's median, p99 and max and the overruns, as the runtime counts them. Numbers to
# read (docs/runtime.md), nothing asserted about time.
#
#   bench_runtime_jitter.sh LEASH_RUNTIME DDS_CONFIG [SECONDS=60] [SCHED_FIFO_PRIORITY=50, 0 for none]
set -eu
runtime=$1
dds_config=$2
seconds=${3:-60}
priority=${4:-50}
dir=$(mktemp -d /tmp/leash-bench-runtime-XXXXXX)
trap 'rm -rf "$dir"' EXIT
cat > "$dir/robot.yaml" << EOF2
version: 1
devices: in_memory
camera:
  source: synthetic
control:
  rate_hz: 20
  realtime_priority: $priority
memory:
  file: $dir/memory.leash
  autosave_period_s: 10
telemetry:
  enabled: true
  domain_id: 130
  cyclone_config: $dds_config
EOF2
timeout $((seconds + 30)) "$runtime" run --config "$dir/robot.yaml" --duration-s "$seconds" > "$dir/out.txt" 2>&1 ||
  { cat "$dir/out.txt"; exit 1; }
value() { sed -n "s/^$1=//p" "$dir/out.txt"; }
grep "realtime:" "$dir/out.txt"
echo "bench_runtime_jitter: ${seconds} s at 20 Hz, telemetry on: $(value steps) steps, period median" \
  "$(value period_median_ms) ms, p99 $(value period_p99_ms) ms, max $(value period_max_ms) ms," \
  "min $(value period_min_ms) ms, overruns $(value overruns); step mean $(value step_mean_ms) ms, max" \
  "$(value step_max_ms) ms; telemetry drops $(value telemetry_dropped)," \
  "autosaves $(value autosaves)"
