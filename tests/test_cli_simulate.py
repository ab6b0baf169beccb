"""railforce simulate from the command line: outputs, exit codes, errors without tracebacks."""

from __future__ import annotations

import csv
import json

import yaml
from conftest import SAMPLES, lateral_sinusoid, paper_case
from typer.testing import CliRunner

from railforce.cli import app

runner = CliRunner()


def _short_case(tmp_path, **changes):
    data = paper_case(distance="60 m", track_irregularities=[
        lateral_sinusoid(amplitude="3 mm", start="5 m", fade_in="10 m")], **changes)
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_simulate_writes_summary_and_histories(tmp_path):
    case = _short_case(tmp_path)
    out = tmp_path / "out"
    res = runner.invoke(app, ["simulate", str(case), "--out", str(out), "-q"])
    assert res.exit_code == 0, res.output
    summary = json.loads((out / "summary.json").read_text())
    assert summary["railforce_version"]
    assert len(summary["case"]["sha256"]) == 64
    assert summary["solver"]["method"] == "dopri5" and summary["solver"]["steps"] > 0
    names = [w["name"] for w in summary["wheelsets"]]
    assert names == ["ws1", "ws2", "ws3", "ws4"]
    for w in summary["wheelsets"]:
        assert w["frame_force_max_kN"] > 0.1  # nonzero for every wheelset of each bogie
        assert {"creep_force_lateral_max_kN", "directing_force_max_kN", "y_q_max"} <= set(w)
    with open(out / "histories.csv") as fh:
        header = next(csv.reader(fh))
    assert {"t_s", "x_m", "ws1.frame_force_N", "ws1.L.wheel_load_N", "ws4.R.y_q_-",
            "ws2.L.directing_force_N", "frame1.psi_rad"} <= set(header)
    assert "frame force" in res.output


def test_existing_output_needs_force(tmp_path):
    case = _short_case(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    res = runner.invoke(app, ["simulate", str(case), "--out", str(out), "-q"])
    assert res.exit_code != 0 and "--force" in res.output
    assert not (out / "summary.json").exists()


def test_same_case_same_numbers_and_hash(tmp_path):
    case = _short_case(tmp_path)
    a, b = tmp_path / "a", tmp_path / "b"
    for out in (a, b):
        assert runner.invoke(app, ["simulate", str(case), "--out", str(out), "-q"]).exit_code == 0
    sa, sb = (json.loads((d / "summary.json").read_text()) for d in (a, b))
    assert sa["case"]["sha256"] == sb["case"]["sha256"]
    assert sa["wheelsets"] == sb["wheelsets"]
    assert (a / "histories.csv").read_bytes() == (b / "histories.csv").read_bytes()


def test_malformed_case_exit_1_names_the_field(tmp_path):
    data = paper_case()
    data["speed"] = "fast"
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    res = runner.invoke(app, ["simulate", str(path)])
    assert res.exit_code == 1
    assert "speed" in res.output and "bad.yaml" in res.output
    assert "Traceback" not in res.output


def test_fail_on_violation_exit_code(tmp_path):
    res = runner.invoke(app, ["simulate", str(SAMPLES / "criteria-violation.yaml"), "-q",
                              "--no-histories", "--fail-on-violation"])
    assert res.exit_code == 4, res.output  # violated; 2 is a usage error
    assert "FAIL" in res.output
