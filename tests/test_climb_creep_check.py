"""The creep check of a run on contact.model: climb (railforce.evaluation): each contact
region's creep force against mu N of that region, not the tread's vertical load.

On the climb contact every region's creep force is FASTSIM's (or Polach's method's) on its
own Hertz ellipse, bounded by mu N. The per-wheel histories hold the tread regions' creep
forces and their vertical force: against mu times that vertical force a saturated tread
reads above friction (the lateral creep force in the inclined contact plane has a vertical
part), which made summaries of the climb samples warn of creep forces up to 1.05 x mu Q
"although the law is saturated" (docs/climb.md 7.7)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

SAMPLES = Path(__file__).resolve().parents[1] / "samples"


def _case(**contact):
    from railforce.case import resolve_case

    raw = yaml.safe_load((SAMPLES / "dpkr2-profiles.yaml").read_text())
    raw["contact"]["model"] = "climb"
    raw["contact"].update(contact)
    raw["distance"] = "30 m"
    raw["track"]["irregularities"] = []
    return resolve_case(raw, base_dir=SAMPLES)


def _run(case):
    """Three output rows of the paper's car on the climb contact, straight ideal track: at rest
    in the static state, then ws1 moving sideways at +0.5 and -0.5 m/s (a lateral creepage of
    1.7 % at 30 m/s: its treads' creep forces saturated)."""
    from railforce.results import Result
    from railforce.simulation import build_model

    model = build_model([case])
    veh = model.vehicle
    nf = model.nf
    X = np.zeros((3, 1, 2 * nf))
    X[1, 0, nf + veh.free_labels.index("ws1.y")] = 0.5
    X[2, 0, nf + veh.free_labels.index("ws1.y")] = -0.5
    t = np.array([0.0, 0.002, 0.004])
    hist = {k: v[:, 0] for k, v in model.evaluate_many(t, X).items()}
    return Result.from_histories(case, veh, t, X[:, 0], hist, {"output_step_s": 0.002}, 0.0), veh


@pytest.fixture(scope="module")
def saturated():
    return _run(_case())


def test_the_tread_regions_vertical_load_is_not_their_normal_force(saturated):
    """What the check took before: against mu times the tread's vertical load the saturated
    tread of ws1 reads 1.5 % above friction on one wheel per direction."""
    run, _ = saturated
    h = run.histories
    mu = run.case.contact.friction_tread
    proxy = (np.hypot(h["creep_longitudinal"], h["creep_lateral"])[:, 0]
             / (mu * h["tread_load"][:, 0]))
    assert proxy[1:].max() > 1.01


def _midpoint_pressure(n):
    """FASTSIM's saturated force over mu N on an n x n grid: the midpoint sum of the Hertzian
    pressure 2 N / (pi a b) (1 - x^2/a^2 - y^2/b^2) over the ellipse (n strips, n elements
    each; a = b = 1, N = 1)."""
    total = 0.0
    for j in range(n):
        y = -1.0 + 2.0 * (j + 0.5) / n
        half = math.sqrt(1.0 - y * y)
        for k in range(n):
            x = half - 2.0 * half / n * (k + 0.5)
            total += 2.0 / math.pi * (1.0 - x * x - y * y) * (2.0 * half / n) * (2.0 / n)
    return total


def test_climb_creep_check_takes_each_regions_normal_force(saturated):
    """Against each region's own mu N, the saturated treads are at friction: 0.99 up to the
    bound of FASTSIM on the contact's 16 x 16 grid (its midpoint sum of the pressure, 1.0024
    N), never above; the run carries no warning of creep forces above friction."""
    from railforce.evaluation import (
        CREEP_FRICTION_TOLERANCE,
        _climb_creep_ratio,
        climb_creep_limit,
    )

    run, veh = saturated
    limit = _midpoint_pressure(16)
    assert limit == pytest.approx(1.0024, abs=1e-4)
    assert climb_creep_limit(run.case) == pytest.approx(limit, rel=1e-12)
    wheels = run.evaluation.maxima[0].wheels
    for side in ("left", "right"):
        assert 0.99 < wheels[side].creep_to_friction_max <= limit + CREEP_FRICTION_TOLERANCE
    assert wheels["left"].creep_to_friction_max == pytest.approx(
        wheels["right"].creep_to_friction_max, rel=1e-6)   # the two directions, mirrored
    assert not any("mu Q" in w or "mu N" in w for w in run.evaluation.warnings)
    ratio = _climb_creep_ratio(run, veh, run.window)
    assert ratio[0, 0, 0] == pytest.approx(ratio[0, 0, 1])  # at rest: the tread's spin only
    assert ratio[0, 0, 0] < 0.5
    assert np.all(ratio[:, 1:] < 0.5)  # the other wheelsets roll with the tread's spin only


def test_climb_runs_verdicts_are_not_flagged_as_on_the_linear_law():
    """contact.saturation: none is the tables' and the conicity model's linear law; the climb
    contact does not read it (its creep is FASTSIM's on each region), so no verdict of a climb
    run is said to rest on creep forces above friction under a linear law."""
    run, _ = _run(_case(saturation="none"))
    assert run.evaluation.creep_check == ()
    assert not any("linear creep law" in w or "linear law" in w
                   for w in run.evaluation.warnings)


def test_the_report_does_not_warn_of_the_saturated_treads(saturated):
    """The report rebuilds its warnings from summary.json: a climb run's saturated treads (at
    FASTSIM's own bound, above 1 by its grid's 0.24 %) are not said to exceed friction, in
    either language; a value above that bound is."""
    import copy

    from railforce.report.i18n import Lang
    from railforce.report.simulate import _warnings

    run, _ = saturated
    summary = run.summary
    over = copy.deepcopy(summary)
    over["wheelsets"][0]["wheels"]["left"]["creep_to_friction_max"] = 1.01
    for code in ("en", "uk"):
        lang = Lang(code)
        base = _warnings(summary, lang, run.case.contact)
        assert len(_warnings(over, lang, run.case.contact)) == len(base) + 1
        assert not any(lang.num(1.0, 2) in w for w in base)
