"""A gzip'd cpio "newc" archive, the format the kernel unpacks as its initramfs.

Written here rather than with cpio(1) so device nodes (/dev/console) need no root and owners are always 0:0.
"""

from __future__ import annotations

import gzip
import pathlib
import stat

_MAGIC = b"070701"


def _entry(name: str, mode: int, data: bytes, inode: int, rdev: tuple[int, int] = (0, 0)) -> bytes:
    encoded = name.encode() + b"\0"
    fields = [inode, mode, 0, 0, 2 if stat.S_ISDIR(mode) else 1, 0, len(data), 0, 0, rdev[0], rdev[1],
              len(encoded), 0]
    header = _MAGIC + b"".join(b"%08X" % field for field in fields) + encoded
    return header + b"\0" * (-len(header) % 4) + data + b"\0" * (-len(data) % 4)


class NewcArchive:
    """Collects directories, files and character devices by their absolute path in the guest."""

    def __init__(self) -> None:
        self._entries: dict[str, tuple[int, bytes, tuple[int, int]]] = {}

    def _add(self, path: str, mode: int, data: bytes = b"", rdev: tuple[int, int] = (0, 0)) -> None:
        relative = path.strip("/")
        if not relative or ".." in relative.split("/"):
            raise ValueError(f"bad guest path {path!r}")
        parent = relative.rpartition("/")[0]
        if parent and parent not in self._entries:
            self.directory(parent)
        existing = self._entries.get(relative)
        if existing is not None and (existing[0], existing[1]) != (mode, data):
            raise ValueError(f"{path} is already in the archive with other content")
        self._entries[relative] = (mode, data, rdev)

    def directory(self, path: str) -> None:
        self._add(path, stat.S_IFDIR | 0o755)

    def file(self, path: str, data: bytes, executable: bool = False) -> None:
        self._add(path, stat.S_IFREG | (0o755 if executable else 0o644), data)

    def character_device(self, path: str, major: int, minor: int) -> None:
        self._add(path, stat.S_IFCHR | 0o600, rdev=(major, minor))

    def __contains__(self, path: str) -> bool:
        return path.strip("/") in self._entries

    def write(self, target: pathlib.Path) -> int:
        """Writes the archive gzip'd (fast level: the guest decompresses it under emulation); returns its size."""
        archive = b"".join(_entry(name, mode, data, inode, rdev)
                           for inode, (name, (mode, data, rdev)) in enumerate(self._entries.items(), start=1))
        archive += _entry("TRAILER!!!", 0, b"", 0)
        compressed = gzip.compress(archive, compresslevel=1, mtime=0)
        target.write_bytes(compressed)
        return len(compressed)
