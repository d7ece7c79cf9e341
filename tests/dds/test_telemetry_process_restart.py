"""No DDS fault stops the control loop: leash_runtime (in-memory devices, telemetry on, domain id 122) publishes
through its DDS process, leash_telemetry_bridge. The test kills that process twice in the middle of the run, with
SIGKILL and then SIGSEGV (a crash inside Cyclone ends it the same way), then stops it with SIGSTOP (a process hung
in DDS looks the same), while leash_telemetry echo listens in a third process. The runtime must keep its period,
start the DDS process again each time (the stopped one once its heartbeat has been still for 1 s), and the
telemetry must come back within 2 s of each kill (of the hang's detection for the stopped one), its counters
saying how many samples were lost.

    ctest -R test_telemetry_process_restart   (ctest sets the paths below)
"""

from __future__ import annotations

import json
import os
import resource
import signal
import subprocess
import sys
import tempfile
import time
import unittest
from pathlib import Path

from runtime_support import runtime_report, write_runtime_config

RUNTIME = os.environ["LEASH_RUNTIME"]
TELEMETRY_TOOL = os.environ["LEASH_TELEMETRY_TOOL"]
DDS_CONFIG = os.environ["LEASH_DDS_LOOPBACK_CONFIG"]
DOMAIN_ID = 122
RATE_HZ = 20
RUN_S = 14
KILLS = ((3.0, signal.SIGKILL), (7.0, signal.SIGSEGV), (10.0, signal.SIGSTOP))  # s after the runtime started
HANG_AFTER_S = 1.0  # TelemetryBridge's default: a stopped process is killed once its heartbeat is this old
RESUME_LIMIT_S = 2.0
# Measured: 4 per restart, none refused by the ring (a restart takes 0.24 s, the ring holds 0.4 s). The stopped
# process's second is refused by the full ring instead, and counted as dropped.
LOST_PER_RESTART_AT_MOST = 8


def children(pid: int) -> list[int]:
    found = []
    for task in Path(f"/proc/{pid}/task").glob("*"):
        try:
            found += [int(child) for child in (task / "children").read_text().split()]
        except OSError:
            pass
    return found


def bridge_of(runtime_pid: int, not_this: int | None, deadline_s: float) -> int:
    """The runtime's DDS process (a child other than `not_this`), waiting for it up to the monotonic deadline."""
    while time.monotonic() < deadline_s:
        for child in children(runtime_pid):
            if child != not_this:
                return child
        time.sleep(0.01)
    raise AssertionError("the runtime has no telemetry process")


def no_core_dumps() -> None:
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))  # the SIGSEGV'd process must not leave a core file


class TelemetryProcessRestart(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        cls._temp = tempfile.TemporaryDirectory()
        root = Path(cls._temp.name)
        config = write_runtime_config(root, RATE_HZ, DOMAIN_ID, DDS_CONFIG)
        echo = subprocess.Popen(
            [TELEMETRY_TOOL, "echo", "--domain-id", str(DOMAIN_ID), "--dds-config", DDS_CONFIG, "--topics",
             "rt/leash/model_state,rt/leash/telemetry_stats", "--until-stdin-closes", "--timeout", "90"],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        runtime = subprocess.Popen([RUNTIME, "run", "--config", str(config), "--duration-s", str(RUN_S)],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=root,
                                   preexec_fn=no_core_dumps)
        started = time.monotonic()
        cls.kills_ns: list[int] = []
        cls.bridges: list[int] = []
        try:
            bridge = bridge_of(runtime.pid, None, started + 15)
            for at_s, signal_number in KILLS:
                time.sleep(max(0.0, started + at_s - time.monotonic()))
                cls.bridges.append(bridge)
                cls.kills_ns.append(time.time_ns())
                os.kill(bridge, signal_number)
                bridge = bridge_of(runtime.pid, bridge, time.monotonic() + 10)
            cls.runtime_out, cls.runtime_err = runtime.communicate(timeout=60)
        finally:
            if runtime.poll() is None:
                runtime.kill()
                runtime.communicate()
            try:
                out, _ = echo.communicate(input="", timeout=30)
            except subprocess.TimeoutExpired:
                echo.kill()
                out, _ = echo.communicate()
        cls.runtime_exit = runtime.returncode
        cls.messages: dict[str, list[tuple[int, dict]]] = {}
        for line in out.splitlines():
            message = json.loads(line)
            cls.messages.setdefault(message["topic"], []).append((int(message["source_time_ns"]), message["data"]))
        cls.report = runtime_report(cls.runtime_out)

    @classmethod
    def tearDownClass(cls) -> None:
        cls._temp.cleanup()

    def stamps_s(self) -> list[float]:
        return [d["header"]["stamp"]["sec"] + d["header"]["stamp"]["nanosec"] * 1e-9
                for _, d in self.messages.get("rt/leash/model_state", [])]

    def test_the_runtime_ran_to_the_end_and_started_its_dds_process_again_after_each_kill(self) -> None:
        self.assertEqual(self.runtime_exit, 0, self.runtime_out + self.runtime_err)
        self.assertEqual(int(self.report["telemetry_process_starts"]), 1 + len(KILLS))
        self.assertEqual(int(self.report["telemetry_process_exits"]), len(KILLS))
        self.assertEqual(int(self.report["telemetry_process_hangs"]), 1)
        self.assertIn("the DDS process ended 3 times (1 hung) and was restarted (last: signal 9)", self.runtime_err)

    def test_the_control_loop_kept_its_period(self) -> None:
        period_ms = 1e3 / RATE_HZ
        self.assertGreaterEqual(int(self.report["steps"]), RUN_S * RATE_HZ * 0.95)
        self.assertAlmostEqual(float(self.report["period_median_ms"]), period_ms, delta=1.0)
        self.assertLess(float(self.report["period_p99_ms"]), 1.5 * period_ms)

    def test_telemetry_resumes_within_2_s_of_each_kill(self) -> None:
        written_ns = [source for source, _ in self.messages.get("rt/leash/model_state", [])]
        for kill_ns, (_, signal_number) in zip(self.kills_ns, KILLS):
            after = [source for source in written_ns if source > kill_ns]
            self.assertTrue(after, "no model state after a kill")
            limit_s = RESUME_LIMIT_S + (HANG_AFTER_S if signal_number == signal.SIGSTOP else 0.0)
            resumed_s = (min(after) - kill_ns) * 1e-9
            print(f"telemetry resumed {resumed_s:.3f} s after {signal.Signals(signal_number).name}", file=sys.stderr)
            self.assertLess(resumed_s, limit_s)

    def test_the_counters_say_how_many_samples_were_lost(self) -> None:
        stamps = self.stamps_s()
        steps = round((stamps[-1] - stamps[0]) * RATE_HZ) + 1
        missing = steps - len(set(stamps))
        stats = [d for _, d in self.messages.get("rt/leash/telemetry_stats", [])]
        # The counts live in the shared memory, so the last process's final stats (written at shutdown) count the
        # refusals of the whole run, as the runtime's own report does.
        dropped = stats[-1]["streams_dropped"]
        self.assertEqual(dropped, int(self.report["telemetry_dropped"]))
        # Beyond those, a restart costs what the dead process had taken from the ring and not written, and what the
        # new one writes before the subscriber has matched it (best effort: not delivered): a few samples.
        self.assertGreaterEqual(missing, dropped)
        print(f"{missing} of {steps} steps missing, {dropped} of them refused by the full ring", file=sys.stderr)
        self.assertLessEqual(missing - dropped, LOST_PER_RESTART_AT_MOST * len(KILLS))


if __name__ == "__main__":
    unittest.main()
