"""Reads the guest's serial console line by line and follows the "leash-vcan:" markers guest_init.sh prints."""

from __future__ import annotations

import dataclasses
import re

_READY = re.compile(r"leash-vcan: ready uptime_s=([0-9.]+)")
_BEGIN = re.compile(r"leash-vcan: begin (\S+)")
_END = re.compile(r"leash-vcan: end (\S+) rc=(\d+) seconds=([0-9.e+-]+)")
_RESULT = re.compile(r"leash-vcan: result rc=(\d+) uptime_s=([0-9.]+)")
_SETUP_FAILED = re.compile(r"leash-vcan: setup failed: (.*)")
_PANIC = re.compile(r"Kernel panic - not syncing: .*")


@dataclasses.dataclass
class TestOutcome:
    name: str
    rc: int
    seconds: float


@dataclasses.dataclass
class ConsoleState:
    """What the console has shown so far. A marker is matched anywhere in a line, because a kernel message
    can share the serial line with it."""

    ready_uptime_s: float | None = None
    running: str | None = None  # the test whose output is coming now
    outcomes: list[TestOutcome] = dataclasses.field(default_factory=list)
    result_rc: int | None = None
    result_uptime_s: float | None = None
    setup_failure: str | None = None
    kernel_panic: str | None = None

    def feed(self, line: str) -> str | None:
        """Takes one console line; returns the part of it that belongs to the tests' output (a marker, from the
        marker on, or a test's own line), None for the kernel's boot messages and anything after the result."""
        if match := _PANIC.search(line):
            self.kernel_panic = match.group(0)
            return match.group(0)
        if self.result_rc is not None:
            return None
        if match := _RESULT.search(line):
            self.result_rc, self.result_uptime_s = int(match.group(1)), float(match.group(2))
            self.running = None
        elif match := _READY.search(line):
            self.ready_uptime_s = float(match.group(1))
        elif match := _SETUP_FAILED.search(line):
            self.setup_failure = match.group(1)
        elif match := _BEGIN.search(line):
            self.running = match.group(1)
        elif match := _END.search(line):
            self.outcomes.append(TestOutcome(match.group(1), int(match.group(2)), float(match.group(3))))
            self.running = None
        else:
            return line if self.running is not None else None
        return line[match.start():]
