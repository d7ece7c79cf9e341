"""leash_telemetry record in another process, for the DDS tests that compare what they receive with a recording."""

import json
import subprocess
from pathlib import Path


def start_recorder(tool: str, domain_id: int, dds_config: str, out: Path) -> subprocess.Popen:
    """Records every topic of the domain into `out` until stop_recorder(), at most 120 s: JSON lines when its name
    ends in .jsonl, else MCAP."""
    return subprocess.Popen(
        [tool, "record", "--domain-id", str(domain_id), "--dds-config", dds_config, "--out", str(out),
         "--format", "jsonl" if out.suffix == ".jsonl" else "mcap", "--until-stdin-closes", "--timeout", "120"],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def stop_recorder(recorder: subprocess.Popen) -> int:
    """Closes its stdin, which ends the recording once the last reliable samples are in; its exit status."""
    try:
        recorder.communicate(input="", timeout=30)
    except subprocess.TimeoutExpired:
        recorder.kill()
        recorder.communicate()
    return recorder.returncode


def read_recording(path: Path) -> dict[str, list[dict]]:
    """The samples' data of a JSON lines recording, topic by topic, in the order received."""
    recorded: dict[str, list[dict]] = {}
    for line in path.read_text().splitlines():
        message = json.loads(line)
        recorded.setdefault(message["topic"], []).append(message["data"])
    return recorded
