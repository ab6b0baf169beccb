"""A sweep value that makes a section the base case does not have (a sweep over
``contact.profiles.back_to_back`` on a base on the default profiles, without
``contact.profiles``) leaves that section incomplete; the problem is the sweep value's: on
1ce1c6b it was reported as ``base.yaml:1: contact.profiles.wheel: required field is
missing``, against a base case file that is valid and has no such field (docs/batch.md: a
value the case model refuses is reported at its line in the sweep file)."""

from __future__ import annotations

import pytest
import yaml
from test_batch import short_case

from railforce.case.sweep import load_sweep
from railforce.errors import CaseError


def test_a_section_the_sweep_makes_is_the_sweeps_problem(tmp_path):
    (tmp_path / "base.yaml").write_text(yaml.safe_dump(short_case()))
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text("title: b2b\nbase: base.yaml\ngrid:\n"
                     "  contact.profiles.back_to_back: [\"1440 mm\"]\n")
    with pytest.raises(CaseError) as info:
        load_sweep(sweep)
    problems = info.value.problems
    assert problems and all(p.file == str(sweep) and p.line == 4 for p in problems), problems
    assert {p.path for p in problems} == {"grid.contact.profiles.back_to_back.0"}
    text = " ".join(p.message for p in problems)
    for field in ("contact.profiles.wheel", "contact.profiles.rail",
                  "contact.profiles.inclination"):
        assert field in text
    assert "the base case has no 'contact'" in text


def test_a_problem_the_base_case_does_not_have_is_the_sweep_points(tmp_path):
    # the base case is valid; the sweep's shorter distance leaves its defect unseen by the
    # last wheelset, a problem of the defect's position: on 1ce1c6b reported as
    # 'base.yaml:<line>: track.irregularities.0.position: ...', as if the base were wrong
    base = short_case(distance="60 m")
    base["track"]["irregularities"] = [{"type": "defect", "shape": "cosine",
                                        "plane": "lateral", "rail": "both",
                                        "amplitude": "6 mm", "length": "8 m",
                                        "position": "20 m"}]
    (tmp_path / "base.yaml").write_text(yaml.safe_dump(base))
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text("title: short\nbase: base.yaml\npoints:\n"
                     "  - {distance: \"60 m\"}\n  - {distance: \"30 m\"}\n")
    with pytest.raises(CaseError) as info:
        load_sweep(sweep)
    [problem] = info.value.problems
    assert (problem.file, problem.line, problem.path) == (str(sweep), 5, "points.1.distance")
    assert problem.message.startswith("track.irregularities.0.position: the defect ends")
    assert "distance=30 m" in problem.message
