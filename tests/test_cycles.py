"""Drive cycles: the shipped traces and compositions, and errors that name file and field."""

from __future__ import annotations

import doctest
import json
from pathlib import Path

import numpy as np
import pytest
from support import REPO

from ashev import cycles
from ashev.cycles import Cycle, cycle_files, format_cycles, list_cycles, load_cycle
from ashev.errors import InputError
from ashev.plugins import Registry

CYCLES_DIR = REPO / "cycles"
KMH = 3.6

# Published EPA figures (cycles/README.md) and the step counts the thesis quotes for HWFET.
EPA = {
    "hwfet": (16.507, 765),
    "udds": (11.990, 1369),
    "us06": (12.888, 600),
}
SHIPPED = {"hwfet", "udds", "us06", "wltc_3b", "us06_segment", "pngv", "pngv_hwfet"}
COMPOSED = ("us06_segment", "pngv", "pngv_hwfet")


def only(directory: Path) -> Registry:
    """A registry whose only cycle directory is ``directory``."""
    return Registry(cycle_dirs=[directory])


def first_index(values: np.ndarray, predicate) -> int:
    return int(np.flatnonzero(predicate(values))[0])


# ----------------------------------------------------------------------------- shipped cycles


@pytest.mark.parametrize("name", sorted(EPA))
def test_epa_distance_and_steps(name):
    distance_km, steps = EPA[name]
    cycle = load_cycle(name)
    assert cycle.steps == steps
    assert len(cycle.speed_m_per_s) == len(cycle.grade) == steps + 1
    assert cycle.dt_s == 1.0
    assert cycle.duration_s == steps
    assert cycle.distance_km == pytest.approx(distance_km, rel=1e-3)


def test_rounded_epa_figures():
    assert round(load_cycle("hwfet").distance_km, 2) == 16.51
    assert round(load_cycle("udds").distance_km, 2) == 11.99
    assert round(load_cycle("us06").distance_km, 2) == 12.89


def test_distance_is_trapezoidal():
    cycle = Cycle("ramp", [0, 1, 2, 3], [0.0, 2.0, 2.0, 0.0], [0.0] * 4)
    assert cycle.distance_km == pytest.approx((1.0 + 2.0 + 1.0) / 1000)
    assert cycle.max_speed_kmh == pytest.approx(7.2)


def test_cycle_arrays_are_read_only():
    cycle = load_cycle("udds")
    with pytest.raises(ValueError):
        cycle.speed_m_per_s[0] = 1.0


def test_load_by_name_and_path_agree():
    by_name = load_cycle("HWFET")
    by_path = load_cycle(CYCLES_DIR / "hwfet.csv")
    assert by_name.name == by_path.name == "hwfet"
    np.testing.assert_array_equal(by_name.speed_m_per_s, by_path.speed_m_per_s)
    assert "HWFET" in by_name.description


@pytest.mark.parametrize("name", COMPOSED)
def test_composed_cycle_is_continuous_and_rests_at_both_ends(name):
    cycle = load_cycle(name)
    assert cycle.name == name and cycle.description and cycle.sources
    assert cycle.dt_s == 1.0
    np.testing.assert_allclose(np.diff(cycle.time_s), 1.0)
    assert cycle.speed_m_per_s[0] == 0.0 and cycle.speed_m_per_s[-1] == 0.0
    # No jumps: the steepest step of a shipped composition is well under 4 m/s2.
    assert np.max(np.abs(np.diff(cycle.speed_m_per_s))) < 4.0


def test_us06_segment_is_the_window_of_us06():
    segment = load_cycle("us06_segment")
    us06 = load_cycle("us06")
    assert segment.steps == 85
    np.testing.assert_array_equal(segment.speed_m_per_s, us06.speed_m_per_s[45:131])
    # It climbs from rest to about 110 km/h and is back at rest within the window.
    assert 110 <= segment.max_speed_kmh <= 115
    assert np.all(segment.speed_m_per_s[:4] == 0) and np.all(segment.speed_m_per_s[-3:] == 0)


def test_pngv_meets_its_goals():
    cycle = load_cycle("pngv")
    kmh = cycle.speed_kmh
    t = cycle.time_s
    # 0 to 96 km/h in 14 s, from a standing start at t = 0.
    assert kmh[0] == 0 and kmh[1] > 0
    assert t[first_index(kmh, lambda v: v >= 96 - 1e-9)] == 14
    # 88 km/h held on a 6.5 % grade (grade[k] is the grade of step k).
    uphill = np.flatnonzero(cycle.grade[:-1] > 0)
    assert len(uphill) == 30
    np.testing.assert_allclose(cycle.grade[uphill], 0.065)
    np.testing.assert_allclose(kmh[uphill], 88)
    np.testing.assert_allclose(kmh[uphill + 1], 88)
    assert np.all(np.diff(uphill) == 1)
    # 88 to 112 km/h in 8 s, starting where the hold ends.
    passing = uphill[-1] + 1
    assert kmh[passing] == pytest.approx(88)
    assert kmh[passing + 8] == pytest.approx(112)
    assert np.all(kmh[passing + 1 : passing + 8] < 112)
    # Top speed 130 km/h, held (more than one sample).
    assert cycle.max_speed_kmh == pytest.approx(130)
    assert np.sum(np.isclose(kmh, 130)) > 1
    # A few minutes at most, not the 20-minute grade hold of the full PNGV goal.
    assert 60 <= cycle.duration_s <= 300


def test_pngv_hwfet_is_pngv_then_hwfet():
    combined, pngv, hwfet = (load_cycle(n) for n in ("pngv_hwfet", "pngv", "hwfet"))
    assert combined.duration_s == pngv.duration_s + hwfet.duration_s
    assert combined.steps == pngv.steps + hwfet.steps
    assert combined.distance_km == pytest.approx(pngv.distance_km + hwfet.distance_km)
    np.testing.assert_array_equal(combined.speed_m_per_s[: pngv.steps], pngv.speed_m_per_s[:-1])
    np.testing.assert_array_equal(combined.speed_m_per_s[pngv.steps :], hwfet.speed_m_per_s)
    np.testing.assert_array_equal(combined.grade[: pngv.steps], pngv.grade[:-1])


def test_list_cycles_returns_every_shipped_cycle():
    rows = list_cycles()
    names = [row["name"] for row in rows]
    assert names == sorted(names)
    assert SHIPPED <= set(names)
    on_disk = {p.stem for p in CYCLES_DIR.iterdir() if p.suffix in (".csv", ".yaml")}
    assert set(names) >= on_disk
    by_name = {row["name"]: row for row in rows}
    assert by_name["hwfet"]["duration_s"] == 765
    assert by_name["hwfet"]["steps"] == 765
    assert by_name["hwfet"]["distance_km"] == pytest.approx(16.507, abs=1e-3)
    assert by_name["us06"]["max_speed_kmh"] == pytest.approx(129.2, abs=0.05)
    for row in rows:
        assert {"name", "duration_s", "distance_km", "max_speed_kmh"} <= set(row)


def test_list_cycles_is_json_ready():
    rows = json.loads(json.dumps(list_cycles()))
    assert rows == list_cycles()


def test_format_cycles_table():
    text = format_cycles(list_cycles())
    lines = text.splitlines()
    assert lines[0].split()[0] == "name" and "distance [km]" in lines[0]
    assert len(lines) == 1 + len(list_cycles())
    hwfet = next(line for line in lines if line.startswith("hwfet "))
    assert hwfet.split() == ["hwfet", "765", "16.507", "96.4", "765"]
    udds = next(line for line in lines if line.startswith("udds "))
    assert "91.3" in udds  # 91.25 km/h, rounded once
    assert format_cycles([]) == "no cycles found"


def test_unknown_name_lists_known_ones():
    with pytest.raises(InputError) as info:
        load_cycle("nedc")
    assert "nedc" in str(info.value) and "hwfet" in str(info.value) and "pngv" in str(info.value)


def test_docstring_examples():
    failures, _ = doctest.testmod(cycles, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert failures == 0


# ----------------------------------------------------------------------------- composition


def write(directory: Path, name: str, text: str) -> Path:
    path = directory / name
    path.write_text(text, encoding="utf-8")
    return path


def test_points_are_resampled_at_one_second_with_held_grades(tmp_path):
    path = write(
        tmp_path,
        "ramp.yaml",
        """\
segments:
  - points: [[0, 0], [2.5, 36, 0.02], [4, 36, -0.01], [6, 0]]
""",
    )
    cycle = load_cycle(path)
    assert cycle.steps == 6
    np.testing.assert_allclose(cycle.speed_kmh, [0, 14.4, 28.8, 36, 36, 18, 0])
    # A point's grade holds until the next point; points without one take the segment's (0).
    np.testing.assert_allclose(cycle.grade, [0, 0, 0, 0.02, -0.01, -0.01, 0])


def test_joint_sample_is_shared_and_takes_the_next_segments_grade(tmp_path):
    path = write(
        tmp_path,
        "two.yaml",
        """\
segments:
  - points: [[0, 0], [3, 30]]
  - points: [[0, 30], [2, 30]]
    grade: 0.05
""",
    )
    cycle = load_cycle(path)
    assert cycle.steps == 5
    np.testing.assert_allclose(cycle.speed_kmh, [0, 10, 20, 30, 30, 30])
    np.testing.assert_allclose(cycle.grade, [0, 0, 0, 0.05, 0.05, 0.05])


def test_window_with_grade_override_and_local_reference(tmp_path):
    write(
        tmp_path,
        "base.csv",
        "time_s,speed_m_per_s,grade\n"
        + "".join(f"{t},{v},0\n" for t, v in enumerate([0, 1, 2, 3, 2, 1, 0])),
    )
    path = write(
        tmp_path,
        "hill.yaml",
        """\
segments:
  - {cycle: base, start_s: 0, end_s: 3, grade: 0.1}
  - {cycle: ./base.csv, start_s: 3}
""",
    )
    cycle = load_cycle(path, registry=only(tmp_path / "nowhere"))
    np.testing.assert_allclose(cycle.speed_m_per_s, [0, 1, 2, 3, 2, 1, 0])
    np.testing.assert_allclose(cycle.grade, [0.1, 0.1, 0.1, 0, 0, 0, 0])
    np.testing.assert_allclose(cycle.time_s, np.arange(7))


def test_compositions_nest(tmp_path):
    write(tmp_path, "inner.yaml", "segments:\n  - points: [[0, 0], [10, 36], [20, 0]]\n")
    write(tmp_path, "outer.yaml", "segments:\n  - cycle: inner\n  - cycle: inner\n")
    registry = only(tmp_path)
    outer = load_cycle("outer", registry=registry)
    assert outer.steps == 40 and outer.distance_km == pytest.approx(0.2)
    assert [row["name"] for row in list_cycles(registry)] == ["inner", "outer"]


def test_cycle_files_first_directory_wins(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    write(tmp_path / "a", "hwfet.yaml", "segments:\n  - points: [[0, 0], [2, 0]]\n")
    files = cycle_files(Registry(cycle_dirs=[tmp_path / "a", CYCLES_DIR]))
    assert files["hwfet"] == tmp_path / "a" / "hwfet.yaml"
    assert files["udds"] == CYCLES_DIR / "udds.csv"


def test_same_stem_twice_in_a_directory(tmp_path):
    write(tmp_path, "dup.csv", GOOD_CSV)
    write(tmp_path, "dup.yaml", "segments:\n  - points: [[0, 0], [2, 0]]\n")
    write(tmp_path, "fine.yaml", "segments:\n  - cycle: udds\n")
    registry = Registry(cycle_dirs=[tmp_path, CYCLES_DIR])
    # An unrelated pair does not break other lookups in the folder...
    assert load_cycle("fine", registry=registry).steps == 1369
    # ...but asking for the ambiguous name, or listing the folder, is an error.
    for call in (lambda: load_cycle("dup", registry=registry), lambda: list_cycles(registry)):
        with pytest.raises(
            InputError, match=r"two files define cycle 'dup': dup\.csv and dup\.yaml"
        ):
            call()


def test_documented_example_loads(tmp_path):
    text = (REPO / "docs" / "cycles.md").read_text(encoding="utf-8")
    example = text.split("```yaml\n", 1)[1].split("```", 1)[0]
    cycle = load_cycle(write(tmp_path, "hill_then_highway.yaml", example))
    assert cycle.steps == 60 + 765
    assert cycle.grade[0] == 0.04 and cycle.grade[42] == 0.0
    assert cycle.speed_kmh[12] == pytest.approx(80)


# ----------------------------------------------------------------------------- broken files

GOOD_CSV = "# provenance\ntime_s,speed_m_per_s,grade\n0,0,0\n1,1.5,0\n2,3.0,0\n3,0,0\n"

BROKEN_CSV = {
    "missing column": ("time_s,speed_m_per_s\n0,0\n1,1\n", ["speed", "grade", "line 1"]),
    "non-numeric cell": (
        GOOD_CSV.replace("1,1.5,0", "1,fast,0"),
        ["line 4", "speed_m_per_s", "'fast'"],
    ),
    "negative speed": (
        GOOD_CSV.replace("2,3.0,0", "2,-3.0,0"),
        ["line 5", "speed_m_per_s", "negative"],
    ),
    "non-uniform time": (GOOD_CSV.replace("3,0,0", "4,0,0"), ["line 6", "time_s", "uniformly"]),
    "time going back": (GOOD_CSV.replace("1,1.5,0", "-1,1.5,0"), ["line 4", "time_s"]),
    "one sample": ("time_s,speed_m_per_s,grade\n0,0,0\n", ["time_s", "at least 2 samples"]),
    "grade in percent": (GOOD_CSV.replace("2,3.0,0", "2,3.0,6.5"), ["line 5", "grade", "0.065"]),
    "ragged row": (GOOD_CSV.replace("1,1.5,0", "1,1.5"), ["line 4", "2 cells"]),
    "no header": ("# only a comment\n", ["header"]),
}


def assert_refused(path, fragments):
    """Loading ``path`` raises an InputError naming the file and every fragment."""
    with pytest.raises(InputError) as info:
        load_cycle(path)
    message = str(info.value)
    assert str(path) in message
    for fragment in fragments:
        assert fragment in message, (fragment, message)


@pytest.mark.parametrize("case", sorted(BROKEN_CSV))
def test_broken_csv(case, tmp_path):
    text, fragments = BROKEN_CSV[case]
    assert_refused(write(tmp_path, "broken.csv", text), fragments)


def test_good_csv_loads(tmp_path):
    cycle = load_cycle(write(tmp_path, "good.csv", GOOD_CSV))
    assert cycle.steps == 3 and cycle.description == "provenance"
    assert cycle.distance_km == pytest.approx((0.75 + 2.25 + 1.5) / 1000)


BROKEN_YAML = {
    "malformed YAML": ("segments: [unclosed\n", ["malformed YAML", "line"]),
    "unknown referenced cycle": (
        "segments:\n  - points: [[0, 0], [2, 0]]\n  - cycle: nedc\n",
        ["segments[1].cycle", "unknown cycle 'nedc'", "hwfet"],
    ),
    "discontinuous joint": (
        "segments:\n  - points: [[0, 0], [10, 50]]\n  - points: [[0, 40], [10, 0]]\n",
        ["segments[1]", "40 km/h", "50 km/h", "continuous"],
    ),
    "missing referenced file": (
        "segments:\n  - cycle: ./nowhere.csv\n",
        ["segments[0].cycle", "nowhere.csv", "not found"],
    ),
    "window off the samples": (
        "segments:\n  - {cycle: hwfet, start_s: 10.5}\n",
        ["segments[0].start_s", "sample time"],
    ),
    "window outside the cycle": (
        "segments:\n  - {cycle: hwfet, end_s: 900}\n",
        ["segments[0].end_s", "outside"],
    ),
    "window backwards": (
        "segments:\n  - {cycle: hwfet, start_s: 20, end_s: 10}\n",
        ["segments[0].end_s"],
    ),
    "both cycle and points": (
        "segments:\n  - {cycle: hwfet, points: [[0, 0], [1, 0]]}\n",
        ["segments[0]", "exactly one"],
    ),
    "unknown segment field": (
        "segments:\n  - {cycle: hwfet, repeat: 2}\n",
        ["segments[0].repeat", "unknown field"],
    ),
    "unknown top-level field": ("segment: []\n", ["segment", "unknown field"]),
    "no segments": ("name: broken\n", ["segments"]),
    "name differs from file": (
        "name: other\nsegments:\n  - cycle: hwfet\n",
        ["field 'name'", "broken"],
    ),
    "trace not starting at 0": (
        "segments:\n  - points: [[1, 0], [2, 0]]\n",
        ["segments[0].points[0]", "time 0"],
    ),
    "trace times not increasing": (
        "segments:\n  - points: [[0, 0], [5, 10], [5, 0]]\n",
        ["segments[0].points[2]"],
    ),
    "trace ends between steps": (
        "segments:\n  - points: [[0, 0], [2.5, 0]]\n",
        ["segments[0].points[1]", "whole number"],
    ),
    "bad point": (
        "segments:\n  - points: [[0, 0], [1, fast]]\n",
        ["segments[0].points[1]", "number"],
    ),
    "grade in percent": (
        "segments:\n  - {points: [[0, 0], [2, 0]], grade: 6.5}\n",
        ["segments[0].grade", "0.065"],
    ),
}


@pytest.mark.parametrize("case", sorted(BROKEN_YAML))
def test_broken_composition(case, tmp_path):
    text, fragments = BROKEN_YAML[case]
    assert_refused(write(tmp_path, "broken.yaml", text), fragments)


def test_reference_loop(tmp_path):
    first = write(tmp_path, "first.yaml", "segments:\n  - cycle: second\n")
    write(tmp_path, "second.yaml", "segments:\n  - cycle: hwfet\n  - cycle: first\n")
    with pytest.raises(InputError) as info:
        load_cycle(first)
    message = str(info.value)
    assert "second.yaml" in message and "segments[1].cycle" in message
    assert "first -> second -> first" in message


def test_self_reference(tmp_path):
    path = write(tmp_path, "me.yaml", "segments:\n  - cycle: me\n")
    with pytest.raises(InputError, match=r"me\.yaml.*segments\[0\]\.cycle.*loop"):
        load_cycle(path)


def test_error_in_referenced_file_names_that_file(tmp_path):
    write(tmp_path, "bad.csv", GOOD_CSV.replace("1,1.5,0", "1,x,0"))
    path = write(tmp_path, "uses_bad.yaml", "segments:\n  - cycle: bad\n")
    with pytest.raises(InputError) as info:
        load_cycle(path)
    assert "bad.csv" in str(info.value) and "line 4" in str(info.value)


def test_missing_file():
    with pytest.raises(InputError, match="not found"):
        load_cycle("no/such/cycle.csv")
