"""The vcan harness's host-side parts, without a VM: modinfo parsing, module order, ldd output, the initramfs
archive (read back with cpio(1), an independent reader) and the console protocol."""

import gzip
import lzma
import pathlib
import struct
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).parent))

from console_protocol import ConsoleState  # noqa: E402
from guest_image import ImageError, shared_libraries  # noqa: E402
from kernel_image import has_pvh_entry, pvh_vmlinux  # noqa: E402
from modinfo import ModinfoError, load_order, modinfo, module_depends, module_name  # noqa: E402
from newc_archive import NewcArchive  # noqa: E402

HOST_ELF = pathlib.Path(shutil.which("true") or "/bin/true")


def elf_with_modinfo(folder: pathlib.Path, entries: bytes) -> bytes:
    """A real ELF file (the host's true(1)) with a .modinfo section added by objcopy, as modpost would."""
    section = folder / "modinfo.bin"
    section.write_bytes(entries)
    module = folder / "module.ko"
    subprocess.run(["objcopy", "--add-section", f".modinfo={section}", str(HOST_ELF), str(module)], check=True,
                   timeout=30)
    return module.read_bytes()


def elf_with_note(name: bytes, note_type: int) -> bytes:
    """A minimal 64-bit ELF: the file header, one PT_NOTE program header and the note it points to."""
    padded_name = name + b"\0" * (-len(name) % 4)
    note = struct.pack("<III", len(name), 4, note_type) + padded_name + b"\0" * 4
    header = (b"\x7fELF\x02\x01\x01" + b"\0" * 9 + struct.pack("<HHIQQQIHHHHHH", 2, 62, 1, 0, 64, 0, 0, 64, 56, 1,
                                                              0, 0, 0))
    program_header = struct.pack("<IIQQQQQQ", 4, 4, 120, 0, 0, len(note), len(note), 4)
    return header + program_header + note


def bzimage(payload: bytes) -> bytes:
    """A bzImage as the boot protocol lays it out: setup sectors with the header, then the payload."""
    setup = bytearray(3 * 512)
    setup[0x1F1] = 2  # setup sectors after the boot sector
    setup[0x202:0x206] = b"HdrS"
    struct.pack_into("<H", setup, 0x206, 0x020F)
    struct.pack_into("<II", setup, 0x248, 16, len(payload))
    return bytes(setup) + b"\0" * 16 + payload + b"\0" * 32


class KernelImageTest(unittest.TestCase):
    def test_an_xz_payload_with_the_pvh_note_is_unpacked(self):
        kernel = elf_with_note(b"Xen", 18)
        self.assertTrue(has_pvh_entry(kernel))
        self.assertEqual(pvh_vmlinux(bzimage(lzma.compress(kernel, format=lzma.FORMAT_XZ))), kernel)

    def test_a_kernel_without_the_pvh_note_boots_as_bzimage(self):
        for other_note in (elf_with_note(b"Xen", 6), elf_with_note(b"GNU", 18)):
            self.assertFalse(has_pvh_entry(other_note))
            self.assertIsNone(pvh_vmlinux(bzimage(gzip.compress(other_note))))
        self.assertFalse(has_pvh_entry(HOST_ELF.read_bytes()))

    def test_an_unknown_compression_or_no_bzimage_boots_as_bzimage(self):
        kernel = elf_with_note(b"Xen", 18)
        self.assertIsNone(pvh_vmlinux(bzimage(b"\x28\xb5\x2f\xfd" + kernel)))  # zstd's magic
        self.assertIsNone(pvh_vmlinux(bzimage(b"\xfd7zXZ\x00 truncated")))
        self.assertIsNone(pvh_vmlinux(kernel))


class ModinfoTest(unittest.TestCase):
    def test_reads_name_and_dependencies_with_underscores(self):
        with tempfile.TemporaryDirectory() as folder:
            module = elf_with_modinfo(pathlib.Path(folder),
                                      b"license=GPL\0depends=can-dev,can\0name=vcan\0vermagic=6.1.0 SMP\0")
        self.assertEqual(module_name(module), "vcan")
        self.assertEqual(module_depends(module), ["can_dev", "can"])
        self.assertEqual(modinfo(module)["vermagic"], "6.1.0 SMP")

    def test_an_empty_depends_entry_is_no_dependency(self):
        with tempfile.TemporaryDirectory() as folder:
            module = elf_with_modinfo(pathlib.Path(folder), b"depends=\0name=can\0")
        self.assertEqual(module_depends(module), [])

    def test_a_file_that_is_no_module_is_an_error(self):
        with self.assertRaisesRegex(ModinfoError, "no .modinfo section"):
            modinfo(HOST_ELF.read_bytes())
        with self.assertRaisesRegex(ModinfoError, "not a 64-bit"):
            modinfo(b"#!/bin/sh\necho not an ELF file at all, but long enough to pass a size check\n")
        with self.assertRaisesRegex(ModinfoError, "not a 64-bit"):
            modinfo(HOST_ELF.read_bytes()[:40])


class LoadOrderTest(unittest.TestCase):
    def test_dependencies_come_first(self):
        # The CAN modules of Debian 12's 6.1 kernel, as their modinfo names them.
        depends = {"vcan": ["can_dev"], "can_raw": ["can"], "can": [], "can_dev": []}
        self.assertEqual(load_order(depends), ["can", "can_dev", "can_raw", "vcan"])

    def test_a_chain_is_loaded_from_its_end(self):
        self.assertEqual(load_order({"a": ["b"], "b": ["c"], "c": []}), ["c", "b", "a"])

    def test_a_cycle_or_a_missing_module_is_an_error(self):
        with self.assertRaisesRegex(ModinfoError, "cycle: a -> b -> a"):
            load_order({"a": ["b"], "b": ["a"]})
        with self.assertRaisesRegex(ModinfoError, "a depends on gone"):
            load_order({"a": ["gone"]})


class SharedLibrariesTest(unittest.TestCase):
    def test_libraries_and_the_loader_but_not_the_vdso(self):
        output = ("\tlinux-vdso.so.1 (0x00007ffd3b9f1000)\n"
                  "\tlibstdc++.so.6 => /lib/x86_64-linux-gnu/libstdc++.so.6 (0x00007f7c1c000000)\n"
                  "\tlibc.so.6 => /lib/x86_64-linux-gnu/libc.so.6 (0x00007f7c1be1f000)\n"
                  "\t/lib64/ld-linux-x86-64.so.2 (0x00007f7c1c4d9000)\n")
        self.assertEqual(shared_libraries(output), ["/lib/x86_64-linux-gnu/libstdc++.so.6",
                                                    "/lib/x86_64-linux-gnu/libc.so.6",
                                                    "/lib64/ld-linux-x86-64.so.2"])

    def test_a_library_not_found_is_an_error(self):
        with self.assertRaisesRegex(ImageError, "libgone.so.1"):
            shared_libraries("\tlibgone.so.1 => not found\n\t/lib64/ld-linux-x86-64.so.2 (0x00007f7c1c4d9000)\n")


class NewcArchiveTest(unittest.TestCase):
    def cpio(self, archive: bytes, *arguments: str) -> str:
        result = subprocess.run(["cpio", "--quiet", *arguments], input=archive, capture_output=True, check=True,
                                timeout=30)
        return result.stdout.decode()

    def test_cpio_reads_back_files_folders_and_the_console_device(self):
        archive = NewcArchive()
        archive.file("/init", b"#!/bin/busybox sh\n", executable=True)
        archive.file("/leash/tests.list", b"test_vcan_socket --use-colour no\n")
        archive.character_device("/dev/console", 5, 1)
        with tempfile.TemporaryDirectory() as folder:
            target = pathlib.Path(folder) / "initramfs.cpio.gz"
            size = archive.write(target)
            self.assertEqual(size, target.stat().st_size)
            data = gzip.decompress(target.read_bytes())

        listing = {line.split()[-1]: line for line in self.cpio(data, "-itv").splitlines()}
        self.assertEqual(sorted(listing), ["dev", "dev/console", "init", "leash", "leash/tests.list"])
        self.assertTrue(listing["init"].startswith("-rwxr-xr-x"))
        self.assertTrue(listing["leash"].startswith("drwxr-xr-x"))
        self.assertTrue(listing["dev/console"].startswith("crw-------"))
        self.assertIn("5,", listing["dev/console"])
        self.assertEqual(self.cpio(data, "-i", "--to-stdout", "leash/tests.list"),
                         "test_vcan_socket --use-colour no\n")

    def test_a_path_given_twice_with_other_content_is_an_error(self):
        archive = NewcArchive()
        archive.file("/leash/tests/a", b"one")
        archive.file("/leash/tests/a", b"one")
        with self.assertRaisesRegex(ValueError, "already in the archive"):
            archive.file("/leash/tests/a", b"two")
        with self.assertRaisesRegex(ValueError, "bad guest path"):
            archive.file("/leash/../etc", b"")


class ConsoleProtocolTest(unittest.TestCase):
    def test_a_boot_with_one_passing_and_one_failing_test(self):
        console = ["SeaBIOS (version 1.16.2-debian-1.16.2-1)",
                   "Booting from ROM..leash-vcan: ready uptime_s=1.99",
                   "leash-vcan: begin test_vcan_socket",
                   "All tests passed (30 assertions in 5 test cases)",
                   "leash-vcan: end test_vcan_socket rc=0 seconds=0.12",
                   "[    2.1] a kernel message between two tests",
                   "leash-vcan: begin can_utils_sanity",
                   "FAILED: expected candump to print something",
                   "leash-vcan: end can_utils_sanity rc=1 seconds=5.2",
                   "leash-vcan: result rc=1 uptime_s=7.40",
                   "[    7.5] reboot: Power down"]
        state = ConsoleState()
        shown = [state.feed(line) for line in console]
        self.assertEqual(shown, [None, "leash-vcan: ready uptime_s=1.99", console[2], console[3], console[4], None,
                                 console[6], console[7], console[8], console[9], None])
        self.assertEqual(state.ready_uptime_s, 1.99)
        self.assertEqual([(o.name, o.rc, o.seconds) for o in state.outcomes],
                         [("test_vcan_socket", 0, 0.12), ("can_utils_sanity", 1, 5.2)])
        self.assertEqual((state.result_rc, state.result_uptime_s), (1, 7.4))
        self.assertIsNone(state.kernel_panic)

    def test_a_panic_while_a_test_runs_leaves_no_result(self):
        state = ConsoleState()
        for line in ["leash-vcan: ready uptime_s=2.0", "leash-vcan: begin test_vcan_socket",
                     "[    2.4] Kernel panic - not syncing: Attempted to kill init! exitcode=0x00000000"]:
            state.feed(line)
        self.assertEqual(state.running, "test_vcan_socket")
        self.assertIsNone(state.result_rc)
        self.assertEqual(state.kernel_panic, "Kernel panic - not syncing: Attempted to kill init! exitcode=0x00000000")

    def test_a_setup_failure_is_named(self):
        state = ConsoleState()
        for line in ["leash-vcan: setup failed: insmod vcan.ko", "leash-vcan: result rc=2 uptime_s=1.9"]:
            state.feed(line)
        self.assertEqual(state.setup_failure, "insmod vcan.ko")
        self.assertEqual(state.result_rc, 2)
        self.assertEqual(state.outcomes, [])


if __name__ == "__main__":
    unittest.main()
