"""The report's cross-section at the key instant (issue 15, item 2: "the wheel-rail
cross-section (both profiles, the contact points, the lift) drawn at key instants in the
report"), for a case on profile contact: the instant of the largest raw Y/Q of the wheel that
governs (Y/Q)2m, both wheels of its wheelset drawn from the stored histories, in both languages;
none on the conicity model."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from conftest import SAMPLES
from typer.testing import CliRunner

from railforce.cli import app
from railforce.report.i18n import Lang
from railforce.report.simulate import as_run, key_instant_section, load_stored, read_folder

runner = CliRunner()


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("key-instant")
    data = yaml.safe_load((SAMPLES / "dpkr2-profiles.yaml").read_text())
    data["distance"] = "90 m"
    data["solver"]["output_step"] = "5 ms"
    case = tmp / "case.yaml"  # shipped profiles and preset: the case runs from any folder
    case.write_text(yaml.safe_dump(data))
    res = runner.invoke(app, ["simulate", str(case), "--out", str(tmp / "out")])
    assert res.exit_code == 0, res.output
    return tmp / "out"


@pytest.mark.parametrize("lang", ["en", "uk"])
def test_the_key_instant_is_the_governing_wheels_largest_y_q(folder, lang):
    run = read_folder(folder)
    result = load_stored(run.path, run)
    case = as_run(run.case, run.case_dump)
    L = Lang(lang)
    section = key_instant_section(case, run.summary, result, L)
    gov = next(c["name"] for c in run.summary["criteria"]
               if c["name"].startswith("derailment_yq_2m."))
    ws, side = gov.split(".")[1:]
    i, j = result.wheelsets.index(ws), ("left", "right").index(side)
    ev = run.summary["evaluation"]
    window = (result.t >= ev["from_t_s"] - 1e-12) & (result.t <= ev["to_t_s"] + 1e-12)
    k = int(np.flatnonzero(window)[np.argmax(np.abs(result.histories["y_q"][window, i, j]))])
    assert L.qty(float(result.x[k]), "m", 2) in section["text"]
    assert ws in section["text"] and L.t(side) in section["text"]
    assert section["figure"]["uri"].startswith("data:image/")
    assert ws in section["figure"]["caption"]


def test_no_key_instant_on_the_conicity_model(tmp_path):
    from railforce.case import load_case

    case = load_case(SAMPLES / "dpkr2-straight.yaml")
    assert key_instant_section(case, {"criteria": []}, None, Lang("en")) is None


@pytest.mark.parametrize("lang", ["en", "uk"])
def test_the_model_section_describes_the_profiles_flange(folder, lang):
    # on 1ce1c6b the model section of a profile-contact case gave the flange the vehicle
    # file's angle and said "Flange friction is not modelled" (and listed flange friction
    # among what is not covered), and showed the ellipse of contact.hertz as if the model's
    from railforce.case import load_case
    from railforce.report.simulate import model_texts

    run = read_folder(folder)
    case = as_run(run.case, run.case_dump)
    L = Lang(lang)
    texts = model_texts(case, run.summary, L)
    angle = run.summary["settings"]["flange_angle_deg"]
    assert L.qty(angle, "deg", 1) in texts["flange"]
    assert L.num(case.contact.friction_flange, 2) in texts["flange"]
    assert texts["flange"] != L.t("m_flange", k="", c="", g1="")
    items = L.t("m_not").split("; ")
    assert items[5] not in texts["not_covered"]         # flange friction: modelled here
    assert items[3] not in texts["not_covered"]         # spin: modelled at the flange
    assert L.t("m_not_spin_tread") in texts["not_covered"]
    assert texts["scope"] == L.t("m_scope")             # straight track
    conicity = load_case(SAMPLES / "dpkr2-straight.yaml")
    assert model_texts(conicity, {}, L)["not_covered"] == L.t("m_not")
    assert "Flange friction is not modelled" in model_texts(conicity, {}, Lang("en"))["flange"]
