"""The malformed-input corpus of tests/data/*/malformed (MAP and MoorDyn decks) through the Python API: each
raises moorsim.InputError carrying the file and the line its folder's README.md names, as the CLI reports them
(tests/cli/test_cli_corpus.py)."""

import os
import pathlib
import re

import pytest

import moorsim

DATA = pathlib.Path(os.environ["MOORSIM_SOURCE_DIR"]) / "tests" / "data"


def expected_lines(readme):
    table = {}
    if readme.exists():
        for row in readme.read_text(encoding="utf-8").splitlines():
            m = re.match(r"\|\s*`([^`]+)`\s*\|\s*(\d+)\s*\|", row)
            if m:
                table[m.group(1)] = int(m.group(2))
    return table


def cases():
    out = []
    for folder, kind in (("map/malformed", "map"), ("moordyn/malformed", "moordyn")):
        directory = DATA / folder
        lines = expected_lines(directory / "README.md")
        for path in sorted(directory.iterdir()):
            if path.is_file() and path.suffix == ".dat":
                out.append(pytest.param(kind, path, lines.get(path.name), id=f"{kind}/{path.name}"))
    return out


def test_corpus_has_the_decks():
    assert len(cases()) >= 60


@pytest.mark.parametrize("kind,path,line", cases())
def test_malformed_deck_raises_input_error_with_file_and_line(kind, path, line):
    depth = None if kind == "moordyn" or path.name.startswith("depth_without") else 320.0
    with pytest.raises(moorsim.InputError) as info:
        system = moorsim.System.from_file(path, depth=depth) if depth else moorsim.System.from_file(path)
        system.statics()  # what the CLI's statics command does after reading
    error = info.value
    assert error.file, str(error)
    # The file at fault: the deck itself or a file it refers to (a tension curve, a seabed grid).
    assert pathlib.Path(error.file) == path or path.parent in pathlib.Path(error.file).parents, str(error)
    if line is not None:
        assert error.line == line, str(error)
