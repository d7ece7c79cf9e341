"""For the DDS tests that run leash_runtime: its robot.yaml (in-memory devices, the synthetic camera, telemetry on
over the loopback config, and optionally remote teaching over DDS Security; docs/runtime.md) and its exit report."""

from pathlib import Path


def write_runtime_config(folder: Path, rate_hz: int, telemetry_domain_id: int, dds_config: str,
                         remote_teaching: tuple[Path, int] | None = None) -> Path:
    """Writes folder/robot.yaml and returns its path. remote_teaching: (credentials folder, teaching domain id)."""
    joystick = ""
    if remote_teaching is not None:
        credentials, teaching_domain_id = remote_teaching
        joystick = f"""joystick:
  source: remote
  credentials: {credentials}
  domain_id: {teaching_domain_id}
  cyclone_config: {dds_config}
"""
    config = folder / "robot.yaml"
    config.write_text(f"""version: 1
devices: in_memory
camera:
  source: synthetic
{joystick}control:
  rate_hz: {rate_hz}
memory:
  file: {folder / "memory.leash"}
telemetry:
  enabled: true
  domain_id: {telemetry_domain_id}
  cyclone_config: {dds_config}
""")
    return config


def runtime_report(output: str) -> dict[str, str]:
    """The runtime's exit report: its key=value lines."""
    return dict(line.split("=", 1) for line in output.splitlines() if "=" in line and " " not in line)
