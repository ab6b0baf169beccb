"""A killed or failed 'railforce critical' leaves no answer behind (docs/batch.md, "A killed
or failed search").

On b6a362c a search killed after its scan left evaluations.csv (sealed in manifest.json)
without search.json: a table of evaluations that read like a finished search. Now the folder
says it is incomplete until the search ends: search.json "complete": false with the options
and the error, the evaluations so far in evaluations.partial.csv, no evaluations.csv; the
same search resumes from it, another one is refused (exit 1) unless --force.
"""

from __future__ import annotations

import csv
import json

import pytest
import yaml
from test_search_undetermined import dip_case
from typer.testing import CliRunner

from railforce.batch import BatchError, find_critical
from railforce.cli import app
from railforce.outputs import verify_manifest
from railforce.report.data import ReportError, folder_kind

runner = CliRunner()
OPTIONS = dict(criterion="derailment_yq_2m", tolerance="5 m/s", scan=2, per_iteration=2)


def _case(tmp_path):
    case = tmp_path / "dip.yaml"
    data = dip_case()
    data["solver"] = {"max_step": "5 ms", "output_step": "5 ms"}
    case.write_text(yaml.safe_dump(data))
    return case


def _killed_after_scan(monkeypatch):
    """simulate_batch runs the scan (the first call) and is killed at the next."""
    from railforce import simulation

    real, calls = simulation.simulate_batch, []

    def killed(cases, progress=None):
        if sum(calls) >= 2:  # the scan's two cases are done
            raise KeyboardInterrupt
        calls.append(len(cases))
        return real(cases, progress=progress)

    monkeypatch.setattr(simulation, "simulate_batch", killed)
    return calls


def test_a_killed_search_is_marked_incomplete_and_resumes(tmp_path, monkeypatch):
    case, out = _case(tmp_path), tmp_path / "s"
    calls = _killed_after_scan(monkeypatch)
    with pytest.raises(KeyboardInterrupt):
        find_critical(case, "speed", "25 m/s", "40 m/s", out_dir=out, **OPTIONS)
    assert sum(calls) == 2  # killed in the first iteration after the scan
    assert not (out / "evaluations.csv").exists()  # no table that reads as a finished search
    marker = json.loads((out / "search.json").read_text())
    assert marker["complete"] is False and marker["status"] == "incomplete"
    assert marker.get("passing") is None and marker.get("violating") is None  # no answer
    assert "KeyboardInterrupt" in marker["error"] and "not an answer" in marker["reason"]
    assert marker["request"]["criterion"] == "derailment_yq_2m"
    with open(out / "evaluations.partial.csv") as fh:
        assert [float(r["value"]) for r in csv.DictReader(fh)] == [25.0, 40.0]
    assert verify_manifest(out) == []  # what is there is sealed as written
    with pytest.raises(ReportError, match="incomplete"):
        folder_kind(out)

    # another search into it is refused, the folder untouched
    before = (out / "search.json").read_bytes()
    with pytest.raises(BatchError, match=r"incomplete search .*--force"):
        find_critical(case, "speed", "25 m/s", "40 m/s", out_dir=out,
                      **{**OPTIONS, "criterion": "wheel_unloading"})
    res = runner.invoke(app, ["critical", str(case), "--criterion", "wheel_unloading",
                              "--from", "25 m/s", "--to", "40 m/s", "--scan", "2",
                              "--tol", "5 m/s", "--per-iteration", "2", "-j", "1", "-q",
                              "--out", str(out)])
    assert res.exit_code == 1 and "incomplete search" in res.output, res.output
    assert "Traceback" not in res.output and (out / "search.json").read_bytes() == before

    # the same search resumes: the scan's cases are reused, the answer written
    monkeypatch.undo()
    stamps = {p: p.stat().st_mtime_ns for p in (out / "cases").rglob("summary.json")}
    assert len(stamps) == 2
    done = find_critical(case, "speed", "25 m/s", "40 m/s", out_dir=out, **OPTIONS)
    assert {p: p.stat().st_mtime_ns for p in stamps} == stamps
    assert any("resumed an incomplete search" in n for n in done.notes)
    saved = json.loads((out / "search.json").read_text())
    assert saved["complete"] is True and saved["status"] == done.status != "incomplete"
    assert (out / "evaluations.csv").is_file()
    assert not (out / "evaluations.partial.csv").exists()
    assert verify_manifest(out) == [] and folder_kind(out) == "search"


def test_force_discards_an_incomplete_search_of_other_options(tmp_path, monkeypatch):
    case, out = _case(tmp_path), tmp_path / "s"
    _killed_after_scan(monkeypatch)
    with pytest.raises(KeyboardInterrupt):
        find_critical(case, "speed", "25 m/s", "40 m/s", out_dir=out, **OPTIONS)
    monkeypatch.undo()
    res = runner.invoke(app, ["critical", str(case), "--criterion", "wheel_unloading",
                              "--from", "25 m/s", "--to", "40 m/s", "--scan", "2",
                              "--tol", "15 m/s", "-j", "1", "-q", "--out", str(out),
                              "--force"])
    assert res.exit_code in (0, 3), res.output
    assert "discarded" in res.output
    saved = json.loads((out / "search.json").read_text())
    assert saved["complete"] is True and saved["criterion"] == "wheel_unloading"
