"""Every document the repository cites is in the repository: a clone must stand on its own.

Scans the source and documentation files for citations of Markdown files (`docs/model.md`, `[sil](sil.md)`,
`../runtime.md`) and of anything in the folder beside the repository, and fails naming each file and line whose
citation resolves to nothing the repository holds. A citation resolves against the citing file's folder, the
repository's root or docs/. The one cross-check outside the repository that is allowed is ODrive's own DBC, which
the CAN tests read when it is there and skip otherwise (docs/can/protocol.md).
"""

import os
import re
import unittest
from pathlib import Path

ROOT = Path(os.environ.get("LEASH_SOURCE_ROOT", Path(__file__).resolve().parents[3]))
SCANNED_SUFFIXES = {".md", ".hpp", ".cpp", ".h", ".py", ".sh", ".txt", ".yaml", ".yml", ".in", ".cmake", ".json"}
SKIPPED_FOLDERS = {".git", "build", "out", "__pycache__"}
MARKDOWN_CITATION = re.compile(r"(?<![\w/.-])((?:\.\./|\./)*[\w][\w./-]*\.md)\b")
# The folder beside the repository, spelt in pieces so that this file does not cite it itself.
BESIDE = ".." + "/" + "shared"
OUTSIDE_CITATION = re.compile(re.escape(BESIDE) + r"\b[\w./-]*")
# Installed paths and the names of other projects' files, not citations of this repository's.
NOT_CITATIONS = {"/usr/share/doc/leash/deploy.md"}
ALLOWED_OUTSIDE = {BESIDE + "/reference/odrive-cansimple.dbc"}


def scanned_files() -> list[Path]:
    files = []
    for folder, subfolders, names in os.walk(ROOT):
        subfolders[:] = [name for name in subfolders if name not in SKIPPED_FOLDERS]
        files += [Path(folder) / name for name in names
                  if Path(name).suffix in SCANNED_SUFFIXES or name == "CMakeLists.txt"]
    return sorted(files)


def resolves(citing: Path, cited: str) -> bool:
    """The citation names a file inside the repository (one beside it does not count)."""
    root = ROOT.resolve()
    for base in (citing.parent, ROOT, ROOT / "docs"):
        target = (base / cited).resolve()
        if target.is_relative_to(root) and target.is_file():
            return True
    return False


def missing_citations() -> list[str]:
    problems = []
    for path in scanned_files():
        if path.resolve() == Path(__file__).resolve():
            continue
        try:
            lines = path.read_text(encoding="utf-8").splitlines()
        except UnicodeDecodeError:
            continue
        for number, line in enumerate(lines, start=1):
            where = f"{path.relative_to(ROOT)}:{number}"
            cited_here = dict.fromkeys(match.group(1) for match in MARKDOWN_CITATION.finditer(line)
                                       if line[max(0, match.start() - 1):match.start()] != "/")
            for cited in cited_here:
                if cited not in NOT_CITATIONS and not resolves(path, cited):
                    problems.append(f"{where}: cites {cited}, which the repository does not have")
            for outside in dict.fromkeys(match.group(0).rstrip(".") for match in OUTSIDE_CITATION.finditer(line)):
                if outside not in ALLOWED_OUTSIDE:
                    problems.append(f"{where}: cites {outside}, outside the repository")
    return problems


class Citations(unittest.TestCase):
    def test_every_cited_document_is_in_the_repository(self):
        problems = missing_citations()
        self.assertEqual(problems, [], "\n" + "\n".join(problems))

    def test_a_missing_citation_is_found(self):
        """The scan itself: a file citing a document that is not there is reported, one that is there is not."""
        probe = ROOT / "docs" / "citation-probe.md"
        old_design = "DESIGN" + ".md"
        outside = f"{BESIDE}/{old_design}"
        probe.write_text(f"See [the design](design.md), {old_design} and {outside}.\n", encoding="utf-8")
        try:
            problems = [problem for problem in missing_citations() if problem.startswith("docs/citation-probe.md")]
        finally:
            probe.unlink()
        self.assertEqual(problems, [
            f"docs/citation-probe.md:1: cites {old_design}, which the repository does not have",
            f"docs/citation-probe.md:1: cites {outside}, which the repository does not have",
            f"docs/citation-probe.md:1: cites {outside}, outside the repository",
        ])


if __name__ == "__main__":
    unittest.main()
