"""Debian's kernel for the vcan VM: fetched once with apt, unpacked once, then served from the cache folder.

The cache holds the package as downloaded (linux-image-*.deb) and, beside it, a folder named after the package
file with vmlinuz, its uncompressed vmlinux when that can boot through PVH (kernel_image.py), the wanted modules
and their dependencies (decompressed to plain .ko, so busybox's insmod needs no decompressor) and modules.order,
the order to load them in. A folder without its "complete" stamp is
a run that was interrupted: it is unpacked again. Once both exist, nothing here touches apt or the network.
"""

from __future__ import annotations

import dataclasses
import lzma
import os
import pathlib
import shutil
import subprocess
import tarfile
import tempfile
import time

from kernel_image import pvh_vmlinux
from modinfo import ModinfoError, load_order, module_depends, module_name

# The metapackage whose dependency names the current ABI's image (linux-image-6.1.0-N-amd64 on Debian 12).
KERNEL_METAPACKAGE = "linux-image-amd64"
APT_TIMEOUT_S = 120
DOWNLOAD_TIMEOUT_S = 600
UNPACK_TIMEOUT_S = 300
COMPLETE_STAMP = "complete"
CACHE_LAYOUT = 2  # raised when the unpacked folder's contents change, so older caches unpack again


class KernelError(RuntimeError):
    """The kernel package could not be resolved, downloaded or unpacked; the message says why."""


@dataclasses.dataclass(frozen=True)
class Kernel:
    vmlinuz: pathlib.Path  # the bzImage, as a boot loader would load it
    vmlinux: pathlib.Path | None  # the same kernel uncompressed, for qemu's PVH boot; None when it cannot
    modules: list[pathlib.Path]  # in load order, dependencies first
    package: str  # the .deb file's name, for the log
    downloaded_s: float  # time spent downloading in this run: 0 on a warm cache


def _run(command: list[str], timeout_s: float, cwd: str | None = None) -> subprocess.CompletedProcess[str]:
    try:
        return subprocess.run(command, cwd=cwd, capture_output=True, text=True, timeout=timeout_s, check=False)
    except subprocess.TimeoutExpired as error:
        raise KernelError(f"{' '.join(command)} did not finish within {timeout_s:.0f} s") from error
    except FileNotFoundError as error:
        raise KernelError(f"{command[0]} is not installed (scripts/setup.sh installs it)") from error


def _refresh_apt_lists() -> None:
    """apt-get update, when the lists are missing or older than the mirror; only root can."""
    if os.geteuid() != 0:
        raise KernelError("apt cannot resolve or fetch the kernel package; run `apt-get update` as root, then retry")
    print("vcan-vm: refreshing apt's package lists (apt-get update)", flush=True)
    result = _run(["apt-get", "update", "-qq"], APT_TIMEOUT_S)
    if result.returncode != 0:
        raise KernelError(f"apt-get update failed: {result.stderr.strip()}")


def _resolve_image_package() -> str:
    """The image package the metapackage depends on, from apt's metadata, so no ABI number is hard-coded."""
    result = _run(["apt-cache", "depends", KERNEL_METAPACKAGE], APT_TIMEOUT_S)
    for line in result.stdout.splitlines():
        field, _, value = line.strip().partition(":")
        if field == "Depends" and value.strip().startswith("linux-image-"):
            return value.strip()
    raise KernelError(f"apt knows no image package behind {KERNEL_METAPACKAGE}: {result.stderr.strip()}")


def _download(cache_dir: pathlib.Path) -> pathlib.Path:
    package = _resolve_image_package()
    # Into a temporary folder first, so an interrupted download never leaves a .deb the next run would trust.
    with tempfile.TemporaryDirectory(dir=cache_dir, prefix="download-") as staging:
        # As root, apt would hand the folder to its _apt user and warn that it cannot.
        sandbox = ["-o", "APT::Sandbox::User=root"] if os.geteuid() == 0 else []
        result = _run(["apt-get", "download", "-qq", *sandbox, package], DOWNLOAD_TIMEOUT_S, cwd=staging)
        debs = list(pathlib.Path(staging).glob("*.deb"))
        if result.returncode != 0 or len(debs) != 1:
            raise KernelError(f"apt-get download {package} failed: {result.stderr.strip()}")
        target = cache_dir / debs[0].name
        debs[0].rename(target)
    return target


def _cached_package(cache_dir: pathlib.Path) -> pathlib.Path | None:
    debs = sorted(cache_dir.glob("linux-image-*.deb"))
    return debs[-1] if debs else None


def _plain_module(name: str, data: bytes) -> bytes:
    if name.endswith(".ko"):
        return data
    if name.endswith(".ko.xz"):
        return lzma.decompress(data)
    raise KernelError(f"module {name}: unsupported compression (the harness handles .ko and .ko.xz)")


def _is_module(member_name: str) -> bool:
    return member_name.endswith((".ko", ".ko.xz", ".ko.zst", ".ko.gz"))


def _safe_module_name(data: bytes) -> str:
    try:
        return module_name(data)
    except ModinfoError as error:
        raise KernelError(f"unreadable module: {error}") from error


def _stamp_text(deb: pathlib.Path, wanted_modules: list[str]) -> str:
    """What an unpacked folder was made from: another package or another module list unpacks again."""
    return f"layout {CACHE_LAYOUT}\n{deb.name}\n{' '.join(sorted(wanted_modules))}\n"


def _scan_package(deb: pathlib.Path, wanted: set[str], loaded: dict[str, tuple[str, bytes]]) -> bytes | None:
    """One streamed pass over the package's files: keeps vmlinuz and every wanted module not yet loaded, and
    adds each loaded module's dependencies to wanted. Leaving the with-block closes the pipe, so dpkg-deb ends
    even when a bad member raises."""
    vmlinuz = None
    command = ["timeout", str(UNPACK_TIMEOUT_S), "dpkg-deb", "--fsys-tarfile", str(deb)]
    with subprocess.Popen(command, stdout=subprocess.PIPE) as unpacker:
        try:
            with tarfile.open(fileobj=unpacker.stdout, mode="r|") as archive:
                for member in archive:
                    base = pathlib.PurePosixPath(member.name).name
                    if not member.isfile():
                        continue
                    if base.startswith("vmlinuz-"):
                        vmlinuz = archive.extractfile(member).read()  # type: ignore[union-attr]
                    name = base.split(".ko")[0].replace("-", "_")
                    if _is_module(base) and name in wanted and name not in loaded:
                        data = _plain_module(base, archive.extractfile(member).read())  # type: ignore[union-attr]
                        if _safe_module_name(data) != name:
                            raise KernelError(f"{member.name}: its modinfo names {_safe_module_name(data)!r}")
                        loaded[name] = (base.split(".ko")[0] + ".ko", data)
                        wanted.update(module_depends(data))
        except tarfile.TarError as error:
            raise KernelError(f"{deb.name} is no readable package: {error}") from error
    if unpacker.returncode != 0:
        raise KernelError(f"dpkg-deb --fsys-tarfile {deb.name} failed (exit {unpacker.returncode})")
    return vmlinuz


def _unpack(deb: pathlib.Path, wanted_modules: list[str], target: pathlib.Path) -> None:
    """Copies vmlinuz and the wanted modules with every module they depend on out of the package.

    The package ships no modules.dep (Debian's postinst runs depmod), so dependencies come from each module's
    own modinfo "depends=" field, the list depmod itself would have written. A dependency that the stream had
    passed before its dependent was read is picked up by another pass (rare; a few at most).
    """
    wanted = {name.replace("-", "_") for name in wanted_modules}
    loaded: dict[str, tuple[str, bytes]] = {}  # module name -> (file name, plain .ko bytes)
    vmlinuz = None
    for _ in range(8):
        vmlinuz = _scan_package(deb, wanted, loaded) or vmlinuz
        if wanted <= loaded.keys():
            break
    missing = sorted(wanted - loaded.keys())
    if missing or vmlinuz is None:
        raise KernelError(f"{deb.name} lacks {', '.join(missing) or 'vmlinuz'}")
    try:
        order = load_order({name: module_depends(data) for name, (_, data) in loaded.items()})
    except ModinfoError as error:
        raise KernelError(f"{deb.name}: {error}") from error
    (target / "modules").mkdir(parents=True)
    (target / "vmlinuz").write_bytes(vmlinuz)
    vmlinux = pvh_vmlinux(vmlinuz)
    if vmlinux is not None:
        (target / "vmlinux").write_bytes(vmlinux)
    for name in order:
        (target / "modules" / loaded[name][0]).write_bytes(loaded[name][1])
    (target / "modules.order").write_text("".join(loaded[name][0] + "\n" for name in order))
    (target / COMPLETE_STAMP).write_text(_stamp_text(deb, wanted_modules))


def prepare_kernel(cache_dir: pathlib.Path, wanted_modules: list[str]) -> Kernel:
    """The cached kernel and modules, downloading and unpacking only what the cache lacks."""
    cache_dir.mkdir(parents=True, exist_ok=True)
    deb = _cached_package(cache_dir)
    downloaded_s = 0.0
    if deb is None:
        start = time.monotonic()
        print(f"vcan-vm: no kernel package in {cache_dir}; downloading it once", flush=True)
        try:
            deb = _download(cache_dir)
        except KernelError:
            _refresh_apt_lists()
            deb = _download(cache_dir)
        downloaded_s = time.monotonic() - start
        print(f"vcan-vm: downloaded {deb.name} ({deb.stat().st_size / 1e6:.1f} MB) in {downloaded_s:.1f} s",
              flush=True)
    unpacked = cache_dir / deb.name.removesuffix(".deb")
    stamp = unpacked / COMPLETE_STAMP
    if not stamp.exists() or stamp.read_text() != _stamp_text(deb, wanted_modules):
        shutil.rmtree(unpacked, ignore_errors=True)
        _unpack(deb, wanted_modules, unpacked)
    modules = [unpacked / "modules" / line for line in (unpacked / "modules.order").read_text().split()]
    vmlinux = unpacked / "vmlinux"
    return Kernel(vmlinuz=unpacked / "vmlinuz", vmlinux=vmlinux if vmlinux.exists() else None, modules=modules,
                  package=deb.name, downloaded_s=downloaded_s)
