"""The malformed-input corpus through the command-line tool: every file under tests/data/*/malformed (MAP decks,
MoorDyn decks of every layout, driver files, motion files) is rejected with exit status 2 and a
"file:line: message" on stderr, at the line its folder's README.md names; none crashes or hangs."""

import os
import pathlib
import re
import subprocess

import pytest

EXE = os.environ["MOORSIM_EXE"]
SOURCE = pathlib.Path(os.environ["MOORSIM_SOURCE_DIR"])
SHARED = pathlib.Path(os.environ["MOORSIM_SHARED_DIR"])
DATA = SOURCE / "tests" / "data"


def expected_lines(readme):
    """The line column of a README table: | `file` | line | what |."""
    table = {}
    if readme.exists():
        for row in readme.read_text(encoding="utf-8").splitlines():
            m = re.match(r"\|\s*`([^`]+)`\s*\|\s*(\d+)\s*\|", row)
            if m:
                table[m.group(1)] = int(m.group(2))
    return table


def cases():
    out = []
    for folder, kind in (("map/malformed", "map"), ("moordyn/malformed", "moordyn"), ("driver/malformed", "driver")):
        directory = DATA / folder
        readme = directory / "README.md"
        if not readme.exists():
            readme = directory.parent / "README.md"
        lines = expected_lines(readme)
        for path in sorted(directory.iterdir()):
            if path.is_file() and path.suffix in (".dat", ".inp") and path.name != "README.md":
                out.append(pytest.param(kind, path, lines.get(path.name), id=f"{kind}/{path.name}"))
    return out


def command(kind, path, tmp_path):
    if kind == "map":
        depth = [] if path.name.startswith("depth_without") else ["--depth", "320"]
        return [EXE, "statics", str(path), *depth]
    if kind == "moordyn":
        return [EXE, "statics", str(path)]
    if path.suffix == ".inp":
        return [EXE, "run", str(path), "--quiet"]
    # A motion file: drive the OC3 deck with it.
    return [EXE, "simulate", str(SHARED / "validation" / "oc3-hywind" / "lines.txt"), "--tmax", "0.1",
            "--dt-coupling", "0.05", "--motion", str(path), "--out", str(tmp_path), "--quiet"]


def test_corpus_has_at_least_forty_inputs():
    assert len(cases()) >= 40


@pytest.mark.parametrize("kind,path,line", cases())
def test_malformed_input_is_rejected_with_file_and_line(kind, path, line, tmp_path):
    proc = subprocess.run(command(kind, path, tmp_path), capture_output=True, text=True, timeout=60,
                          stdin=subprocess.DEVNULL)
    assert proc.returncode == 2, f"exit {proc.returncode}\n--- stderr\n{proc.stderr}"
    # The message names the file at fault: the input itself, or a file it refers to (a tension curve).
    match = re.search(r"error: (\S+?):(\d+): \S", proc.stderr)
    assert match, f"no 'file:line: message' on stderr:\n{proc.stderr}"
    assert match.group(1) == str(path) or pathlib.Path(match.group(1)).parent.parent == path.parent.parent \
        or path.parent in pathlib.Path(match.group(1)).parents, proc.stderr
    if line is not None:
        assert int(match.group(2)) == line, proc.stderr
