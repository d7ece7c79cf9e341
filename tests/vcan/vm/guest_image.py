"""What goes into the vcan VM's initramfs: busybox, the guest /init, the CAN modules, the tests and the
shared libraries they load (found with ldd, placed at the paths ldd printed, the dynamic loader included).

Layout in the guest:
  /init, /bin/busybox (+ applet links made by /init), /dev/console
  /leash/modules/*.ko and /leash/modules.order   load order, dependencies first
  /leash/tests/NAME and /leash/tests.list        one line per test: NAME [ARGUMENTS...]
  /usr/bin/cansend, candump, cangen              when can-utils are asked for
  /usr/bin/NAME                                  each program given (not run itself; tests start it)
  /leash/data/NAME                               each data file given (made on the host: a memory leash_sil taught)
"""

from __future__ import annotations

import dataclasses
import pathlib
import re
import shutil
import subprocess
import tempfile

from newc_archive import NewcArchive

LDD_TIMEOUT_S = 30
STRIP_TIMEOUT_S = 60
CAN_UTILS = ("cansend", "candump", "cangen")
GUEST_INIT = pathlib.Path(__file__).with_name("guest_init.sh")

# ldd's lines: "libc.so.6 => /lib/x86_64-linux-gnu/libc.so.6 (0x...)" and "/lib64/ld-linux-x86-64.so.2 (0x...)";
# linux-vdso.so.1 has no file and is skipped.
_LDD_LIBRARY = re.compile(r"^\s*(?:\S+\s+=>\s+)?(/\S+)\s+\(0x[0-9a-f]+\)\s*$")
_LDD_NOT_FOUND = re.compile(r"^\s*(\S+)\s+=>\s+not found")


class ImageError(RuntimeError):
    """A file for the image is missing or its libraries cannot be resolved; the message says which."""


@dataclasses.dataclass(frozen=True)
class GuestTest:
    name: str  # its name in the guest's log, and its file name under /leash/tests
    path: pathlib.Path
    arguments: tuple[str, ...] = ()


def shared_libraries(ldd_output: str) -> list[str]:
    """The absolute paths of the libraries in ldd's output; a library ldd could not find is an error."""
    missing = [match.group(1) for line in ldd_output.splitlines() if (match := _LDD_NOT_FOUND.match(line))]
    if missing:
        raise ImageError(f"libraries not found: {', '.join(missing)}")
    return [match.group(1) for line in ldd_output.splitlines() if (match := _LDD_LIBRARY.match(line))]


def _is_elf(path: pathlib.Path) -> bool:
    with path.open("rb") as file:
        return file.read(4) == b"\x7fELF"


def _program_bytes(path: pathlib.Path) -> bytes:
    """The program without its debug sections: they are most of a RelWithDebInfo test's size and only slow the
    image down; the host's copy keeps them for gdb."""
    if not _is_elf(path) or shutil.which("objcopy") is None:
        return path.read_bytes()
    with tempfile.TemporaryDirectory() as folder:
        stripped = pathlib.Path(folder) / path.name
        result = subprocess.run(["objcopy", "--strip-debug", str(path), str(stripped)], capture_output=True,
                                text=True, timeout=STRIP_TIMEOUT_S, check=False)
        return stripped.read_bytes() if result.returncode == 0 else path.read_bytes()


def _add_program(archive: NewcArchive, host_path: pathlib.Path, guest_path: str) -> None:
    if not host_path.is_file():
        raise ImageError(f"{host_path} does not exist (is it built?)")
    archive.file(guest_path, _program_bytes(host_path), executable=True)
    if not _is_elf(host_path):
        return  # a script: its interpreter (/bin/sh) is busybox
    result = subprocess.run(["ldd", str(host_path)], capture_output=True, text=True, timeout=LDD_TIMEOUT_S,
                            check=False)
    if result.returncode != 0:  # "not a dynamic executable": statically linked, nothing to add
        return
    for library in shared_libraries(result.stdout):
        if library not in archive:
            archive.file(library, pathlib.Path(library).resolve().read_bytes(), executable=True)


def build_image(target: pathlib.Path, modules: list[pathlib.Path], tests: list[GuestTest],
                can_utils: bool, programs: tuple[GuestTest, ...] = (), data: tuple[GuestTest, ...] = ()) -> int:
    """Writes the initramfs to target and returns its compressed size in bytes. Programs go to /usr/bin, on
    the guest's PATH, for tests to start; data files to /leash/data, as they are."""
    names = [test.name for test in tests]
    malformed = [name for name in names if not name or "/" in name or name.split() != [name]]
    if malformed:
        raise ImageError(f"test names must be single words without '/': {malformed}")
    duplicates = sorted({name for name in names if names.count(name) > 1})
    if duplicates:
        raise ImageError(f"two tests share the name {', '.join(duplicates)}")
    archive = NewcArchive()
    for folder in ("/bin", "/sbin", "/usr/bin", "/usr/sbin", "/proc", "/sys", "/dev", "/tmp", "/root"):
        archive.directory(folder)
    archive.character_device("/dev/console", 5, 1)  # the kernel opens it for /init before devtmpfs is mounted
    busybox = shutil.which("busybox", path="/bin:/usr/bin")
    if busybox is None:
        raise ImageError("busybox is not installed (scripts/setup.sh installs busybox-static)")
    _add_program(archive, pathlib.Path(busybox), "/bin/busybox")
    archive.file("/init", GUEST_INIT.read_bytes(), executable=True)
    for module in modules:
        archive.file(f"/leash/modules/{module.name}", module.read_bytes())
    archive.file("/leash/modules.order", "".join(module.name + "\n" for module in modules).encode())
    for test in tests:
        _add_program(archive, test.path, f"/leash/tests/{test.name}")
    archive.file("/leash/tests.list", "".join(" ".join((test.name,) + test.arguments) + "\n"
                                              for test in tests).encode())
    for program in programs:
        _add_program(archive, program.path, f"/usr/bin/{program.name}")
    for item in data:
        if not item.path.is_file():
            raise ImageError(f"data file {item.path} does not exist")
        archive.file(f"/leash/data/{item.name}", item.path.read_bytes())
    if can_utils:
        for tool in CAN_UTILS:
            found = shutil.which(tool)
            if found is None:
                raise ImageError(f"{tool} is not installed (scripts/setup.sh installs can-utils)")
            _add_program(archive, pathlib.Path(found), f"/usr/bin/{tool}")
    return archive.write(target)
