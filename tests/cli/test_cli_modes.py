"""Tests of `moorsim modes` (modal analysis of the linearized lumped-mass model), run by CTest (test cli_modes).

Environment (set by tests/cli/CMakeLists.txt):
  MOORSIM_EXE          the moorsim executable
  MOORSIM_SHARED_DIR   the shared reference folder (validation decks)

References:
  ../shared/validation/oc3-hywind/lines.txt   OC3-Hywind as a MoorDyn deck. Its quasi-static surge and sway stiffness
      is K11 = 41181.13 N/m, K22 = 41181.15 N/m (MAP++, ../shared/validation/map/REFERENCE.md); the issue (#6) asks
      the linearized lumped-mass model at N = 40 to be within 1% of the quasi-static stiffness.
  A taut line written here: a straight line between two fixed points, stretched by 1%, in water without gravity
      (--gravity 1e-12: no sag, no buoyancy). Its transverse frequencies are f_n = n / (2 L) sqrt(T / mu) (eq. 1 of
      Masciola, Jonkman & Robertson 2014) with mu the mass per stretched length including the normal added mass,
      its longitudinal ones f_n = n / (2 L0) sqrt(EA / mu_axial) (eq. 2) with the axial added mass; 1% at N = 50.
"""

import json
import math
import os
import re
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

EXIT_SUCCESS = 0
EXIT_BAD_INPUT = 2

OC3_K11_QUASI_STATIC = 41181.13  # N/m, REFERENCE.md
OC3_K22_QUASI_STATIC = 41181.15  # N/m, REFERENCE.md
STIFFNESS_RTOL = 1e-2  # issue #6
# Lumped mass (N = 40) against the catenary at surge 10 m, where line 1's touchdown moves between nodes: 1.5 % at
# N = 40, 1.0 % at N = 80 (2026-12-21); the offset itself moves K11 by 12 %.
OFFSET_STIFFNESS_RTOL = 3e-2
FREQUENCY_RTOL = 1e-2  # issue #6
# Lines 2 and 3 of OC3 mirror each other; line 1 differs from them by the rounding of the deck's coordinates.
MIRROR_RTOL = 1e-3
CONSISTENCY_RTOL = 1e-12  # figures derived from the same doubles in the JSON
SHAPE_NORM_ATOL = 1e-12  # the largest nodal displacement of a shape is 1

TAUT = dict(length=100.0, span=101.0, ea=1.0e7, mass=10.0, diameter=0.05, ca=1.0, ca_axial=0.5, density=1025.0,
            segments=50)

TAUT_DECK = """--------------------- MoorDyn Input File ------------------------------------
A taut line between two fixed points (moorsim CLI test)
----------------------- LINE TYPES ------------------------------------------
TypeName   Diam    Mass/m     EA         BA/-zeta    EI         Cd     Ca     CdAx    CaAx
(name)     (m)     (kg/m)     (N)        (N-s/-)     (N-m^2)    (-)    (-)    (-)     (-)
taut       {diameter}    {mass}       {ea}      0           0          0      {ca}    0       {ca_axial}
---------------------- POINTS --------------------------------
ID    Attachment  X       Y       Z       Mass   Volume  CdA    Ca
(#)   (-)         (m)     (m)     (m)     (kg)   (m^3)   (m^2)  (-)
1     Fixed       0       0       -100.0  0      0       0      0
2     Fixed       {span}   0       -100.0  0      0       0      0
---------------------- LINES ----------------------------------------
ID   LineType   AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)   (name)     (#)      (#)       (m)       (-)     (-)
1     taut       1        2         {length}     {segments}      -
---------------------- OPTIONS -----------------------------------------
1000          WtrDpth       water depth (m)
{density}        WtrDnsty      water density (kg/m^3)
------------------------- need this line --------------------------------------
"""


def _env_path(name):
    value = os.environ.get(name)
    if not value:
        pytest.fail(f"environment variable {name} is not set (run the tests through CTest)")
    return Path(value)


@pytest.fixture(scope="session")
def oc3_deck():
    path = _env_path("MOORSIM_SHARED_DIR") / "validation" / "oc3-hywind" / "lines.txt"
    assert path.is_file(), f"missing reference deck {path}"
    return path


def run(exe, *args, timeout=120):
    return subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True, encoding="utf-8",
                          errors="replace", timeout=timeout, check=False)


def describe(proc):
    return f"exit {proc.returncode}\n--- stdout\n{proc.stdout}\n--- stderr\n{proc.stderr}"


def modes_json(exe, deck, *extra):
    proc = run(exe, "modes", deck, "--json", *extra)
    assert proc.returncode == EXIT_SUCCESS, describe(proc)
    return json.loads(proc.stdout)


@pytest.fixture(scope="session")
def oc3(exe, oc3_deck):
    return modes_json(exe, oc3_deck, "--segments", 40, "--count", 6)


def norm(v):
    return math.sqrt(sum(x * x for x in v))


def check_modes(table, line_ids, segments):
    """Frequencies ascending, period = 1/frequency, shapes of N+1 nodes per line with the largest displacement 1."""
    modes = table["modes"]
    previous = 0.0
    for k, mode in enumerate(modes, start=1):
        assert mode["mode"] == k
        assert mode["frequency"] >= previous
        previous = mode["frequency"]
        assert mode["period"] == pytest.approx(1.0 / mode["frequency"], rel=CONSISTENCY_RTOL)
        assert mode["eigenvalue"] == pytest.approx((2 * math.pi * mode["frequency"]) ** 2, rel=1e-9)
        shares = mode["shares"]
        assert sum(shares.values()) == pytest.approx(1.0, abs=1e-12)
        assert mode["kind"] in ("longitudinal", "transverse", "vertical", "mixed")
        assert (mode["dominant"]["line"] is None) != (mode["dominant"]["point"] is None)
        largest = 0.0
        assert len(mode["lines"]) == len(line_ids)
        for nodes, n in zip(mode["lines"], segments):
            assert len(nodes) == n + 1
            largest = max(largest, max(norm(d) for d in nodes))
        assert largest == pytest.approx(1.0, abs=SHAPE_NORM_ATOL)


def test_oc3_json(oc3):
    assert oc3["equilibrium"]["converged"] is True
    assert oc3["line_ids"] == [1, 2, 3]
    assert oc3["linearization"]["unknown_dofs"] == 3 * 3 * 39
    assert oc3["linearization"]["coupled_dofs"] == 9
    assert oc3["linearization"]["asymmetry"] < 1e-6
    assert len(oc3["nodes"]) == 3 and all(len(n) == 41 for n in oc3["nodes"])
    system = oc3["system"]
    assert system["dofs"] == 351
    assert len(system["modes"]) == 6
    check_modes(system, oc3["line_ids"], [40, 40, 40])
    # Three mirror-image lines: each of the lowest frequencies three times, once per line.
    f = [m["frequency"] for m in system["modes"]]
    assert f[1] == pytest.approx(f[0], rel=MIRROR_RTOL) and f[2] == pytest.approx(f[0], rel=MIRROR_RTOL)
    assert sorted(m["dominant"]["line"] for m in system["modes"][:3]) == [1, 2, 3]
    # Each line alone: the fixed and coupled ends do not move, the other lines are held.
    assert [t["id"] for t in oc3["lines"]] == [1, 2, 3]
    for table in oc3["lines"]:
        assert table["dofs"] == 117
        check_modes(table, oc3["line_ids"], [40, 40, 40])
        for mode in table["modes"]:
            assert mode["dominant"]["line"] == table["id"]
            assert mode["dominant"]["share"] == pytest.approx(1.0, abs=1e-12)
            for line_id, nodes in zip(oc3["line_ids"], mode["lines"]):
                assert norm(nodes[0]) == 0.0 and norm(nodes[-1]) == 0.0
                if line_id != table["id"]:
                    assert max(norm(d) for d in nodes) == 0.0
    # The surge and sway stiffness against the quasi-static figures of MAP++.
    k = oc3["vessel_stiffness"]
    assert len(k) == 6 and all(len(row) == 6 for row in k)
    assert k[0][0] == pytest.approx(OC3_K11_QUASI_STATIC, rel=STIFFNESS_RTOL)
    assert k[1][1] == pytest.approx(OC3_K22_QUASI_STATIC, rel=STIFFNESS_RTOL)


def test_oc3_text(exe, oc3_deck, oc3):
    proc = run(exe, "modes", oc3_deck, "--segments", 40, "--count", 6)
    assert proc.returncode == EXIT_SUCCESS, describe(proc)
    out = proc.stdout
    assert out.startswith(f"moorsim modes: {oc3_deck} (moordyn deck: 3 lines, 120 segments")
    assert "System modes" in out
    for line_id in (1, 2, 3):
        assert f"Line {line_id} alone" in out
    assert "Vessel stiffness of the linearized lumped-mass model" in out
    # The first table row: mode 1, its frequency and period as in the JSON (6 significant digits).
    header = re.search(r"(?m)^\s+mode\s+frequency \(Hz\)\s+period \(s\)\s+dominant\s+share\s+kind$", out)
    assert header, describe(proc)
    rows = re.findall(r"(?m)^\s+(\d+)\s+(\S+)\s+(\S+)\s+(line|point) (\d+)\s+(\S+)\s+(\S+)", out)
    assert len(rows) == 4 * 6, describe(proc)
    first = oc3["system"]["modes"][0]
    assert float(rows[0][1]) == pytest.approx(first["frequency"], rel=1e-5)
    assert float(rows[0][2]) == pytest.approx(first["period"], rel=1e-5)
    assert rows[0][6] == first["kind"]
    surge = re.search(r"(?m)^\s+surge\s+([-+0-9.eE]+)\s", out)
    assert float(surge.group(1)) == pytest.approx(oc3["vessel_stiffness"][0][0], rel=1e-11)


def test_taut_line_frequencies(exe, tmp_path):
    deck = tmp_path / "taut.dat"
    deck.write_text(TAUT_DECK.format(**TAUT), encoding="utf-8")
    n_dofs = 3 * (TAUT["segments"] - 1)
    result = modes_json(exe, deck, "--gravity", 1e-12, "--count", n_dofs)
    modes = result["system"]["modes"]
    assert len(modes) == n_dofs
    assert result["vessel_stiffness"] is None  # no vessel points
    area = math.pi * TAUT["diameter"] ** 2 / 4
    tension = TAUT["ea"] * (TAUT["span"] / TAUT["length"] - 1)
    mu_t = (TAUT["mass"] + TAUT["density"] * area * TAUT["ca"]) * TAUT["length"] / TAUT["span"]
    mu_a = TAUT["mass"] + TAUT["density"] * area * TAUT["ca_axial"]
    transverse = [m["frequency"] for m in modes if m["shares"]["longitudinal"] < 0.5]
    longitudinal = [m["frequency"] for m in modes if m["shares"]["longitudinal"] >= 0.5]
    for n in range(1, 6):  # pairs: across the line in y and in z
        expected = n / (2 * TAUT["span"]) * math.sqrt(tension / mu_t)
        assert transverse[2 * n - 2] == pytest.approx(expected, rel=FREQUENCY_RTOL), n
        assert transverse[2 * n - 1] == pytest.approx(expected, rel=FREQUENCY_RTOL), n
    for n in range(1, 4):
        expected = n / (2 * TAUT["length"]) * math.sqrt(TAUT["ea"] / mu_a)
        assert longitudinal[n - 1] == pytest.approx(expected, rel=FREQUENCY_RTOL), n
    assert all(m["kind"] == "longitudinal" for m in modes if m["shares"]["longitudinal"] >= 0.75)


def test_vtk(exe, oc3_deck, tmp_path):
    out = tmp_path / "vtk"
    proc = run(exe, "modes", oc3_deck, "--count", 2, "--vtk", out)
    assert proc.returncode == EXIT_SUCCESS, describe(proc)
    for stem in ("modes", "line1_modes", "line2_modes", "line3_modes"):
        pvd = ET.parse(out / f"{stem}.pvd").getroot()
        files = [d.get("file") for d in pvd.iter("DataSet")]
        assert files == [f"{stem}_001.vtp", f"{stem}_002.vtp"]
        for name in files:
            piece = ET.parse(out / name).getroot().find("PolyData/Piece")
            assert piece.get("NumberOfPoints") == str(3 * 21)
            assert piece.get("NumberOfLines") == "3"
            arrays = {a.get("Name"): a for a in piece.iter("DataArray") if a.get("Name")}
            disp = [float(v) for v in arrays["displacement"].text.split()]
            assert len(disp) == 3 * 3 * 21
            assert max(norm(disp[i:i + 3]) for i in range(0, len(disp), 3)) == pytest.approx(1.0, abs=1e-9)
            assert len(arrays["line_id"].text.split()) == 3 * 21


def assert_bad_input(proc, *needles):
    assert proc.returncode == EXIT_BAD_INPUT, describe(proc)
    assert proc.stdout == "", describe(proc)
    assert proc.stderr.startswith("moorsim: error: "), describe(proc)
    for needle in needles:
        assert needle in proc.stderr, (needle, describe(proc))


def test_malformed_deck_names_file_and_line(exe, oc3_deck, tmp_path):
    # An unknown line type on the row of line 2 (line 20 of the deck).
    text = oc3_deck.read_text(encoding="utf-8", errors="surrogateescape")
    edited = re.sub(r"(?m)^(2\s+)main(\s+2\s+5)", r"\1Unobtainium\2", text)
    assert edited != text
    deck = tmp_path / "bad_type.txt"
    deck.write_text(edited, encoding="utf-8", errors="surrogateescape")
    proc = run(exe, "modes", deck)
    assert_bad_input(proc, "Unobtainium")
    assert re.search(r"bad_type\.txt:20: ", proc.stderr), describe(proc)


def test_missing_deck(exe, tmp_path):
    missing = tmp_path / "no_such_deck.txt"
    assert_bad_input(run(exe, "modes", missing), str(missing), "cannot open")


@pytest.mark.parametrize("args, needle", [(["--count", 0], "--count"), (["--segments", 0], "--segments"),
                                          (["--depth", -5], "--depth")],
                         ids=lambda v: " ".join(map(str, v)) if isinstance(v, list) else None)
def test_bad_options(exe, oc3_deck, args, needle):
    assert_bad_input(run(exe, "modes", oc3_deck, *args), needle)


def test_too_many_dofs(exe, oc3_deck):
    # 3 lines x 2000 segments: beyond the dense solver's limit, refused as bad input before the model is built.
    dofs = 3 * 3 * (2000 - 1) + 3 * 3  # interior nodes of 3 lines, 3 vessel points
    assert_bad_input(run(exe, "modes", oc3_deck, "--segments", 2000), f"{dofs} degrees of freedom",
                     "dense limit of 3000")


def test_offset_moves_the_equilibrium(exe, oc3_deck):
    """--offset as statics takes it: surge 10 m changes the surge stiffness (K11 at the offset within OFFSET_STIFFNESS_RTOL of
    the quasi-static K11 there), and the report names the offset."""
    proc = run(exe, "statics", oc3_deck, "--json", "--stiffness", "--offset", 10, 0, 0, 0, 0, 0)
    assert proc.returncode == EXIT_SUCCESS, describe(proc)
    k11_statics = json.loads(proc.stdout)["stiffness"][0][0]
    assert abs(k11_statics / OC3_K11_QUASI_STATIC - 1) > 3 * OFFSET_STIFFNESS_RTOL  # the offset matters
    moved = modes_json(exe, oc3_deck, "--segments", 40, "--count", 2, "--offset", 10, 0, 0, 0, 0, 0)
    assert moved["vessel_stiffness"][0][0] == pytest.approx(k11_statics, rel=OFFSET_STIFFNESS_RTOL)
    text = run(exe, "modes", oc3_deck, "--count", 1, "--offset", 10, 0, 0, 0, 0, 0).stdout
    assert "vessel offset (surge 10 m" in text
