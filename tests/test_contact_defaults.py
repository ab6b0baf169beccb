"""The contact model a case gets when it names none (docs/case-format.md 4.4.1; issue 13: "new
cases default to profile contact with Kalker + Polach; the paper's conicity model and creep law
stay selectable, and the paper's samples keep them").

A case without ``contact.model`` runs on profile contact with Kalker's law and Polach's
saturation, on the default profiles of its gauge when it names none (marked as railforce's);
``creep_law: paper`` and ``model: article`` keep the article's conicity model; a gauge without
default profiles is refused, naming the field. Every shipped sample that reproduces the article
names its model and keeps its case hash.
"""

from __future__ import annotations

import copy
import json

import pytest
import yaml
from conftest import SAMPLES, paper_case
from typer.testing import CliRunner

from railforce.case import resolve_case
from railforce.cli import app
from railforce.errors import CaseError

runner = CliRunner()


def _new_case(**contact):
    """The paper's case as a new user would write it: no contact model named."""
    data = paper_case(distance="80 m")
    data["contact"] = dict(contact)
    return data


def test_a_case_naming_no_contact_model_gets_profiles_kalker_and_polach():
    r = resolve_case(_new_case(), base_dir=SAMPLES)
    c = r.contact
    assert (c.model, c.creep_law, c.saturation) == ("profile", "kalker", "polach")
    assert (c.profiles.wheel, c.profiles.rail, c.profiles.inclination) == (
        "GOST-10791-new", "R65", pytest.approx(0.05))
    assert c.profiles.default is True
    dump = r.model_dump(mode="json")["contact"]
    assert dump["model"] == "profile" and dump["profiles"]["default"] is True
    assert set(dump["profiles"]["loaded"]) == {"wheel", "rail"}


def test_a_1435_mm_case_gets_s1002_on_60e1_at_1_in_40():
    data = _new_case()
    data["track"]["gauge"] = "1435 mm"
    p = resolve_case(data, base_dir=SAMPLES).contact.profiles
    assert (p.wheel, p.rail, p.inclination, p.default) == ("S1002", "60E1", 0.025, True)


def test_named_profiles_are_used_and_not_marked_as_default():
    r = resolve_case(_new_case(profiles={"wheel": "GOST-10791-new", "rail": "R65",
                                         "inclination": "1:20"}), base_dir=SAMPLES)
    assert r.contact.model == "profile" and r.contact.profiles.default is False
    assert "default" not in r.model_dump(mode="json")["contact"]["profiles"]


@pytest.mark.parametrize("contact, model, law", [
    ({"creep_law": "paper"}, "conicity", "paper"),        # the article's law: its wheel
    ({"model": "conicity"}, "conicity", "kalker"),       # named: Kalker on the article's wheel
    ({"model": "conicity", "creep_law": "paper"}, "conicity", "paper"),
])
def test_the_articles_law_or_a_named_conicity_model_keeps_the_conicity_model(contact, model,
                                                                             law):
    r = resolve_case(_new_case(**contact), base_dir=SAMPLES)
    assert (r.contact.model, r.contact.creep_law) == (model, law)
    assert r.contact.profiles is None


def test_the_article_mode_keeps_the_conicity_model():
    data = _new_case(creep_law="paper", saturation="none")
    data["model"] = "article"
    assert resolve_case(data, base_dir=SAMPLES).contact.model == "conicity"


def test_a_gauge_without_default_profiles_is_refused_with_the_field(tmp_path):
    data = _new_case()
    data["track"]["gauge"] = "1067 mm"
    with pytest.raises(CaseError) as err:
        resolve_case(data, base_dir=SAMPLES)
    [problem] = err.value.problems
    assert problem.path == "contact.model"
    assert "1067 mm" in problem.message and "contact.profiles" in problem.message \
        and "conicity" in problem.message
    path = tmp_path / "case.yaml"
    data["vehicle"]["preset"] = "dpkr2"
    path.write_text(yaml.safe_dump(data))
    res = runner.invoke(app, ["validate", str(path)])
    assert res.exit_code == 1
    assert "case.yaml" in res.output and "contact.model" in res.output
    assert "Traceback" not in res.output


def test_a_case_file_may_not_claim_default_profiles():
    data = _new_case(profiles={"wheel": "S1002", "rail": "60E1", "inclination": "1:40",
                               "default": True})
    with pytest.raises(CaseError) as err:
        resolve_case(data, base_dir=SAMPLES)
    assert "filled in by railforce" in str(err.value)


def test_a_resolved_default_case_reads_back_the_same():
    from railforce.case.models import ResolvedCase

    r = resolve_case(_new_case(), base_dir=SAMPLES)
    back = ResolvedCase.from_dump(json.loads(json.dumps(r.model_dump(mode="json"))))
    assert back == r and back.contact.profiles.default is True and back.sha256 == r.sha256


def test_every_shipped_sample_that_quotes_numbers_names_its_model():
    """No sample changes its contact model because the default changed: each names it (the
    batch files' bases included), and the paper's case keeps the hash the README quotes."""
    for path in sorted(SAMPLES.rglob("*.yaml")):
        data = yaml.safe_load(path.read_text())
        if not isinstance(data, dict) or "contact" not in data:
            continue
        assert "model" in data["contact"], f"{path.name} names no contact.model"
    r = resolve_case(yaml.safe_load((SAMPLES / "dpkr2-straight.yaml").read_text()),
                     base_dir=SAMPLES)
    assert r.contact.model == "conicity"
    assert r.sha256.startswith("6597ed46")


def test_the_report_says_the_profiles_were_railforces_default():
    from railforce.report.i18n import Lang
    from railforce.report.simulate import profile_contact_section

    r = resolve_case(_new_case(), base_dir=SAMPLES)
    for lang, words in (("en", "railforce's default for a 1520"), ("uk", "типові профілі")):
        notes = " ".join(profile_contact_section(r, Lang(lang))["notes"])
        assert words in notes.replace("\u00a0", " ")
    named = resolve_case(_new_case(profiles={"wheel": "GOST-10791-new", "rail": "R65",
                                             "inclination": "1:20"}), base_dir=SAMPLES)
    notes = " ".join(profile_contact_section(named, Lang("en"))["notes"])
    assert "railforce's default" not in notes


def test_a_new_case_simulates_on_its_default_profiles(tmp_path):
    """End to end, short: the paper's defect as a new user writes it runs on profile contact
    and its summary.json records the profiles as railforce's default."""
    data = copy.deepcopy(_new_case())
    data["solver"]["output_step"] = "5 ms"
    data["solver"]["max_step"] = "2 ms"
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(data))
    res = runner.invoke(app, ["simulate", str(path), "--out", str(tmp_path / "out")])
    assert res.exit_code == 0, res.output
    case = json.loads((tmp_path / "out" / "case.resolved.json").read_text())
    contact = case["contact"]
    assert contact["model"] == "profile" and contact["creep_law"] == "kalker"
    assert contact["profiles"]["default"] is True
    block = json.loads((tmp_path / "out" / "summary.json").read_text())["contact"]
    assert block["contact_model"] == "profile"
    assert block["profiles"]["default_for_gauge"] is True
    assert (block["profiles"]["wheel"], block["profiles"]["rail"]) == ("GOST-10791-new", "R65")


def test_page_one_and_the_console_say_what_contact_the_verdict_rests_on(tmp_path):
    """The verdict's assumptions name the contact model and, with profiles, which ones and
    whether railforce chose them (page one of the report in both languages, and the console)."""
    from railforce.cli import _verdict_lines
    from railforce.report.i18n import Lang
    from railforce.report.simulate import verdict_texts

    a = {"creep_law": "kalker", "saturation": "polach", "contact_model": "profile",
         "profiles": {"wheel": "GOST-10791-new", "wheels": {}, "rail": "R65", "rails": {},
                      "inclination": 0.05, "default_for_gauge": True},
         "parameters_assumed": 1, "parameters_total": 2}
    block = {"status": "satisfied", "assumptions": a}
    en = {f["label"]: f["value"] for f in verdict_texts(block, Lang("en"), n_criteria=1)["facts"]}
    assert en["Wheel-rail contact"].startswith("from the profiles: GOST-10791-new on R65")
    assert "1:20" in en["Wheel-rail contact"] and "railforce's default" in en["Wheel-rail contact"]
    uk = {f["label"]: f["value"] for f in verdict_texts(block, Lang("uk"), n_criteria=1)["facts"]}
    assert "типові профілі railforce" in uk["Контакт колеса з рейкою"]
    text = "\n".join(str(x) for x in _verdict_lines({"verdict": block}))
    assert "GOST-10791-new on R65" in text and "railforce's default" in text
    conicity = {"status": "satisfied", "assumptions": {**a, "contact_model": "conicity",
                                                       "profiles": None}}
    en = {f["label"]: f["value"]
          for f in verdict_texts(conicity, Lang("en"), n_criteria=1)["facts"]}
    assert "conicity model" in en["Wheel-rail contact"]


def test_a_sweep_of_a_wheel_value_profile_contact_does_not_use_is_refused(tmp_path):
    """A sweep over the conicity model's wheel values on a case with profile contact would
    give the same answer in every case: refused, naming the sweep file, its line and the
    parameter (exit 1); the same sweep on the article's conicity model is accepted."""
    base = _new_case()
    (tmp_path / "base.yaml").write_text(yaml.safe_dump(base))
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text("title: flange angle\nbase: base.yaml\npoints:\n"
                     "  - {vehicle.overrides.wheel.flange_angle: \"65 deg\"}\n"
                     "  - {vehicle.overrides.wheel.flange_angle: \"70 deg\"}\n")
    res = runner.invoke(app, ["batch", str(sweep), "--dry-run", "--out", str(tmp_path / "o")])
    assert res.exit_code == 1, res.output
    assert "sweep.yaml:4" in res.output and "not used by the case's profile contact" in \
        res.output and "Traceback" not in res.output
    base["contact"] = {"model": "conicity"}
    (tmp_path / "base.yaml").write_text(yaml.safe_dump(base))
    res = runner.invoke(app, ["batch", str(sweep), "--dry-run", "--out", str(tmp_path / "o")])
    assert res.exit_code == 0, res.output


@pytest.mark.parametrize(("gauge", "wheel"), [("1465 mm", "S1002"), ("1405 mm", "S1002"),
                                              ("1550 mm", "GOST-10791-new"),
                                              ("1490 mm", "GOST-10791-new"),
                                              ("1466 mm", None), ("1551 mm", None)])
def test_the_gauges_tolerance_includes_its_ends(gauge, wheel):
    # docs/case-format.md 4.4.1: 1435 mm +- 30 mm and 1520 mm +- 30 mm; on 1ce1c6b 1465 and
    # 1550 mm were refused (1.465 - 1.435 > 0.030 in floating point)
    data = _new_case()
    data["track"]["gauge"] = gauge
    if wheel is None:
        with pytest.raises(CaseError, match="no default wheel and rail profiles"):
            resolve_case(data, base_dir=SAMPLES)
        return
    case = resolve_case(data, base_dir=SAMPLES)
    assert case.contact.profiles.wheel == wheel and case.contact.profiles.default
