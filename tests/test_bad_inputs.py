"""Hostile and broken inputs (tests/data/bad and generated files) through ``railforce validate``.

Each must give exit code 1 and a message that names the file, the line (where there is one)
and the field, with no traceback, quickly (a hang guard, not a benchmark).
"""

import filecmp
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

# the run checks use these (numpy, scipy): imported once here, not timed as one file's check
import railforce.criteria.processing  # noqa: F401
import railforce.simulation  # noqa: F401
from railforce.case import load_case
from railforce.case.yamlio import MAX_BYTES
from railforce.cli import app
from railforce.errors import CaseError

BAD = Path(__file__).resolve().parent / "data" / "bad"
GOOD = Path(__file__).resolve().parent / "data" / "good"
ANY_LINE = ...
TIME_LIMIT = 2.0  # [s] generous: every case takes well under 0.2 s

# file -> [(line, field path, fragment of the message)], optionally (file named, ...)
CORPUS: dict[str, list[tuple]] = {
    "empty.yaml": [(None, "", "the file is empty")],
    "not_yaml.yaml": [(3, "", "not valid YAML")],
    "top_list.yaml": [(1, "", "the top level must be a mapping")],
    "unknown_key.yaml": [(17, "colour", "unknown key 'colour'; allowed keys: title")],
    "missing_field.yaml": [(None, "speed", "required field is missing")],
    "wrong_type.yaml": [(6, "track.flange_clearance", "expected a mapping")],
    "negative_mass_override.yaml": [
        (5, "vehicle.overrides.bodies.body.mass", "must be greater than 0 t, got '-5 t'")],
    "zero_stiffness.yaml": [
        (7, "track.rail_lateral_stiffness", "must be greater than 0 MN/m, got '0 MN/m'")],
    "nan.yaml": [(13, "track.irregularities.0.amplitude", "'nan mm' is not a finite number"),
                 (18, "contact.creep_gamma", "nan is not a finite number")],
    "inf.yaml": [(15, "speed", "'inf km/h' is not a finite number"),
                 (18, "contact.friction_tread", "inf is not a finite number")],
    "absurd_speed.yaml": [(15, "speed", "must be at most 540 km/h, got '1e6 km/h'")],
    "absurd_distance.yaml": [(16, "distance", "must be at most 100000 m, got '1e9 m'")],
    "wrong_unit_kind.yaml": [(5, "track.gauge", "'1520 kN' is a force, expected a length")],
    "unknown_unit.yaml": [(5, "track.gauge", "unknown unit 'furlong' in '1520 furlong'")],
    "bare_number.yaml": [(15, "speed", "expected a quantity with a unit, e.g. '30 m/s', "
                                       "got a bare number 30")],
    "python_tag.yaml": [
        (1, "", "the YAML tag '!!python/object/apply:os.system' is not allowed")],
    "billion_laughs.yaml": [(ANY_LINE, "", "more than 50000 YAML nodes after alias expansion")],
    "recursive_alias.yaml": [(17, "", "recursive alias '*n'")],
    "preset_missing.yaml": [(3, "vehicle.preset", "unknown vehicle preset 'no_such_vehicle'")],
    "preset_escape.yaml": [(3, "vehicle.preset", "is outside the case file's folder")],
    "duplicate_keys.yaml": [(17, "", "duplicate key 'speed' (first at line 15)")],
    "distance_and_duration.yaml": [
        (17, "duration", "give exactly one of distance and duration, not both")],
    "unknown_override.yaml": [
        (5, "vehicle.overrides.element_types.primery.stiffness.y",
         "unknown key 'primery' in 'element_types' (did you mean 'primary'?)")],
    "override_wrong_kind.yaml": [
        (5, "vehicle.overrides.wheel.flange_angle", "'70 mm' is a length, expected an angle")],
    "unknown_irregularity.yaml": [
        (10, "track.irregularities.0",
         "unknown type 'defekt'; expected one of: 'sinusoid', 'defect', 'psd', 'measured'")],
    "many_errors.yaml": [
        (5, "track.gauge", "expected a quantity with a unit"),
        (11, "track.irregularities.0.plane", "expected 'lateral' or 'vertical'"),
        (13, "track.irregularities.0.amplitude", "'6 kN' is a force"),
        (18, "solver.method", "expected 'dopri5' or 'rk4', got 'euler'")],
    "vehicle_bad_field_case.yaml": [
        ("vehicle_bad_field.yaml", 20, "bodies.frame1.mass.value",
         "'4.6 mm' is a length, expected a mass")],
    "vehicle_bad_topology_case.yaml": [
        ("vehicle_bad_topology.yaml", 108, "connections.3.bodies.1", "unknown body 'ws9'")],
    # found before the run (issue 11 D13): what used to fail only after the computation
    "short_run.yaml": [
        (17, "distance", "results count only from 34.56 m (the end of the run-in 15 m plus "
                         "the length of the vehicle 19.56 m)")],
    "crawling_speed.yaml": [(15, "speed", "below the lowest speed railforce integrates, 1 m/s")],
    "coarse_output_step.yaml": [
        (18, "solver.output_step", "too coarse for the EN 14363 low-pass at 20 Hz")],
    "output_step_longer_than_run.yaml": [
        (18, "solver.output_step", "output_step 1000 ms is longer than the run (0.5 s)")],
    "rk4_tiny_step.yaml": [
        (19, "solver.fixed_step", "rk4 with fixed_step 0.001 ms over 3600 s takes 3.6e+09 "
                                  "steps"),
        (20, "solver.output_step", "1,800,001 samples x 192 columns x 8 B")],
    "unit_typo.yaml": [(15, "speed", "unknown unit 'kmh' in '92 kmh' (did you mean 'km/h'?)")],
}
SUPPORT = {"vehicle_min.yaml", "vehicle_bad_field.yaml", "vehicle_bad_topology.yaml"}

runner = CliRunner()


def _validate(path: Path):
    start = time.perf_counter()
    result = runner.invoke(app, ["validate", str(path)])
    elapsed = time.perf_counter() - start
    assert elapsed < TIME_LIMIT, f"{path.name} took {elapsed:.2f} s"
    assert result.exit_code == 1, result.output
    assert result.exception is None or isinstance(result.exception, SystemExit), \
        result.exception
    assert "Traceback" not in result.output
    assert result.stdout == ""
    return result.stderr.splitlines()


def _expect(lines: list[str], file: Path, line, path: str, fragment: str) -> None:
    where = str(file) if line is None else f"{file}:{line}"
    for text in lines:
        if line is ANY_LINE:
            head, _, rest = text.partition(": ")
            ok = head.startswith(f"{file}:") and head[len(str(file)) + 1:].isdigit()
        else:
            ok = text.startswith(f"{where}: ")
            rest = text[len(where) + 2:]
        if ok and (rest.startswith(f"{path}: ") if path else True) and fragment in rest:
            return
    pytest.fail(f"no line {where}: {path}: ...{fragment}... in\n" + "\n".join(lines))


def test_every_bad_file_is_in_the_corpus_table():
    on_disk = {p.name for p in BAD.glob("*.yaml")}
    assert on_disk - SUPPORT == set(CORPUS)


def test_bad_folder_uses_the_same_test_vehicle():
    assert filecmp.cmp(BAD / "vehicle_min.yaml", GOOD / "vehicle_min.yaml", shallow=False)


@pytest.mark.parametrize("name", sorted(CORPUS))
def test_bad_file(name, monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("a case file made railforce run a command")

    monkeypatch.setattr(os, "system", refuse)
    monkeypatch.setattr(subprocess, "Popen", refuse)
    path = BAD / name
    lines = _validate(path)
    assert lines[0] == f"FAIL {path} ({len(lines) - 1} problem{'s' * (len(lines) != 2)})"
    for expected in CORPUS[name]:
        if isinstance(expected[0], str):            # a problem inside the vehicle file
            _expect(lines[1:], BAD / expected[0], *expected[1:])
        else:
            _expect(lines[1:], path, *expected)
    assert len(lines) - 1 == len(CORPUS[name]), lines


def test_library_raises_case_error_with_the_same_problems():
    with pytest.raises(CaseError) as info:
        load_case(BAD / "nan.yaml")
    assert [(p.line, p.path) for p in info.value.problems] == [
        (13, "track.irregularities.0.amplitude"), (18, "contact.creep_gamma")]


# -- generated inputs ----------------------------------------------------------------------

def _good_text() -> str:
    return (GOOD / "case_min.yaml").read_text(encoding="utf-8")


GENERATED = {
    "too_large.yaml": (lambda: b"# padding\n" * (MAX_BYTES // 10 + 1),
                       None, "", "file is too large"),
    "nul.yaml": (lambda: b'title: "x"\nnotes: a\x00b\n', 2, "", "binary data (a NUL byte)"),
    "binary.yaml": (lambda: bytes(range(256)) * 4, 1, "", "binary data"),
    "latin1.yaml": (lambda: 'title: "caf\xe9"\n'.encode("latin-1"), 1, "", "not UTF-8 text"),
    "utf16.yaml": (lambda: _good_text().encode("utf-16"), ANY_LINE, "", "binary data"),
    "control.yaml": (lambda: b'title: "bell \x07"\n', 1, "",
                     "control characters are not allowed"),
    "deep.yaml": (lambda: b"title: " + b"[" * 200 + b"]" * 200 + b"\n", 1, "",
                  "nested deeper than 50 levels"),
    "very_deep.yaml": (lambda: b"title: " + b"[" * 500_000 + b"]" * 500_000 + b"\n", 1, "",
                       "nesting depth"),
    "many_keys.yaml": (lambda: "".join(f"k{i}: {i}\n" for i in range(60_000)).encode(),
                       ANY_LINE, "", "more than 50000 YAML nodes"),
    "flow_list.yaml": (lambda: b"notes: [" + b"1," * 400_000 + b"1]\n", 1, "",
                       "more than 50000 YAML nodes"),
    "huge_notes.yaml": (lambda: _good_text().encode() + b"notes: " + b"x" * 1_000_000 + b"\n",
                        ANY_LINE, "notes", "at most 20000 characters"),
    "huge_int.yaml": (lambda: _good_text().encode() + b"notes: " + b"9" * 10_000 + b"\n",
                      ANY_LINE, "", "is not a valid !!int value"),
    "bom.yaml": (lambda: b"\xef\xbb\xbf" + _good_text().encode().replace(
        b"vehicle_min.yaml", b"missing.yaml"), 5, "vehicle.preset", "not found"),
}


@pytest.mark.parametrize("name", sorted(GENERATED))
def test_generated_bad_file(tmp_path, name):
    make, line, path, fragment = GENERATED[name]
    file = tmp_path / name
    file.write_bytes(make())
    if name == "too_large.yaml":
        assert file.stat().st_size > MAX_BYTES
    elif name not in ("huge_notes.yaml",):
        assert file.stat().st_size <= MAX_BYTES
    lines = _validate(file)
    _expect(lines[1:], file, line, path, fragment)


def test_a_directory_and_a_missing_file(tmp_path):
    _expect(_validate(tmp_path)[1:], tmp_path, None, "", "is a directory")
    _expect(_validate(tmp_path / "nope.yaml")[1:], tmp_path / "nope.yaml", None, "",
            "file not found")


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_a_fifo_is_refused_without_blocking(tmp_path):
    fifo = tmp_path / "case.yaml"
    os.mkfifo(fifo)
    _expect(_validate(fifo)[1:], fifo, None, "", "is not a regular file")


def test_a_file_of_exactly_the_size_limit_is_read(tmp_path):
    text = _good_text().encode()
    file = tmp_path / "case.yaml"
    file.write_bytes(text + b"#" * (MAX_BYTES - len(text)))
    assert file.stat().st_size == MAX_BYTES
    (tmp_path / "vehicle_min.yaml").write_bytes((GOOD / "vehicle_min.yaml").read_bytes())
    assert load_case(file).title.startswith("Test case")


# -- the same through a real process -------------------------------------------------------

#: one file through a real interpreter in the default run (the YAML tag that would run a
#: command); the others, checked in-process by test_bad_file / test_generated_bad_file too,
#: with -m slow (~1.3 s each: an interpreter start and railforce's imports)
@pytest.mark.parametrize("name", ["python_tag.yaml", *(
    pytest.param(n, marks=pytest.mark.slow)
    for n in ("billion_laughs.yaml", "preset_escape.yaml", "too_large.yaml"))])
def test_bad_file_in_a_subprocess(tmp_path, name):
    path = BAD / name
    if name == "too_large.yaml":
        path = tmp_path / name
        path.write_bytes(GENERATED[name][0]())
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "railforce", "validate", str(path)],
                          capture_output=True, text=True, timeout=60)
    elapsed = time.perf_counter() - start
    assert elapsed < TIME_LIMIT + 3.0, f"{elapsed:.2f} s (interpreter start included)"
    assert proc.returncode == 1
    assert "Traceback" not in proc.stdout + proc.stderr
    assert "pwned" not in proc.stdout          # os.system("echo pwned") did not run
    assert proc.stderr.startswith(f"FAIL {path} (1 problem)\n{path}")
    expected = {"python_tag.yaml": f"{path}:1: the YAML tag",
                "billion_laughs.yaml": "YAML nodes after alias expansion",
                "preset_escape.yaml": f"{path}:3: vehicle.preset: ",
                "too_large.yaml": f"{path}: file is too large"}[name]
    assert expected in proc.stderr
