"""The uncompressed kernel inside Debian's vmlinuz, for a PVH boot.

Under TCG, the bzImage spends about 5 s decompressing itself before the kernel's first line; qemu boots the
uncompressed ELF directly through its PVH entry point (the Xen note XEN_ELFNOTE_PHYS32_ENTRY, present when the
kernel has CONFIG_PVH, as Debian's does), which saves those seconds on every boot. The harness decompresses
once, into the cache, and falls back to the bzImage when any step does not apply.
"""

from __future__ import annotations

import gzip
import lzma
import struct
import zlib

_XEN_ELFNOTE_PHYS32_ENTRY = 18
_PT_NOTE = 4


def _payload(bzimage: bytes) -> bytes | None:
    """The compressed kernel, located by the boot protocol header (version 2.08 and later)."""
    if len(bzimage) < 0x250 or bzimage[0x202:0x206] != b"HdrS":
        return None
    version, = struct.unpack_from("<H", bzimage, 0x206)
    if version < 0x0208:
        return None
    setup_sectors = bzimage[0x1F1] or 4
    offset, length = struct.unpack_from("<II", bzimage, 0x248)
    start = (setup_sectors + 1) * 512 + offset
    return bzimage[start:start + length] if start + length <= len(bzimage) else None


def _decompress(payload: bytes) -> bytes | None:
    try:
        if payload.startswith(b"\xfd7zXZ\x00"):
            return lzma.LZMADecompressor().decompress(payload)  # trailing size bytes follow the stream
        if payload.startswith(b"\x1f\x8b"):
            return gzip.decompress(payload)
    except (lzma.LZMAError, OSError, EOFError, zlib.error):
        return None
    return None  # zstd, lz4, bzip2: no decompressor in Python's standard library here


def has_pvh_entry(elf: bytes) -> bool:
    """True when the 64-bit ELF carries the Xen note qemu's PVH loader looks for."""
    if len(elf) < 64 or elf[:4] != b"\x7fELF" or elf[4] != 2 or elf[5] != 1:
        return False
    headers_offset, = struct.unpack_from("<Q", elf, 0x20)
    header_size, count = struct.unpack_from("<HH", elf, 0x36)
    for index in range(count):
        base = headers_offset + index * header_size
        if base + 56 > len(elf):
            return False
        kind, = struct.unpack_from("<I", elf, base)
        offset, = struct.unpack_from("<Q", elf, base + 8)
        size, = struct.unpack_from("<Q", elf, base + 32)
        if kind != _PT_NOTE:
            continue
        position, end = offset, min(offset + size, len(elf))
        while position + 12 <= end:
            name_size, description_size, note_type = struct.unpack_from("<III", elf, position)
            name = elf[position + 12:position + 12 + name_size].rstrip(b"\0")
            if name == b"Xen" and note_type == _XEN_ELFNOTE_PHYS32_ENTRY:
                return True
            position += 12 + (name_size + 3) // 4 * 4 + (description_size + 3) // 4 * 4
    return False


def pvh_vmlinux(bzimage: bytes) -> bytes | None:
    """The uncompressed kernel when it can boot through PVH; None means boot the bzImage."""
    payload = _payload(bzimage)
    elf = _decompress(payload) if payload is not None else None
    return elf if elf is not None and has_pvh_entry(elf) else None
