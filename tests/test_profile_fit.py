"""A wheelset that does not fit between its rails (a back-to-back distance too wide for the
gauge: a flange touches its rail with the wheelset centred) is a case error naming
contact.profiles, exit 1, no folder; on 1ce1c6b ``railforce simulate`` ended in a traceback
(ValueError: the flange touches its rail at the table's first row) after validate said OK.
"""

from __future__ import annotations

import yaml
from test_batch import short_case
from typer.testing import CliRunner

from railforce.cli import app

runner = CliRunner()


def test_a_wheelset_too_wide_for_its_gauge_is_a_case_error(tmp_path):
    case = short_case(contact={"profiles": {"wheel": "S1002", "rail": "R65",
                                            "inclination": "1:20",
                                            "back_to_back": "1500 mm"}},
                      solver={"max_step": "2 ms", "output_step": "5 ms"})
    path = tmp_path / "wide.yaml"
    path.write_text(yaml.safe_dump(case))
    out = tmp_path / "out"
    res = runner.invoke(app, ["simulate", str(path), "--out", str(out)])
    assert res.exit_code == 1, res.output
    assert res.exception is None or isinstance(res.exception, SystemExit)  # no traceback
    text = " ".join(res.output.split())
    assert "wide.yaml: contact.profiles:" in text
    assert "back-to-back distance 1500 mm" in text and "gauge 1520 mm" in text
    assert not out.exists()


def test_validate_refuses_a_wheelset_too_wide_for_its_gauge(tmp_path):
    """``railforce validate`` builds the profile tables' geometry (cached), so a pair that does
    not fit fails there, with the same message, before any simulation (on 5c0b41a it said OK)."""
    case = short_case(contact={"profiles": {"wheel": "S1002", "rail": "R65",
                                            "inclination": "1:20",
                                            "back_to_back": "1500 mm"}})
    path = tmp_path / "wide.yaml"
    path.write_text(yaml.safe_dump(case))
    res = runner.invoke(app, ["validate", str(path)])
    assert res.exit_code == 1, res.output
    text = " ".join(res.output.split())
    assert "FAIL" in text and "wide.yaml: contact.profiles:" in text
    assert "give no contact table" in text


def test_contact_inputs_the_run_does_not_use_as_written_are_named():
    """Profiles given to a case on the conicity model change no result; a profile gauge far
    from the track's is probably a typo: both are warnings in the result (on 292115b: none)."""
    from railforce.case import resolve_case
    from railforce.evaluation import contact_input_warnings

    profiles = {"wheel": "GOST-10791-new", "rail": "R65", "inclination": "1:20"}
    con = resolve_case(short_case(contact={"model": "conicity", "creep_law": "paper",
                                           "profiles": profiles}))
    assert any("change no result" in w for w in contact_input_warnings(con))
    far = resolve_case(short_case(contact={"profiles": {**profiles, "gauge": "1605 mm"}}))
    text = " ".join(contact_input_warnings(far))
    assert "1605 mm is 85 mm from track.gauge 1520 mm" in text
    near = resolve_case(short_case(contact={"profiles": {**profiles, "gauge": "1530 mm"}}))
    assert contact_input_warnings(near) == []
