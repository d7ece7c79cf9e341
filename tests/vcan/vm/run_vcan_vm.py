#!/usr/bin/python3
"""Runs leash's vcan tests in one boot of a small VM: Debian's kernel (which has the CAN modules this machine's
kernel lacks), a busybox initramfs holding the tests, qemu-system-x86_64 under TCG (KVM hangs the guest here).

  run_vcan_vm.py --cache-dir DIR --work-dir DIR [--can-utils] [--catch2-test NAME=EXE]... [--test NAME=EXE]...

Exit code: the guest's (0 every test passed, 1 a test failed, 2 the guest's setup failed), 3 when the harness
could not build or start the VM, 4 when the VM ended or was killed without the result marker.
Environment: LEASH_VCAN_DEBUG=1 prints the whole console (kernel messages too); LEASH_VCAN_SHELL=1 opens a
shell in the guest after the tests (interactive; the boot timeout still applies, raise it with
LEASH_VCAN_TIMEOUT_S); LEASH_VCAN_BZIMAGE=1 boots the compressed vmlinuz instead of the PVH vmlinux (5 s
slower). docs/vcan.md has the details.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import pathlib
import queue
import re
import shutil
import subprocess
import sys
import threading
import time

sys.path.insert(0, str(pathlib.Path(__file__).parent))

from console_protocol import ConsoleState  # noqa: E402
from guest_image import GuestTest, ImageError, build_image  # noqa: E402
from kernel_package import KernelError, prepare_kernel  # noqa: E402

# SocketCAN and vcan; evdev and uinput for the teaching gamepad's test on a uinput device.
GUEST_MODULES = ["can", "can-raw", "can-dev", "vcan", "evdev", "uinput"]
# Catch2 on the serial console (a tty) would colour its output; a binary that matched no test must fail.
CATCH2_ARGUMENTS = ("--use-colour", "no", "--warn", "NoTests")
QEMU_KILL_GRACE_S = 5
CONSOLE_TAIL_LINES = 40
EXIT_HARNESS_ERROR = 3
EXIT_NO_RESULT = 4


def guest_test(text: str, arguments: tuple[str, ...] = ()) -> GuestTest:
    name, separator, path = text.partition("=")
    if not separator or not name or not path:
        raise argparse.ArgumentTypeError(f"expected NAME=EXECUTABLE, got {text!r}")
    return GuestTest(name, pathlib.Path(path), arguments)


def parse_arguments() -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cache-dir", type=pathlib.Path, required=True,
                        help="where the kernel package is kept between runs")
    parser.add_argument("--work-dir", type=pathlib.Path, required=True,
                        help="where the initramfs and the console log of the last run are written")
    parser.add_argument("--catch2-test", dest="tests", action="append", default=[],
                        type=lambda text: guest_test(text, CATCH2_ARGUMENTS), metavar="NAME=EXE",
                        help="a Catch2 executable to run in the guest (repeatable; order kept)")
    parser.add_argument("--test", dest="tests", action="append", default=[], type=guest_test, metavar="NAME=EXE",
                        help="any executable or /bin/sh script to run in the guest; exit 0 passes")
    parser.add_argument("--program", dest="programs", action="append", default=[], type=guest_test,
                        metavar="NAME=EXE", help="an executable put on the guest's PATH for tests to start")
    parser.add_argument("--data", dest="data", action="append", default=[], type=guest_test, metavar="NAME=FILE",
                        help="a file put in the guest's /leash/data for tests to read")
    parser.add_argument("--can-utils", action="store_true", help="put cansend, candump and cangen in the guest")
    parser.add_argument("--boot-timeout-s", type=float, default=float(os.environ.get("LEASH_VCAN_TIMEOUT_S", 180)),
                        help="hard cap on the whole boot, tests included (default 180, or LEASH_VCAN_TIMEOUT_S)")
    parser.add_argument("--test-timeout-s", type=int, default=60, help="cap on each test inside the guest")
    return parser.parse_args()


def qemu_command(kernel: pathlib.Path, initramfs: pathlib.Path, test_timeout_s: int, shell: bool,
                 boot_timeout_s: float) -> list[str]:
    # panic=-1 with -no-reboot: a guest that panics (or whose /init dies) ends qemu at once instead of hanging.
    append = f"console=ttyS0 panic=-1 quiet loglevel=3 leash.test_timeout_s={test_timeout_s}"
    if shell:
        append += " leash.shell=1"
    return ["timeout", "--kill-after", str(QEMU_KILL_GRACE_S), f"{boot_timeout_s:.0f}",
            "qemu-system-x86_64", "-accel", "tcg,thread=multi", "-nographic", "-no-reboot", "-m", "512", "-smp", "2",
            "-nic", "none", "-kernel", str(kernel), "-initrd", str(initramfs), "-append", append]


# The firmware's terminal resets (ESC c, ESC [2J) land on the console's first line.
_TERMINAL_ESCAPE = re.compile(r"\x1b(?:\[[0-9;?]*[A-Za-z]|[A-Za-z])")


def _read_lines(stream, lines: queue.Queue) -> None:
    for raw in stream:
        lines.put(_TERMINAL_ESCAPE.sub("", raw.decode("utf-8", "replace").rstrip("\r\n")))
    lines.put(None)


@dataclasses.dataclass
class BootRun:
    state: ConsoleState
    ready_s: float | None  # from qemu's start to the 'ready' marker
    result_s: float | None  # from qemu's start to the 'result' marker
    ran_s: float  # how long qemu ran
    tail: list[str]  # the console's last lines, for a failure message


def boot(command: list[str], boot_timeout_s: float, console_log: pathlib.Path, debug: bool) -> BootRun:
    """Boots the VM, streams the tests' output (the whole console when debugging) and logs the console."""
    state = ConsoleState()
    run = BootRun(state, None, None, 0.0, [])
    start = time.monotonic()
    with console_log.open("w") as log, subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                                        stderr=subprocess.STDOUT) as qemu:
        lines: queue.Queue = queue.Queue()
        threading.Thread(target=_read_lines, args=(qemu.stdout, lines), daemon=True).start()
        deadline = start + boot_timeout_s + QEMU_KILL_GRACE_S
        while True:
            try:
                line = lines.get(timeout=max(0.0, deadline - time.monotonic()))
            except queue.Empty:
                qemu.kill()  # timeout(1) should have ended it already; this is the last resort
                break
            if line is None:
                break
            log.write(line + "\n")
            run.tail = (run.tail + [line])[-CONSOLE_TAIL_LINES:]
            shown = state.feed(line)
            if debug or shown is not None:
                print(line if debug else shown, flush=True)
            if run.ready_s is None and state.ready_uptime_s is not None:
                run.ready_s = time.monotonic() - start
            if run.result_s is None and state.result_rc is not None:
                run.result_s = time.monotonic() - start
        qemu.wait()
    run.ran_s = time.monotonic() - start
    return run


def _seconds(value: float | None) -> str:
    return f"{value:.1f} s" if value is not None else "never"


def report(run: BootRun, tests: list[GuestTest], boot_timeout_s: float, console_log: pathlib.Path,
           debug: bool) -> int:
    """Prints the verdicts and returns the harness's exit code."""
    state = run.state
    for outcome in state.outcomes:
        verdict = "passed" if outcome.rc == 0 else f"FAILED (exit {outcome.rc})"
        print(f"vcan-vm: {outcome.name} {verdict} in {outcome.seconds:.2f} s (guest clock)")
    if state.result_rc is None:
        if state.kernel_panic is not None:
            reason = f"the guest kernel panicked ({state.kernel_panic})"
        elif run.ran_s >= boot_timeout_s:
            reason = f"no result within the {boot_timeout_s:.0f} s cap: killed"
        else:
            reason = "the VM ended without the result marker"
        where = f" while {state.running} ran" if state.running else ""
        print(f"vcan-vm: FAILED: {reason}{where}; console log {console_log}, its last lines:", file=sys.stderr)
        if not debug:
            print("\n".join("  | " + line for line in run.tail), file=sys.stderr)
        return EXIT_NO_RESULT
    if state.setup_failure is not None:
        print(f"vcan-vm: FAILED: the guest's setup failed ({state.setup_failure}); no test ran", file=sys.stderr)
        return state.result_rc
    if state.result_rc == 0 and len(state.outcomes) != len(tests):
        print(f"vcan-vm: FAILED: the guest reported success but {len(state.outcomes)} of {len(tests)} tests ran",
              file=sys.stderr)
        return 1
    passed = sum(outcome.rc == 0 for outcome in state.outcomes)
    print(f"vcan-vm: {passed} of {len(tests)} guest tests passed (guest uptime at result "
          f"{state.result_uptime_s:.1f} s)")
    return state.result_rc


def main() -> int:
    arguments = parse_arguments()
    debug = os.environ.get("LEASH_VCAN_DEBUG") == "1"
    shell = os.environ.get("LEASH_VCAN_SHELL") == "1"
    total_start = time.monotonic()
    if not arguments.tests:
        print("vcan-vm: no tests given", file=sys.stderr)
        return EXIT_HARNESS_ERROR
    if shutil.which("qemu-system-x86_64") is None:
        print("vcan-vm: qemu-system-x86_64 is not installed (scripts/setup.sh installs qemu-system-x86)",
              file=sys.stderr)
        return EXIT_HARNESS_ERROR
    arguments.work_dir.mkdir(parents=True, exist_ok=True)
    try:
        kernel_start = time.monotonic()
        kernel = prepare_kernel(arguments.cache_dir, GUEST_MODULES)
        kernel_s = time.monotonic() - kernel_start
        image_start = time.monotonic()
        initramfs = arguments.work_dir / "initramfs.cpio.gz"
        image_bytes = build_image(initramfs, kernel.modules, arguments.tests, arguments.can_utils,
                                  tuple(arguments.programs), tuple(arguments.data))
        image_s = time.monotonic() - image_start
    except (KernelError, ImageError, OSError, subprocess.SubprocessError) as error:
        print(f"vcan-vm: {error}", file=sys.stderr)
        return EXIT_HARNESS_ERROR

    use_pvh = kernel.vmlinux is not None and os.environ.get("LEASH_VCAN_BZIMAGE") != "1"
    boot_image = kernel.vmlinux if use_pvh else kernel.vmlinuz
    command = qemu_command(boot_image, initramfs, arguments.test_timeout_s, shell, arguments.boot_timeout_s)
    print(f"vcan-vm: {kernel.package} ({'PVH vmlinux' if use_pvh else 'bzImage'}), {len(kernel.modules)} modules, "
          f"{len(arguments.tests)} tests, initramfs {image_bytes / 1e6:.1f} MB", flush=True)
    if shell:
        # Interactive: the terminal is the guest's console; nothing is parsed.
        return subprocess.run(command, check=False).returncode
    console_log = arguments.work_dir / "console.log"
    run = boot(command, arguments.boot_timeout_s, console_log, debug)
    print(f"vcan-vm: timings: kernel cache {kernel_s:.1f} s (download {kernel.downloaded_s:.1f} s), "
          f"initramfs {image_s:.1f} s, qemu start to ready {_seconds(run.ready_s)}, to result "
          f"{_seconds(run.result_s)}, qemu ran {run.ran_s:.1f} s, total {time.monotonic() - total_start:.1f} s")
    return report(run, arguments.tests, arguments.boot_timeout_s, console_log, debug)


if __name__ == "__main__":
    sys.exit(main())
