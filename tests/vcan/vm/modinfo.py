"""What a kernel module says about itself (its .modinfo ELF section), and the order to load modules in.

Debian's kernel package ships no modules.dep (its postinst runs depmod on the target), so the harness reads
each module's "depends=" entry, which modpost derived from the same symbols depmod would use.
"""

from __future__ import annotations

import struct


class ModinfoError(ValueError):
    """The bytes are not a 64-bit little-endian ELF module with a .modinfo section."""


def _modinfo_section(module: bytes) -> bytes:
    if len(module) < 64 or module[:4] != b"\x7fELF" or module[4] != 2 or module[5] != 1:
        raise ModinfoError("not a 64-bit little-endian ELF file")
    section_offset, = struct.unpack_from("<Q", module, 0x28)
    entry_size, count, names_index = struct.unpack_from("<HHH", module, 0x3A)
    if entry_size < 40 or section_offset + count * entry_size > len(module) or names_index >= count:
        raise ModinfoError("section header table outside the file")

    def header(index: int) -> tuple[int, int, int]:
        base = section_offset + index * entry_size
        name, = struct.unpack_from("<I", module, base)
        offset, size = struct.unpack_from("<QQ", module, base + 24)
        if offset + size > len(module):
            raise ModinfoError(f"section {index} outside the file")
        return name, offset, size

    _, names_offset, names_size = header(names_index)
    names = module[names_offset:names_offset + names_size]
    for index in range(count):
        name, offset, size = header(index)
        if names[name:].split(b"\0", 1)[0] == b".modinfo":
            return module[offset:offset + size]
    raise ModinfoError("no .modinfo section")


def modinfo(module: bytes) -> dict[str, str]:
    """The module's key=value entries (a key given twice, like alias, keeps its last value)."""
    entries = {}
    for entry in _modinfo_section(module).split(b"\0"):
        key, separator, value = entry.partition(b"=")
        if separator:
            entries[key.decode("ascii", "replace")] = value.decode("ascii", "replace")
    return entries


def module_name(module: bytes) -> str:
    return modinfo(module).get("name", "")


def module_depends(module: bytes) -> list[str]:
    """The modules this one needs loaded first, with '_' for '-' as the kernel names them."""
    depends = modinfo(module).get("depends", "")
    return [name.replace("-", "_") for name in depends.split(",") if name]


def load_order(depends: dict[str, list[str]]) -> list[str]:
    """Every module after the modules it depends on; names sorted where the order is free, so it is stable."""
    order: list[str] = []

    def visit(name: str, path: tuple[str, ...]) -> None:
        if name in path:
            raise ModinfoError(f"module dependency cycle: {' -> '.join(path + (name,))}")
        if name in order:
            return
        if name not in depends:
            raise ModinfoError(f"{path[-1]} depends on {name}, which is not among the modules")
        for dependency in depends[name]:
            visit(dependency, path + (name,))
        order.append(name)

    for name in sorted(depends):
        visit(name, ())
    return order
