"""What a batch or search folder holds stays true to what was run (issue 11 C10, E).

On 4a6a0fe a different sweep into an existing batch folder was accepted silently, the old
plots stayed beside the new table, ``runs[]`` did not say which sweep each run used, a changed
measured CSV recomputed every case without a word, and ``critical --out`` wrote into a batch
folder.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import yaml
from test_batch import short_case, write_sweep
from typer.testing import CliRunner

from railforce.batch import read_manifest
from railforce.case.sweep import load_sweep
from railforce.cli import app

runner = CliRunner()
SAMPLES = Path(__file__).resolve().parents[1] / "samples"


def _batch(*args: str):
    return runner.invoke(app, ["batch", *args, "-j", "1", "-q"])


def _quick_plots(monkeypatch):
    """railforce.plots.sweep_plots as small text files naming the cases drawn (the real
    figures cost seconds; what is tested here is which files stay)."""
    from railforce import plots

    def fake(points, x, parameters, out_dir, *, title="", reference=(),
             formats=("png", "svg")):
        folder = Path(out_dir)
        folder.mkdir(parents=True, exist_ok=True)
        drawn = ", ".join(sc.label for sc, _ in points)
        out = {}
        for name in ("frame_force", "y_q"):
            out[name] = {}
            for fmt in formats:
                (folder / f"{name}.{fmt}").write_text(drawn)
                out[name][fmt] = str(folder / f"{name}.{fmt}")
        return out

    monkeypatch.setattr(plots, "sweep_plots", fake)


def test_another_sweep_is_refused_unless_asked_and_old_plots_do_not_stay(tmp_path,
                                                                         monkeypatch):
    _quick_plots(monkeypatch)
    out = tmp_path / "out"
    first = write_sweep(tmp_path / "a", {"grid": {"speed": ["20 m/s", "30 m/s"]}})
    res = _batch(str(first), "--out", str(out))
    assert res.exit_code == 0, res.output
    assert sorted(p.name for p in (out / "plots").iterdir())  # figures of the first sweep
    before = (out / "batch.json").read_text()
    sha_a = load_sweep(first).sha256

    second = write_sweep(tmp_path / "b", {"grid": {"speed": ["20 m/s", "25 m/s"]}})
    sha_b = load_sweep(second).sha256
    res = _batch(str(second), "--out", str(out))
    assert res.exit_code == 1, res.output
    assert str(out) in res.output and sha_a[:16] in res.output and sha_b[:16] in res.output
    assert "--new-sweep" in res.output and "Traceback" not in res.output
    assert (out / "batch.json").read_text() == before      # nothing was touched

    res = _batch(str(second), "--out", str(out), "--new-sweep", "--no-plots")
    assert res.exit_code == 0, res.output
    assert "reused 1" in res.output and "another sweep" in res.output
    manifest = read_manifest(out)
    assert [(r["sweep"]["sha256"], r["sweep"]["source"]) for r in manifest["runs"]] == [
        (sha_a, str(first)), (sha_b, str(second))]
    assert manifest["runs"][1]["sweep_changed"] is True
    assert manifest["sweep"]["sha256"] == sha_b
    # the figures of the first sweep do not stay beside the second one's table
    assert manifest["plots"] == {}
    assert not (out / "plots").exists() or not list((out / "plots").iterdir())
    records = [json.loads((out / c["folder"] / "batch-case.json").read_text())
               for c in manifest["cases"]]
    assert {r["sweep_sha256"] for r in records} == {sha_a, sha_b}   # 20 m/s from the first

    # the same sweep again resumes without the flag (and draws its own figures)
    res = _batch(str(second), "--out", str(out))
    assert res.exit_code == 0 and "computed 0, reused 2" in res.output
    assert (out / "plots" / "frame_force.svg").read_text() == "speed=20 m/s, speed=25 m/s"

    # a sweep that cannot be plotted (one point): its run removes the figures it replaces
    single = write_sweep(tmp_path / "c", {"grid": {"speed": ["30 m/s"]}})
    res = _batch(str(single), "--out", str(out), "--new-sweep")
    assert res.exit_code == 0, res.output
    assert read_manifest(out)["plots"] == {}
    assert not (out / "plots").exists() or not list((out / "plots").iterdir())


def _measured_case(folder: Path) -> Path:
    """A 60 m run over a copy of the measured sample file (samples/track-measured.csv)."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "track.csv").write_bytes((SAMPLES / "track-measured.csv").read_bytes())
    case = yaml.safe_load((SAMPLES / "track-measured.yaml").read_text())
    case["track"]["irregularities"][0]["file"] = "track.csv"
    case["distance"] = "60 m"
    case.pop("output", None)
    (folder / "base.yaml").write_text(yaml.safe_dump(case))
    sweep = folder / "sweep.yaml"
    sweep.write_text(yaml.safe_dump({"title": "measured", "base": "base.yaml",
                                     "grid": {"speed": ["25 m/s", "30 m/s"]}}))
    return sweep


def test_a_changed_measured_file_is_named_with_the_cases_it_recomputed(tmp_path):
    sweep = _measured_case(tmp_path / "sw")
    out = tmp_path / "out"
    res = _batch(str(sweep), "--out", str(out), "--no-plots")
    assert res.exit_code == 0, res.output
    manifest = read_manifest(out)
    csv_file = str(tmp_path / "sw" / "track.csv")
    assert [i["file"] for i in manifest["inputs"] if i["role"] == "measured"] == [csv_file]
    old_sha = next(i["sha256"] for i in manifest["inputs"] if i["role"] == "measured")
    assert all(any(i["file"] == csv_file for i in c["inputs"]) for c in manifest["cases"])

    # one recorded value changes by 0.2 mm (a row inside the run: 12130.00 m is s = 30 m)
    path = tmp_path / "sw" / "track.csv"
    lines = path.read_text().splitlines()
    k = next(i for i, line in enumerate(lines) if line.startswith("12130.00,"))
    cells = lines[k].split(",")
    cells[1] = f"{float(cells[1]) + 0.2:.1f}"
    lines[k] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")

    res = _batch(str(sweep), "--out", str(out), "--no-plots")
    assert res.exit_code == 0, res.output
    text = " ".join(res.output.split())
    assert f"the measured file {csv_file} changed since the last run" in text
    assert "2 case(s) recomputed" in text and "computed 2, reused 0" in text
    change = read_manifest(out)["runs"][-1]["input_changes"]
    assert len(change) == 1 and change[0]["file"] == csv_file
    assert change[0]["sha256_before"] == old_sha != change[0]["sha256_now"]
    assert change[0]["cases_recomputed"] == 2
    # unchanged since: nothing to say, nothing recomputed
    res = _batch(str(sweep), "--out", str(out), "--no-plots")
    assert res.exit_code == 0 and "changed since" not in res.output
    assert "computed 0, reused 2" in res.output


def test_critical_keeps_to_its_own_folder(tmp_path):
    case = tmp_path / "case.yaml"
    case.write_text(yaml.safe_dump(short_case()))
    sweep = write_sweep(tmp_path / "sw", {"grid": {"speed": ["30 m/s"]}})
    batch_dir = tmp_path / "batch"
    assert _batch(str(sweep), "--out", str(batch_dir), "--no-plots").exit_code == 0
    listing = sorted(p.name for p in batch_dir.iterdir())

    def critical(out: Path):
        return runner.invoke(app, ["critical", str(case), "--criterion", "any",
                                   "--from", "20 m/s", "--to", "30 m/s", "--scan", "2",
                                   "--tol", "10 m/s", "-j", "1", "-q", "--out", str(out)])

    res = critical(batch_dir)
    assert res.exit_code == 1, res.output
    assert str(batch_dir) in res.output and "batch folder" in res.output
    assert "Traceback" not in res.output
    assert sorted(p.name for p in batch_dir.iterdir()) == listing   # nothing written there
    # a folder of other files is refused as well
    other = tmp_path / "mine"
    other.mkdir()
    (other / "notes.txt").write_text("keep")
    res = critical(other)
    assert res.exit_code == 1 and "not a critical-search folder" in res.output
    assert [p.name for p in other.iterdir()] == ["notes.txt"]

    # its own folder: a second search resumes, computing nothing again
    own = tmp_path / "search"
    assert critical(own).exit_code in (0, 3)
    stamps = {p: p.stat().st_mtime_ns for p in (own / "cases").rglob("summary.json")}
    assert len(stamps) == 2
    again = critical(own)
    assert again.exit_code in (0, 3), again.output
    assert {p: p.stat().st_mtime_ns for p in stamps} == stamps
    # and a batch is not run into a search folder
    res = _batch(str(sweep), "--out", str(own))
    assert res.exit_code == 1 and "critical-search folder" in res.output


def test_batch_rows_carry_the_verdict_and_its_validity(tmp_path):
    from test_search_undetermined import dip_case

    sweep = write_sweep(tmp_path / "sw", {"grid": {"speed": ["25 m/s", "40 m/s"]}},
                        base=dip_case())
    out = tmp_path / "out"
    res = _batch(str(sweep), "--out", str(out), "--no-plots")
    assert res.exit_code == 0, res.output
    with open(out / "results.csv") as fh:
        slow, fast = list(csv.DictReader(fh))
    for row in (slow, fast):
        for col in ("verdict", "verdict_reasons", "creep_above_friction", "model_valid",
                    "first_event.kind", "first_event.x_m", "evaluated_from_x_m",
                    "evaluated_to_x_m", "derailment_yq_2m.state",
                    "derailment_yq_2m.state_reason"):
            assert col in row
    assert slow["verdict"] == "satisfied" and slow["model_valid"] == "true"
    assert slow["first_event.kind"] == "" and float(slow["evaluated_to_x_m"]) == 60.0
    # 40 m/s lifts a wheel: a violation, with the event and the shortened stretch
    assert fast["verdict"] == "violated" and fast["model_valid"] == "false"
    assert fast["first_event.kind"] == "wheel_lift" and fast["derailment_yq_2m.state"] == \
        "violated"
    assert float(fast["first_event.x_m"]) < float(fast["evaluated_to_x_m"]) + 5.0 < 60.0
    assert fast["derailment_yq_2m.passed"] == "false"
    # a criterion that passed before the lift is not a pass
    undetermined = [k[:-len(".state")] for k, v in fast.items()
                    if k.endswith(".state") and v == "undetermined"]
    assert undetermined and all(fast[f"{k}.passed"] == "false" for k in undetermined)
    assert fast["creep_above_friction"] in ("true", "false")
    manifest = read_manifest(out)
    assert [c["verdict"] for c in manifest["cases"]] == ["satisfied", "violated"]
    assert manifest["verdicts"]["violated"] == 1 and manifest["verdicts"]["satisfied"] == 1
    assert "wheel_lift" in res.output and "violated" in res.output
    # --fail-on-violation sees it
    assert _batch(str(sweep), "--out", str(out), "--no-plots",
                  "--fail-on-violation").exit_code == 4  # violated (2: usage)
