"""The tool's warnings as a user meets them (moorsim issue 17): deck warnings before the analysis starts, with "did
you mean" for near misses, --strict to make them errors; the CLI's own "did you mean" for a misspelt option; the
per-line stretch figures and the plausibility warnings of statics, equilibrium and runs; the warning of a motion that
starts moving; a driver naming a missing file; a CSV motion file.

Data: ../shared/validation/oc3-hywind/lines.txt (the OC3-Hywind mooring as a MoorDyn deck: EA 384.243 MN, 77.7066
kg/m, 0.09 m, lines 902.2 m; its options writeLog and disableOutTime have no effect in moorsim) and
../shared/validation/rtest-moordyn/md_case5 (an OpenFAST r-test driver and deck). Every run is a second or less.
"""

import json
import re
import shutil
import stat
import subprocess

import numpy as np
import pytest

EXIT_SUCCESS = 0
EXIT_BAD_INPUT = 2
EXIT_DIVERGED = 3

OC3_DTM_LINE = 24  # the deck's row "0.002 dtM"
OC3_LINE_TYPE_LINE = 6  # the deck's line type row "main 0.09 77.7066 384.243E6 ..."
# A short simulation of OC3 for the tests of messages: catenary start, 0.5 s in coupling steps of 0.05 s.
SHORT_RUN = ["--tmax", 0.5, "--dt-coupling", 0.05, "--tmax-ic", 0]


def run(exe, *args, cwd=None, timeout=120):
    return subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True, timeout=timeout, cwd=cwd)


def describe(proc):
    return f"exit {proc.returncode}\n--- stdout\n{proc.stdout}\n--- stderr\n{proc.stderr}"


def oc3_copy(oc3_deck, tmp_path, name, pattern, replacement):
    text = oc3_deck.read_text(encoding="utf-8")
    edited, count = re.subn(pattern, replacement, text)
    assert count >= 1, f"{pattern} not in the OC3 deck"
    path = tmp_path / name
    path.write_text(edited, encoding="utf-8")
    return path


@pytest.fixture
def typo_deck(oc3_deck, tmp_path):
    """OC3 with dtM misspelt dtMM."""
    return oc3_copy(oc3_deck, tmp_path, "typo.dat", r"(?m)^(0\.002\s+)dtM\b", r"\1dtMM")


@pytest.fixture
def kn_deck(oc3_deck, tmp_path):
    """OC3 with EA in kN (384.243E3 instead of 384.243E6)."""
    return oc3_copy(oc3_deck, tmp_path, "kn.dat", r"384\.243E6", "384.243E3")


@pytest.fixture
def tonnes_deck(oc3_deck, tmp_path):
    """OC3 with the mass per length in kg per mm (77706.6 instead of 77.7066): a density of 1.2e7 kg/m^3."""
    return oc3_copy(oc3_deck, tmp_path, "tonnes.dat", r"77\.7066", "77706.6")


def motion_file(path, surge, separator=" ", times=np.arange(0.0, 2.001, 0.05)):
    """A 6-column vessel motion: surge(t), the other five zero."""
    rows = [separator.join(["Time", "surge", "sway", "heave", "roll", "pitch", "yaw"])]
    for t in times:
        rows.append(separator.join(f"{v:.9g}" for v in [t, surge(t), 0, 0, 0, 0, 0]))
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return path


DTMM_WARNING = "unknown option 'dtMM' is ignored (did you mean 'dtM'?)"


# --- deck warnings: before the analysis, "did you mean", --strict -------------------------------------------------


@pytest.mark.parametrize("command", ["statics", "equilibrium", "modes", "simulate"])
def test_near_miss_names_the_option_it_misses(exe, typo_deck, tmp_path, command):
    extra = [*SHORT_RUN, "--out", tmp_path / "out"] if command == "simulate" else []
    proc = run(exe, command, typo_deck, *extra)
    assert proc.returncode == EXIT_SUCCESS, describe(proc)
    assert f"warning: {typo_deck}:{OC3_DTM_LINE}: {DTMM_WARNING}" in proc.stderr.splitlines(), describe(proc)


def test_warnings_come_before_the_run(exe, typo_deck, tmp_path):
    """A run that fails still shows the deck's warnings, first (they used to be printed after a successful run only):
    dtM 0.5 s diverges in its first coupling step."""
    proc = run(exe, "simulate", typo_deck, *SHORT_RUN, "--dt-mooring", 0.5, "--out", tmp_path)
    assert proc.returncode == EXIT_DIVERGED, describe(proc)
    lines = proc.stderr.splitlines()
    warning = next(k for k, line in enumerate(lines) if DTMM_WARNING in line)
    error = next(k for k, line in enumerate(lines) if line.startswith("moorsim: error:"))
    assert warning < error, describe(proc)


@pytest.mark.parametrize("command", ["statics", "equilibrium", "modes", "simulate"])
def test_strict_makes_deck_warnings_errors(exe, typo_deck, tmp_path, command):
    out = tmp_path / "out"
    extra = [*SHORT_RUN, "--out", out] if command == "simulate" else []
    proc = run(exe, command, typo_deck, "--strict", *extra)
    assert proc.returncode == EXIT_BAD_INPUT, describe(proc)
    assert f"moorsim: error: {typo_deck}:{OC3_DTM_LINE}: {DTMM_WARNING}" in proc.stderr.splitlines(), describe(proc)
    assert "warning:" not in proc.stderr and proc.stdout == "", describe(proc)
    assert not list(out.glob("*.MD.out")) if out.exists() else True  # the run never started


def test_strict_run_driver(exe, md_case5):
    deck = md_case5 / "moordyn.dat"
    deck.write_text(re.sub(r"(?m)^(\S+\s+)dtM\b", r"\1dtMM", deck.read_text(encoding="utf-8"), count=1))
    proc = run(exe, "run", "md_driver.inp", "--strict", cwd=md_case5)
    assert proc.returncode == EXIT_BAD_INPUT, describe(proc)
    assert re.search(r"moorsim: error: \S*moordyn\.dat:\d+: unknown option 'dtMM' is ignored \(did you mean 'dtM'\?\)",
                     proc.stderr), describe(proc)
    assert not (md_case5 / "driver.MD.out").exists()


@pytest.mark.parametrize(
    "args, expected",
    [
        (["simulate", "DECK", "--tmx", 1, "--dt-coupling", 0.1], "unknown option --tmx (did you mean --tmax?)"),
        (["statics", "DECK", "--depht", 320], "unknown option --depht (did you mean --depth?)"),
        (["equilibrium", "DECK", "--ofset", 1, 0, 0, 0, 0, 0], "unknown option --ofset (did you mean --offset?)"),
        (["statcs", "DECK"], "unknown subcommand statcs (did you mean statics?)"),
        (["statics", "DECK", "--frobnicate"], "unknown option --frobnicate"),
    ],
    ids=lambda v: " ".join(map(str, v)) if isinstance(v, list) else None,
)
def test_cli_suggests_the_nearest_option(exe, oc3_deck, args, expected):
    proc = run(exe, *[oc3_deck if a == "DECK" else a for a in args])
    assert proc.returncode == EXIT_BAD_INPUT, describe(proc)
    assert proc.stderr.splitlines()[0] == f"moorsim: error: {expected}", describe(proc)
    if "did you mean" not in expected:
        assert "did you mean" not in proc.stderr


# --- per-line stretch and plausibility ------------------------------------------------------------------------------


def test_statics_reports_stretch(exe, oc3_deck):
    """Stretched length L + integral of T/EA and the largest strain T/EA at the fairlead (the catenary's largest
    tension), and no warning for the plausible deck."""
    proc = run(exe, "statics", oc3_deck, "--json")
    assert proc.returncode == EXIT_SUCCESS, describe(proc)
    result = json.loads(proc.stdout)
    assert result["warnings"] == []
    for line in result["lines"]:
        assert line["max_strain"] == pytest.approx(line["fairlead"]["T"] / 384.243e6, rel=1e-9)
        # The stretch lies between that of the smallest tension (at the anchor) and the largest over the length.
        stretch = line["stretched_length"] - 902.2
        assert 902.2 * line["anchor"]["T"] / 384.243e6 < stretch < 902.2 * line["max_strain"]
    text = run(exe, "statics", oc3_deck).stdout
    assert "stretched (m)" in text and "max strain (%)" in text


@pytest.mark.parametrize("command", ["statics", "equilibrium"])
def test_ea_in_kn_warns(exe, kn_deck, command):
    proc = run(exe, command, kn_deck, "--json")
    assert proc.returncode == EXIT_SUCCESS, describe(proc)
    result = json.loads(proc.stdout)
    strains = [line["max_strain"] for line in result["lines"]]
    assert min(strains) > 0.3  # 40 % and more: the line is a rubber band
    assert len(result["warnings"]) == 3
    for line_id, warning in zip([1, 2, 3], result["warnings"]):
        assert warning.startswith(f"{command}: line {line_id}: largest strain "), warning
        assert "above 5 %" in warning and "kN" in warning
    assert f"warning: {result['warnings'][0]}" in proc.stderr.splitlines()


def test_mass_in_tonnes_warns_at_the_line_type(exe, tonnes_deck):
    proc = run(exe, "statics", tonnes_deck)
    assert proc.returncode == EXIT_SUCCESS, describe(proc)
    assert re.search(rf"warning: {re.escape(str(tonnes_deck))}:{OC3_LINE_TYPE_LINE}: line type 'main': mass per length "
                     r"7\.771e\+04 kg/m over a diameter of 0\.09 m is a density of 1\.22e\+07 kg/m\^3", proc.stderr), \
        describe(proc)
    proc = run(exe, "statics", tonnes_deck, "--strict")
    assert proc.returncode == EXIT_BAD_INPUT, describe(proc)


def test_line_nearly_all_on_the_seabed_warns(exe, oc3_deck, tmp_path):
    """Line 1 made 30 km long: 97 % of it lies on the seabed (the span is 850 m)."""
    deck = oc3_copy(oc3_deck, tmp_path, "long.dat", r"(?m)^(1\s+main\s+1\s+4\s+)902\.2", r"\g<1>30000")
    proc = run(exe, "statics", deck)
    assert proc.returncode == EXIT_SUCCESS, describe(proc)
    warnings = [line for line in proc.stderr.splitlines() if "rest on the seabed" in line]
    assert len(warnings) == 1 and warnings[0].startswith("warning: statics: line 1: "), describe(proc)


def test_run_summary_reports_stretch_and_warns(exe, oc3_deck, kn_deck, tmp_path):
    proc = run(exe, "simulate", oc3_deck, *SHORT_RUN, "--out", tmp_path)
    assert proc.returncode == EXIT_SUCCESS, describe(proc)
    rows = re.findall(r"(?m)^line (\d) \(largest over the run\): strain ([\d.]+) %, stretched length ([\d.]+) m "
                      r"\(unstretched 902\.2 m\), tension ([\d.e+]+) N", proc.stdout)
    assert [int(r[0]) for r in rows] == [1, 2, 3], describe(proc)
    for _, strain, stretched, tension in rows:
        # Segment strain against segment tension (EA 384.243 MN), within the damping the tension includes.
        assert float(strain) / 100 == pytest.approx(float(tension) / 384.243e6, rel=5e-2)
        assert 902.2 < float(stretched) < 902.2 * (1 + float(strain) / 100)
    assert "largest strain" not in proc.stderr
    proc = run(exe, "simulate", kn_deck, *SHORT_RUN, "--out", tmp_path)
    assert proc.returncode == EXIT_SUCCESS, describe(proc)
    assert re.search(r"(?m)^warning: run: line 1: largest strain \d+(\.\d+)? %", proc.stderr), describe(proc)


# --- a motion that starts moving -------------------------------------------------------------------------------------


def test_motion_starting_at_speed_warns_and_points_to_ramp(exe, oc3_deck, tmp_path):
    motion = motion_file(tmp_path / "moving.txt", lambda t: 0.5 * np.sin(t))  # 0.5 m/s at t = 0
    proc = run(exe, "simulate", oc3_deck, *SHORT_RUN, "--motion", motion, "--out", tmp_path)
    assert proc.returncode == EXIT_SUCCESS, describe(proc)
    jolts = [line for line in proc.stderr.splitlines() if "the motion starts moving" in line]
    assert len(jolts) == 1 and jolts[0].startswith(f"warning: {motion}: "), describe(proc)
    assert "--ramp T" in jolts[0] and "0.499 m/s" in jolts[0]
    # With a ramp the motion starts at rest: no warning.
    proc = run(exe, "simulate", oc3_deck, *SHORT_RUN, "--motion", motion, "--ramp", 1, "--out", tmp_path)
    assert proc.returncode == EXIT_SUCCESS, describe(proc)
    assert "the motion starts moving" not in proc.stderr, describe(proc)
    # A motion that starts at rest: no warning either.
    still = motion_file(tmp_path / "still.txt", lambda t: 0.5 * (1 - np.cos(t)))
    proc = run(exe, "simulate", oc3_deck, *SHORT_RUN, "--motion", still, "--out", tmp_path)
    assert "the motion starts moving" not in proc.stderr, describe(proc)


# --- driver and motion files -----------------------------------------------------------------------------------------


@pytest.fixture
def md_case5(validation, tmp_path):
    source = validation / "rtest-moordyn" / "md_case5"
    folder = tmp_path / "md_case5"
    shutil.copytree(source, folder)
    for path in [folder, *folder.rglob("*")]:
        path.chmod(path.stat().st_mode | stat.S_IWUSR)
    return folder


def test_driver_naming_a_missing_deck(exe, md_case5):
    (md_case5 / "moordyn.dat").unlink()
    lines = (md_case5 / "md_driver.inp").read_text(encoding="utf-8").splitlines()
    row = next(k for k, line in enumerate(lines) if "MDInputFile" in line) + 1
    proc = run(exe, "run", "md_driver.inp", cwd=md_case5)
    assert proc.returncode == EXIT_BAD_INPUT, describe(proc)
    assert proc.stderr.startswith(f"moorsim: error: md_driver.inp:{row}: MDInputFile 'moordyn.dat': cannot open file"), \
        describe(proc)


def test_driver_misspelt_value_is_named(exe, md_case5):
    driver = md_case5 / "md_driver.inp"
    driver.write_text(re.sub(r"\bTMax\b", "TMx", driver.read_text(encoding="utf-8"), count=1), encoding="utf-8")
    proc = run(exe, "run", "md_driver.inp", cwd=md_case5)
    assert proc.returncode == EXIT_BAD_INPUT, describe(proc)
    assert "missing value TMax" in proc.stderr and "names 'TMx': misspelt?" in proc.stderr, describe(proc)


def test_csv_motion_is_read_like_the_table(exe, oc3_deck, tmp_path):
    """Commas as separators: the same run as the whitespace table of the same numbers."""
    surge = lambda t: 2.0 * (1 - np.cos(t))  # noqa: E731
    outputs = []
    for name, separator in [("table.txt", " "), ("table.csv", ",")]:
        motion = motion_file(tmp_path / name, surge, separator)
        out = tmp_path / name.replace(".", "_")
        proc = run(exe, "simulate", oc3_deck, *SHORT_RUN, "--motion", motion, "--out", out)
        assert proc.returncode == EXIT_SUCCESS, describe(proc)
        outputs.append((out / "lines.MD.out").read_text(encoding="utf-8").splitlines()[6:])
    assert outputs[0] == outputs[1] and len(outputs[0]) > 2


def test_csv_motion_with_an_empty_field(exe, oc3_deck, tmp_path):
    motion = tmp_path / "gap.csv"
    motion.write_text("Time,surge,sway,heave,roll,pitch,yaw\n0,0,0,0,0,0,0\n1,0.5,,0,0,0,0\n", encoding="utf-8")
    proc = run(exe, "simulate", oc3_deck, *SHORT_RUN, "--motion", motion, "--out", tmp_path)
    assert proc.returncode == EXIT_BAD_INPUT, describe(proc)
    assert f"{motion}:3: empty field 3 between commas" in proc.stderr, describe(proc)
