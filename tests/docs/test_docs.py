"""Runs the code blocks of README.md and docs/*.md and compares the output they show (CTest `docs`).

Every fenced block is run unless its language says it is not a program, or the line before its fence is
`<!-- doc-test: skip REASON -->` (a reason is required). The languages:

- `text`: shown, not run (syntax summaries, file layouts, measured figures, excerpts).
- `console`: each `$ CMD` line is run with bash in the scratch folder; the lines up to the next `$ ` are the output
  it shows (stdout and stderr together; the exit status is not checked, since errors are shown on purpose).
- `sh`: run with `bash -e -o pipefail` in the scratch folder; it must exit 0. A command `bash scripts/build && CMD`
  runs CMD (the build under test stands for scripts/build).
- `python`: run with /usr/bin/python3 (MOORSIM_PYTHON) and the built package first on PYTHONPATH; it must exit 0.
- `output`: the stdout that the `sh` or `python` block just before it prints.
- `json`: the stdout of the command given by `<!-- doc-test: command CMD -->` on the line before the fence; the
  block may leave members and array elements out (it is compared as a subset, arrays in order).
- `c`: a complete program (with `main`) is compiled against the C API, linked with libmoorsim_c and run; other C
  blocks must compile as declarations after `#include "moorsim/moorsim.h"`, so a signature that differs from the
  header fails. A program that includes MoorDyn2.h or MoorDyn.h builds against the MoorDyn drop-in instead
  (bindings/moordyn/include, libmoorsim_moordyn) and runs in the scratch folder.
- Any other language (or none) fails: give the block one of these, or a skip marker.

Shown output is compared line by line with runs of spaces collapsed; `...` alone on a line stands for any number of
lines. A number is compared at the precision it is shown with: within half a unit of its last digit, or of its
twelfth significant digit when it shows more (17-digit JSON numbers), or within 1e-12 of the largest number on its
line (or in its JSON array or object), so that a round-off zero such as 3.5e-10 N beside 1.6e6 N matches any other.

The scratch folder (one per Markdown file, its blocks run in order, so a block may use files an earlier one wrote)
holds copies of examples/ and tests/data/, so commands name their files as from the repository root. `moorsim` on
PATH is the built tool (MOORSIM_EXE).
"""

import json
import os
import re
import shutil
import subprocess
import sys
from decimal import Decimal
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("MOORSIM_SOURCE_DIR", Path(__file__).resolve().parents[2]))
EXE = os.environ.get("MOORSIM_EXE")
PACKAGE_DIR = os.environ.get("MOORSIM_PYTHON_PACKAGE_DIR")
C_LIBRARY = os.environ.get("MOORSIM_C_LIBRARY")
MOORDYN_LIBRARY = os.environ.get("MOORSIM_MOORDYN_LIBRARY")
PYTHON = os.environ.get("MOORSIM_PYTHON", sys.executable)
DOCS = [SOURCE / "README.md"] + sorted((SOURCE / "docs").glob("*.md"))
COMMAND_TIMEOUT = 300  # s, for one command or block: the longest take a few seconds
# Relative precision below which shown digits are not compared: 17-digit numbers round-trip a double, whose last
# digits change with the order of a sum; 12 digits are what the tool's tables print.
RELATIVE_FLOOR = 1e-12
MARKER = re.compile(r"^\s*<!--\s*doc-test:\s*(\w+)\s*(.*?)\s*-->\s*$")
FENCE = re.compile(r"^(\s*)```(\S*)\s*$")
NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?(?![\w.])")
KNOWN_LANGUAGES = {"text", "console", "sh", "python", "output", "json", "c"}


class Block:
    def __init__(self, path, line, language, body, marker):
        self.path, self.line, self.language, self.body, self.marker = path, line, language, body, marker

    def where(self):
        path = self.path.relative_to(SOURCE) if self.path.is_relative_to(SOURCE) else self.path
        return f"{path}:{self.line}"


def blocks(path):
    """The fenced blocks of a Markdown file, with the doc-test marker just before each (or None)."""
    lines = path.read_text(encoding="utf-8").split("\n")
    found, k = [], 0
    while k < len(lines):
        fence = FENCE.match(lines[k])
        if not fence:
            k += 1
            continue
        indent, language, start = fence.group(1), fence.group(2), k
        body = []
        k += 1
        while k < len(lines) and not re.match(r"^\s*```\s*$", lines[k]):
            body.append(lines[k][len(indent):] if lines[k].startswith(indent) else lines[k].lstrip())
            k += 1
        assert k < len(lines), f"{path}:{start + 1}: unclosed code block"
        previous = lines[start - 1] if start > 0 else ""
        marker = MARKER.match(previous)
        found.append(Block(path, start + 1, language, "\n".join(body) + "\n", marker.groups() if marker else None))
        k += 1
    return found


# Number comparison at the shown precision.


def tolerance(shown, scale):
    """How far a value may be from the number written as `shown` (a string) on a line of numbers up to `scale`."""
    exponent = Decimal(shown).as_tuple().exponent
    value = abs(float(shown))
    return max(0.5 * 10.0**exponent, RELATIVE_FLOOR * value, RELATIVE_FLOOR * scale)


def split_numbers(line):
    """(the text with every number replaced by #, the numbers as strings)."""
    numbers = NUMBER.findall(line)
    return " ".join(NUMBER.sub("#", line).split()), numbers


def line_matches(shown, actual):
    shown_text, shown_numbers = split_numbers(shown)
    actual_text, actual_numbers = split_numbers(actual)
    if shown_text != actual_text or len(shown_numbers) != len(actual_numbers):
        return False
    scale = max([abs(float(x)) for x in actual_numbers] or [0.0])
    return all(abs(float(a) - float(s)) <= tolerance(s, scale) for s, a in zip(shown_numbers, actual_numbers))


def output_mismatch(shown, actual):
    """None when the actual output has the shown lines (`...` for any number of lines), else a description."""
    shown_lines = shown.rstrip("\n").split("\n") if shown.strip() else []
    actual_lines = actual.rstrip("\n").split("\n") if actual.strip() else []

    def match(i, j):
        if i == len(shown_lines):
            return j == len(actual_lines)
        if shown_lines[i].strip() == "...":
            return any(match(i + 1, k) for k in range(j, len(actual_lines) + 1))
        return j < len(actual_lines) and line_matches(shown_lines[i], actual_lines[j]) and match(i + 1, j + 1)

    if match(0, 0):
        return None
    # Where it fails, for the message: the first shown line not found where it should be (greedily).
    j, skipping = 0, False
    for i, line in enumerate(shown_lines):
        if line.strip() == "...":
            skipping = True
            continue
        k = j
        while skipping and k < len(actual_lines) and not line_matches(line, actual_lines[k]):
            k += 1
        if k >= len(actual_lines) or not line_matches(line, actual_lines[k]):
            near = actual_lines[k] if k < len(actual_lines) else "(end of output)"
            return f"shown line {i + 1} not found:\n  shown:  {line}\n  actual: {near}\nwhole output:\n{actual}"
        j, skipping = k + 1, False
    return f"the output has lines the block does not show:\n{actual}"


def json_mismatch(shown, actual, where="", scale=0.0):
    """None when `shown` (parsed JSON with numbers kept as strings) is a subset of `actual`, else where it is not."""
    if isinstance(shown, dict):
        if not isinstance(actual, dict):
            return f"{where}: an object is shown, the output has {actual!r}"
        numbers = [abs(float(v)) for v in actual.values() if isinstance(v, (int, float)) and not isinstance(v, bool)]
        inner = max(numbers or [0.0])
        for key, value in shown.items():
            if key not in actual:
                return f"{where}.{key}: not in the output"
            problem = json_mismatch(value, actual[key], f"{where}.{key}", inner)
            if problem:
                return problem
        return None
    if isinstance(shown, list):
        if not isinstance(actual, list):
            return f"{where}: an array is shown, the output has {actual!r}"
        numbers = [abs(float(v)) for v in actual if isinstance(v, (int, float)) and not isinstance(v, bool)]
        inner = max(numbers or [0.0])
        j = 0
        for i, value in enumerate(shown):
            while j < len(actual) and json_mismatch(value, actual[j], f"{where}[{j}]", inner):
                j += 1
            if j == len(actual):
                return f"{where}[{i}]: no element of the output matches {str(value)[:200]}"
            j += 1
        return None
    if isinstance(shown, Decimal):
        if not isinstance(actual, (int, float)) or isinstance(actual, bool):
            return f"{where}: {shown} shown, the output has {actual!r}"
        if abs(float(actual) - float(shown)) > tolerance(str(shown), scale):
            return f"{where}: {shown} shown, the output has {actual!r}"
        return None
    return None if shown == actual else f"{where}: {shown!r} shown, the output has {actual!r}"


# Running the blocks.


def environment():
    env = dict(os.environ)
    env["PATH"] = str(Path(EXE).parent) + os.pathsep + env.get("PATH", "")
    env["PYTHONPATH"] = PACKAGE_DIR + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    env["MPLBACKEND"] = "Agg"
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    return env


def run(args, cwd, env):
    return subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=COMMAND_TIMEOUT)


def strip_build(script):
    return re.sub(r"^bash scripts/build &&\s*", "", script, flags=re.M)


def check_console(block, cwd, env):
    problems, command, shown = [], None, []

    def finish():
        if command is None:
            return
        result = subprocess.run(["bash", "-c", command], cwd=cwd, env=env, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True, timeout=COMMAND_TIMEOUT)
        problem = output_mismatch("\n".join(shown), result.stdout)
        if problem:
            problems.append(f"$ {command}\n{problem}")

    for line in block.body.rstrip("\n").split("\n"):
        if line.startswith("$ "):
            finish()
            command, shown = strip_build(line[2:]), []
        else:
            assert command is not None, f"{block.where()}: console output before the first '$ ' command"
            shown.append(line)
    finish()
    return problems


def check_c(block, cwd, env):
    include = SOURCE / "include"
    # A program for MoorDyn's API builds against the drop-in's headers and library instead (docs/migration.md).
    moordyn = MOORDYN_LIBRARY and re.search(r'#include\s+[<"]MoorDyn2?\.h[>"]', block.body)
    if moordyn:
        include = SOURCE / "bindings" / "moordyn" / "include"
    if re.search(r"\bmain\s*\(", block.body):
        source = cwd / f"doc_block_{block.line}.c"
        source.write_text(block.body)
        program = cwd / f"doc_block_{block.line}"
        libdir = str(Path(MOORDYN_LIBRARY if moordyn else C_LIBRARY).parent)
        library = "-lmoorsim_moordyn" if moordyn else "-lmoorsim_c"
        built = run(["cc", "-std=c99", "-Wall", "-Werror", f"-I{include}", str(source), f"-L{libdir}", library,
                     "-lm", f"-Wl,-rpath,{libdir}", "-o", str(program)], cwd, env)
        if built.returncode != 0:
            return [f"does not compile:\n{built.stderr}"]
        ran = run([str(program)], cwd, env)
        return [] if ran.returncode == 0 else [f"exit {ran.returncode}:\n{ran.stdout}{ran.stderr}"]
    source = cwd / f"doc_block_{block.line}.c"
    source.write_text('#include <stddef.h>\n#include "moorsim/moorsim.h"\n' + block.body)
    built = run(["cc", "-std=c99", "-fsyntax-only", "-Wall", "-Werror", f"-I{include}", str(source)], cwd, env)
    return [] if built.returncode == 0 else [f"does not match moorsim/moorsim.h:\n{built.stderr}"]


def check_program(block, following, cwd, env):
    if block.language == "sh":
        result = run(["bash", "-e", "-o", "pipefail", "-c", strip_build(block.body)], cwd, env)
    else:
        script = cwd / f"doc_block_{block.line}.py"
        script.write_text(block.body)
        result = run([PYTHON, str(script)], cwd, env)
    if result.returncode != 0:
        return [f"exit {result.returncode}:\n{result.stdout}{result.stderr}"]
    if following is not None and following.language == "output":
        problem = output_mismatch(following.body, result.stdout)
        return [f"output (shown at line {following.line}): {problem}"] if problem else []
    return []


def check_json(block, cwd, env):
    assert block.marker and block.marker[0] == "command", \
        f"{block.where()}: a json block needs '<!-- doc-test: command CMD -->' (or a skip marker) before it"
    result = run(["bash", "-o", "pipefail", "-c", block.marker[1]], cwd, env)
    if result.returncode != 0:
        return [f"{block.marker[1]}: exit {result.returncode}:\n{result.stderr}"]
    shown = json.loads(block.body, parse_float=Decimal, parse_int=Decimal)
    problem = json_mismatch(shown, json.loads(result.stdout))
    return [f"{block.marker[1]}:\n{problem}"] if problem else []


def scratch(tmp_path):
    shutil.copytree(SOURCE / "examples", tmp_path / "examples")
    shutil.copytree(SOURCE / "tests" / "data", tmp_path / "tests" / "data")
    return tmp_path


def check_file(path, tmp_path):
    cwd = scratch(tmp_path)
    env = environment()
    found = blocks(path)
    problems = []
    for k, block in enumerate(found):
        if block.marker and block.marker[0] == "skip":
            assert block.marker[1], f"{block.where()}: a skip marker needs a reason"
            continue
        if block.marker and block.marker[0] not in ("skip", "command"):
            problems.append(f"{block.where()}: unknown doc-test marker '{block.marker[0]}'")
            continue
        if block.language not in KNOWN_LANGUAGES:
            problems.append(f"{block.where()}: block language '{block.language}' is not one the doc tests know "
                            f"({', '.join(sorted(KNOWN_LANGUAGES))}); add one, or a skip marker")
            continue
        following = found[k + 1] if k + 1 < len(found) else None
        if block.language == "console":
            found_problems = check_console(block, cwd, env)
        elif block.language in ("sh", "python"):
            found_problems = check_program(block, following, cwd, env)
        elif block.language == "json":
            found_problems = check_json(block, cwd, env)
        elif block.language == "c":
            found_problems = check_c(block, cwd, env)
        elif block.language == "output":
            previous = found[k - 1] if k > 0 else None
            assert previous is not None and previous.language in ("sh", "python"), \
                f"{block.where()}: an output block must follow a sh or python block"
            found_problems = []
        else:
            found_problems = []
        problems += [f"{block.where()} ({block.language}): {p}" for p in found_problems]
    assert not problems, "\n\n".join(problems)


@pytest.mark.parametrize("path", DOCS, ids=[str(p.relative_to(SOURCE)) for p in DOCS])
def test_doc(path, tmp_path):
    assert EXE, "MOORSIM_EXE (the built moorsim) is not set; run through ctest"
    check_file(path, tmp_path)


# The comparison rules themselves.


def test_numbers_compare_at_the_shown_precision():
    assert line_matches("T = 911089.456952 N", "T = 911089.4569524 N")
    assert not line_matches("T = 911089.456952 N", "T = 911089.456954 N")
    assert line_matches("  3 iterations", "3 iterations")
    assert not line_matches("3 iterations", "4 iterations")
    assert not line_matches("residual 2.32341699302e-06 N", "residual 2.32341699402e-06 N")
    # A round-off zero beside large numbers matches any other round-off.
    assert line_matches("3.49245965481e-10   0  -1607183.97545", "-1.1e-9 0 -1607183.97545")
    assert not line_matches("converged, 0 iterations", "diverged, 0 iterations")
    assert not line_matches("0.1 to 59.9 s", "0.1 to 59.8 s")


def test_output_ellipsis():
    assert output_mismatch("a\n...\nd 1.5", "a\nb\nc\nd 1.52") is None
    assert output_mismatch("a\n...\nd 1.5", "a\nb\nc\nd 1.56") is not None
    assert output_mismatch("a\nb", "a\nb\nc") is not None


def test_json_subset():
    shown = json.loads('{"a": [{"id": 2, "T": 9.0}], "r": 2.3e-6}', parse_float=Decimal, parse_int=Decimal)
    assert json_mismatch(shown, {"a": [{"id": 1, "T": 5.0}, {"id": 2, "T": 9.04}], "r": 2.34e-6, "x": 1}) is None
    assert json_mismatch(shown, {"a": [{"id": 1, "T": 5.0}, {"id": 2, "T": 9.06}], "r": 2.3e-6}) is not None
    assert json_mismatch(shown, {"a": [{"id": 2, "T": 9.0}], "r": 2.4e-6}) is not None


# The harness on Markdown written here: a wrong output, an unknown language and a failing command fail; a skipped
# block and a complete C program run as they should.


def check_markdown(tmp_path, text):
    tmp_path.mkdir(parents=True, exist_ok=True)
    page = tmp_path / "page.md"
    page.write_text(text)
    (tmp_path / "run").mkdir()
    check_file(page, tmp_path / "run")


def test_harness_catches_wrong_output(tmp_path):
    assert EXE and C_LIBRARY, "run through ctest"
    version = run([EXE, "--version"], tmp_path, environment()).stdout.strip()
    check_markdown(tmp_path, f"```console\n$ moorsim --version\n{version}\n```\n")
    with pytest.raises(AssertionError, match="shown line 1 not found"):
        check_markdown(tmp_path / "wrong", "```console\n$ moorsim --version\nmoorsim 99.0.0\n```\n")


def test_harness_catches_unknown_languages_and_failures(tmp_path):
    assert EXE, "run through ctest"
    with pytest.raises(AssertionError, match="block language '' is not one"):
        check_markdown(tmp_path / "a", "```\nmoorsim --version\n```\n")
    with pytest.raises(AssertionError, match="exit 2"):
        check_markdown(tmp_path / "b", "```sh\nmoorsim statics missing.dat\n```\n")
    check_markdown(tmp_path / "c", "<!-- doc-test: skip too long -->\n```sh\nexit 1\n```\n")


def test_harness_runs_a_complete_c_program(tmp_path):
    assert C_LIBRARY, "run through ctest"
    program = """```c
#include <stdio.h>
#include <string.h>
#include "moorsim/moorsim.h"
int main(void) { return strcmp(moorsim_version(), "") == 0; }
```
"""
    check_markdown(tmp_path / "a", program)
    with pytest.raises(AssertionError, match="does not match moorsim/moorsim.h"):
        check_markdown(tmp_path / "b", "```c\nint moorsim_system_destroy(int system);\n```\n")


def test_harness_builds_a_moordyn_program_against_the_drop_in(tmp_path):
    assert MOORDYN_LIBRARY, "run through ctest"
    program = """```c
#include "MoorDyn2.h"
int main(void) { return MoorDyn_Create("missing.txt") != NULL || MoorDyn_Close(NULL) != MOORDYN_SUCCESS; }
```
"""
    check_markdown(tmp_path / "a", program)
    with pytest.raises(AssertionError, match="exit 1"):
        check_markdown(tmp_path / "b", program.replace('"missing.txt"', "NULL").replace("!= NULL", "== NULL"))


# docs/architecture.md against the build: every library and program target, its sources and the moorsim libraries
# it links, and every public header, so that the page is redrawn whenever a target changes.

TARGET_CALL = re.compile(r"\b(moorsim_add_library|add_library|add_executable|pybind11_add_module)\(([^)]*)\)", re.S)
TARGET_KEYWORDS = {"STATIC", "SHARED", "MODULE", "INTERFACE", "NO_EXTRAS", "SOURCES"}


def _cmake_targets():
    """{target: (sources, moorsim dependencies)} of the libraries of src/ and bindings/ and the tool (apps/)."""
    targets = {}
    for cmake in sorted(SOURCE.glob("src/*/CMakeLists.txt")) + sorted(SOURCE.glob("bindings/*/CMakeLists.txt")) + \
            [SOURCE / "apps/moorsim/CMakeLists.txt"]:
        text = re.sub(r"#.*", "", cmake.read_text())
        for call, args in TARGET_CALL.findall(text):
            words = args.split()
            name, rest = words[0], words[1:]
            if "ALIAS" in rest or "${" in name or "IMPORTED" in rest or name == "client":
                continue
            deps = []
            if "DEPS" in rest:
                k = rest.index("DEPS")
                rest, deps = rest[:k], [d for d in rest[k + 1:] if d.startswith("moorsim_")]
            sources = [Path(w).name for w in rest if w not in TARGET_KEYWORDS and "." in w]
            targets[name] = (sources, deps)
        for name, args in re.findall(r"\btarget_link_libraries\((\w+)\s([^)]*)\)", text):
            if name in targets:
                targets[name][1].extend(w for w in args.split() if w.startswith("moorsim_") and w != "moorsim_options"
                                        and w not in targets[name][1])
    return targets


def _architecture_rows():
    """{target: row text} of the table of Section 1 of docs/architecture.md."""
    rows = {}
    for line in (SOURCE / "docs/architecture.md").read_text().splitlines():
        if line.startswith("| `"):
            for name in re.findall(r"`([\w:]+)`", line.split(" | ")[0]):
                rows[name] = line
    return rows


def test_architecture_lists_every_target_its_sources_and_links():
    rows = _architecture_rows()
    targets = _cmake_targets()
    assert len(targets) >= 12, f"found only {sorted(targets)}: the CMake parsing broke"
    problems = []
    for name, (sources, deps) in targets.items():
        row = rows.get(name)
        if row is None:
            problems.append(f"{name}: no row in docs/architecture.md Section 1")
            continue
        cells = row.split(" | ")
        problems += [f"{name}: source {s} not listed" for s in sources if f"{s}`" not in row]
        links = cells[3] if len(cells) > 3 else ""
        problems += [f"{name}: links {d} not listed" for d in deps if f"`{d}`" not in links]
    assert not problems, "\n".join(problems)


def test_architecture_lists_every_public_header():
    text = (SOURCE / "docs/architecture.md").read_text()
    headers = sorted(p.name for p in (SOURCE / "include/moorsim").iterdir() if p.suffix in (".hpp", ".h"))
    missing = [h for h in headers if f"| `{h}` |" not in text]
    assert not missing, f"public headers not in docs/architecture.md Section 3: {missing}"
    umbrella = re.findall(r'#include "moorsim/(\w+)\.hpp"', (SOURCE / "include/moorsim/moorsim.hpp").read_text())
    line = next(l for l in text.splitlines() if l.startswith("`moorsim.hpp` includes"))
    line += " " + text.split(line, 1)[1].split("\n\n", 1)[0]
    missing = [h for h in umbrella if f"`{h}`" not in line]
    assert not missing, f"the umbrella header includes {missing}, which Section 3 does not name"
