"""The Y/Q of a lifted wheel is +inf, the most dangerous value there is, not a missing one.

summary.json writes a value that is not finite as null with ``value_text: "+inf"`` (strict
JSON, docs/outputs.md). On 1ce1c6b everything that read summaries back took the null for
"no value": results.csv left ``derailment_yq_2m.value`` empty (docs/batch.md: "an infinite
value (Y/Q of a lifted wheel) as inf, a value not evaluated as empty"), and
``railforce uncertainty`` counted every lifted run as ``missing`` in the quantiles of the
governing value and margin, so that with 15 of 16 runs lifted it printed the value
q05 / q50 / q95 of the one run that kept its wheels on the rails (0.634 / 0.634 / 0.634
against a limit of 0.943) and a median margin of +33 % (docs/uncertainty.md: "an infinite
Y/Q stays infinite").
"""

from __future__ import annotations

import copy
import csv
import math

import pytest
import yaml
from test_uncertainty import tiny_case

from railforce.batch import compact_summary, evaluation_state, summary_row
from railforce.batch.table import _cell
from railforce.report import uncertainty as report_uncertainty
from railforce.report.i18n import Lang
from railforce.uncertainty import run_uncertainty


def _lifted(result: dict) -> dict:
    """A governing Y/Q result as summary.json writes it for a wheel that lifted."""
    return {**result, "value": None, "value_text": "+inf", "margin": None, "passed": False,
            "state": "violated",
            "state_reason": "the wheel lifted off its rail (Q <= 0) at x = 26.60 m"}


def lifted_summary() -> dict:
    yq = {"name": "derailment_yq_2m.ws1.left", "value": 0.5, "value_text": None,
          "limit": 0.943, "margin": 0.47, "passed": True, "confirmed": True,
          "comparison": "<=", "state": "satisfied", "state_reason": None}
    unloading = {"name": "wheel_unloading.ws1.left", "value": 1.0, "value_text": None,
                 "limit": 0.6, "margin": -0.667, "passed": False, "confirmed": False,
                 "comparison": "<=", "state": "violated", "state_reason": "lifted"}
    event = {"kind": "wheel_lift", "x_m": 26.6, "wheelset": "ws1", "wheel": "left"}
    return {"case": {"speed_m_s": 40.0}, "wheelsets": [],
            "criteria": [_lifted(yq), unloading],
            "criteria_all": [_lifted(yq), unloading], "warnings": [], "events": [event],
            "model_valid": False, "verdict_creep_check": [],
            "verdict": {"status": "violated", "reasons": ["lifted"], "model_valid": False,
                        "first_event": event}}


def test_results_csv_writes_a_lifted_wheels_yq_as_inf():
    summary = lifted_summary()
    for s in (summary, compact_summary(summary)):   # the batch keeps the compact one
        row = summary_row(s)
        assert row["derailment_yq_2m.state"] == "violated"
        assert row["derailment_yq_2m.value"] == math.inf
        assert _cell(row["derailment_yq_2m.value"]) == "inf"
        assert row["wheel_unloading.value"] == 1.0
    assert evaluation_state(compact_summary(summary), "derailment_yq_2m")["value"] == math.inf
    # a value not evaluated stays empty
    summary["criteria"][0].update(value_text="not evaluated")
    assert summary_row(summary)["derailment_yq_2m.value"] is None


def test_the_uncertainty_report_prints_an_infinite_quantile_as_infinite():
    assert report_uncertainty._sig(Lang("en"), math.inf) == "+∞"
    assert report_uncertainty._sig(Lang("en"), None) == "–"


def _lifted_at_6mm(monkeypatch):
    """simulate_batch whose 6 mm runs come back as summary.json has a lifted wheel."""
    from railforce import simulation

    real = simulation.simulate_batch

    def lifting(cases, progress=None):
        results = real(cases, progress=progress)
        for c, r in zip(cases, results, strict=True):
            if c.track.irregularities[0].amplitude == pytest.approx(0.006):
                s = r.summary
                for key in ("criteria", "criteria_all"):
                    s[key] = [_lifted(c) if c["name"].startswith("derailment_yq_2m.") else c
                              for c in copy.deepcopy(s[key])]
                s["verdict"] = {**s["verdict"], "status": "violated"}
        return results

    monkeypatch.setattr(simulation, "simulate_batch", lifting)


def test_uncertainty_quantiles_keep_a_lifted_wheel_infinite(tmp_path, monkeypatch):
    case = tmp_path / "case.yaml"
    case.write_text(yaml.safe_dump(tiny_case(uncertainty={"preset_ranges": False,
                                                          "parameters": {"amplitude": {
                                                              "discrete": ["4 mm", "6 mm"],
                                                              "reason": "test"}}})))
    _lifted_at_6mm(monkeypatch)
    out = tmp_path / "out"
    run = run_uncertainty(case, out, samples=2, method="lhs", seed=5, sensitivity="none")
    entry = run.criteria["derailment_yq_2m"]
    assert entry["probability"]["violated"] == 1
    value, margin = entry["value"], entry["margin"]
    assert (value["n"], value["missing"]) == (2, 0)     # the lifted run is not missing
    assert value["max"] == math.inf and value["q95"] == math.inf
    assert margin["min"] == -math.inf and (margin["n"], margin["missing"]) == (2, 0)
    with open(out / "samples.csv") as fh:
        lifted = [r for r in csv.DictReader(fh) if r["amplitude"] == "6 mm"]
    assert lifted and lifted[0]["derailment_yq_2m.value"] == "inf"


def test_the_uncertainty_figure_says_how_many_runs_lifted():
    import base64

    rows = [{"role": "A", "derailment_yq_2m.value": v} for v in ("0.5", "0.6", "inf", "inf")]
    rows += [{"role": "A", "wheel_unloading.value": "inf"}]   # every run lifted: still drawn
    manifest = {"criteria": {"derailment_yq_2m": {"limit": 0.943},
                             "wheel_unloading": {"limit": 0.6}}}
    for lang in ("en", "uk"):
        L = Lang(lang)
        uri = report_uncertainty._fig_distributions(
            manifest, rows, ["derailment_yq_2m", "wheel_unloading"], L)
        svg = base64.b64decode(uri.split(",", 1)[1]).decode("utf-8")
        assert L.t("u_inf_runs", n=2) in svg and L.t("u_inf_runs", n=1) in svg
