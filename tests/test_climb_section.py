"""The wheel on its rail in the track's cross-section on contact.model: climb
(railforce.climb.section; docs/climb.md 7.5): each wheel placed relative to its rail from the
histories, the loaded contact points, the wheel that climbed highest, the key instants, the
animation beside the result files and the report's cross-sections.

Fast: the states are built synthetically (no simulation); one end-to-end run (simulate, the
GIF in the manifest, the report's section read from the files) is marked slow.
"""

from __future__ import annotations

import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import yaml

from railforce.case import resolve_case

SAMPLES = Path(__file__).resolve().parents[1] / "samples"
WS = ("ws1", "ws2", "ws3", "ws4")


def _raw(model="climb"):
    raw = yaml.safe_load((SAMPLES / "dpkr2-profiles.yaml").read_text())
    raw["contact"]["model"] = model
    raw["distance"] = "40 m"
    raw["track"]["irregularities"] = []
    return raw


@pytest.fixture(scope="module")
def case():
    return resolve_case(_raw(), base_dir=SAMPLES)


@pytest.fixture(scope="module")
def static(case):
    from railforce.climb.section import static_state

    return static_state(case)


def _coords(n, **moves):
    """Coordinates "ws.y/z/phi" (n,) at zero (the static state), ``moves`` as
    ``ws1_y=array``."""
    out = {f"{ws}.{c}": np.zeros(n) for ws in WS for c in ("y", "z", "phi")}
    for key, value in moves.items():
        ws, c = key.split("_")
        out[f"{ws}.{c}"] = np.broadcast_to(np.asarray(value, float), (n,)).copy()
    return out


def _states(case, static, n=1, rails=None, shift=None, **moves):
    from railforce.climb.section import vehicle_states

    zeros = np.zeros((n, len(WS), 2))
    lat, vert = (zeros, zeros) if rails is None else rails
    return vehicle_states(case, _coords(n, **moves), lat, vert, shift, static=static)


def _angles(states, row, i, j):
    from railforce.climb.section import contact_points

    return np.degrees(contact_points(states, row, i, j, angles=True)[1])


def test_at_the_static_state_each_wheel_rests_on_its_tread(case, static):
    """Coordinates zero are the static state: every wheel touches its rail in one region,
    on its tread (GOST 10791 new on R65 1:20: about 2.9 deg); the static roll is zero for
    the symmetric wheelset and the centre height the rolling radius's order."""
    s = _states(case, static)
    for i in range(len(WS)):
        for j in range(2):
            ang = _angles(s, 0, i, j)
            assert len(ang) == 1 and 1.0 < ang[0] < 5.0
    assert np.all(np.abs(s.phi0) < 1e-9) and np.all((0.4 < s.z0) & (s.z0 < 0.55))


def test_a_flange_touches_past_the_clearance_and_the_rail_shift_opens_it(case, static):
    """The wheelset moved 9 mm to the right (the flange first touches at 8.19 mm,
    docs/climb.md 7.3) puts a region of the right wheel above 45 deg; the right rail head
    deflected 1.5 mm toward its field side (-y) moves the wheel 1.5 mm back relative to its
    rail (as the contact sees it, railforce.climb.vehicle.wheelset_climb) and the flange
    is off again; the left wheel is not moved by the right rail's deflection."""
    s = _states(case, static, ws2_y=-0.009)
    assert max(_angles(s, 0, 1, 1)) > 45.0
    shift = np.zeros((1, 4, 2))
    shift[0, 1, 1] = 0.0015
    s = _states(case, static, shift=shift, ws2_y=-0.009)
    assert s.y[0, 1, 1] == pytest.approx(-0.0075) and s.y[0, 1, 0] == pytest.approx(-0.009)
    assert max(_angles(s, 0, 1, 1)) < 45.0


def test_the_rails_irregularities_are_taken_off(case, static):
    """A wheelset 4 mm to the left and 1 mm up over rails that are 4 mm to the left and
    1 mm up is where it is at rest relative to them: the same contact points."""
    from railforce.climb.section import contact_points

    lat = np.full((1, 4, 2), 0.004)
    vert = np.full((1, 4, 2), 0.001)
    moved = _states(case, static, rails=(lat, vert), ws3_y=0.004, ws3_z=0.001)
    rest = _states(case, static)
    for j in range(2):
        assert moved.y[0, 2, j] == pytest.approx(0.0, abs=1e-15)
        assert moved.z[0, 2, j] == pytest.approx(rest.z[0, 2, j], abs=1e-15)
        np.testing.assert_allclose(contact_points(moved, 0, 2, j),
                                   contact_points(rest, 0, 2, j), atol=1e-12)


def test_the_climbing_wheel_is_the_derailed_one_else_the_highest():
    from railforce.climb.section import climbing_wheel

    lift = np.zeros((5, 4, 2))
    lift[3, 2, 0] = 0.012
    lift[4, 0, 1] = 0.008
    assert climbing_wheel(lift, [], WS) == (2, 0)
    events = [{"kind": "wheel_lift", "wheelset": "ws3", "wheel": "left"},
              {"kind": "derailed", "wheelset": "ws1", "wheel": "right"}]
    assert climbing_wheel(lift, events, WS) == (0, 1)
    lift[:, 1, 1] = np.nan  # a wheel off its rail has NaN rows: never the argmax
    assert climbing_wheel(lift, [], WS) == (2, 0)


def test_key_instants():
    """The flange first at 45 deg, the largest angle, the largest lift, the derailment (or
    the end); a row that is several of these is drawn once with all its names (a run that
    derails at its largest angle keeps 'derailed'); a wheel never on its flange has no
    'flange' instant."""
    from railforce.climb.section import key_instants

    deg = np.array([2, 3, 30, 46, 60, 70, 72, 71, np.nan, 65.0])
    lift = np.array([0, 0, 0, 0.5, 1, 3, 6, 9, 7, 8]) * 1e-3
    rows = key_instants(np.radians(deg), lift, True)
    assert rows == [(("flange",), 3), (("angle",), 6), (("lift",), 7), (("derailed",), 9)]
    rows = key_instants(np.radians(deg), lift, False)
    assert rows[-1] == (("end",), 9)
    low = key_instants(np.radians(np.linspace(2.0, 3.0, 10)), np.linspace(0, 1e-3, 10), True)
    assert low == [(("angle", "lift", "derailed"), 9)]
    # a wheel that drops off its rail: the deepest drop, not the largest (zero) rise
    drop = np.array([0, 0, -0.5, -2, -5, -9, -14, -18, -12, -16.0]) * 1e-3
    rows = key_instants(np.radians(np.full(10, 7.0)), drop, True)
    assert rows == [(("angle",), 0), (("lift",), 7), (("derailed",), 9)]


def _climb_histories(n=6):
    """A synthetic climb of ws2's right wheel over 6 rows: its contact angle up to 72 deg
    (row 3), its lift up to 9 mm (row 4), a little lift on every other wheel."""
    shape = (n, 4, 2)
    h = {"lift": np.full(shape, 1e-4), "contact_angle": np.full(shape, math.radians(3.0)),
         "lateral_force": np.full(shape, 5e3), "wheel_load": np.full(shape, 6e4),
         "y_q": np.full(shape, 0.1), "rail_lateral": np.zeros(shape),
         "rail_vertical": np.zeros(shape)}
    h["lift"][:, 1, 1] = np.array([0.0, 1.0, 3.0, 6.0, 9.0, 8.0]) * 1e-3
    h["contact_angle"][:, 1, 1] = np.radians([3.0, 30.0, 50.0, 72.0, 68.0, 66.0])
    return h


def test_the_animation_of_a_run(case, tmp_path):
    """write_result_animation writes the GIF of the wheel that climbed highest, one frame
    per row animation_rows picks; a result it cannot draw is a warning and no GIF, not a
    lost folder."""
    from PIL import Image

    from railforce.climb.section import animation_rows, write_result_animation

    n = 6
    coords = _coords(n, ws2_y=np.linspace(0.0, -0.009, n))
    names = list(coords)
    res = SimpleNamespace(case=case, t=np.linspace(0.0, 0.05, n), x=np.linspace(0, 1.5, n),
                          histories=_climb_histories(n), wheelsets=list(WS),
                          coordinate_names=names,
                          coordinates=np.column_stack([coords[k] for k in names]),
                          events=[], wheelset_lag=np.array([0.0, 2.4, 17.2, 19.6]))
    assert write_result_animation(res, tmp_path, frames=3) == "climb-ws2-right.gif"
    rows = animation_rows(res.t, res.histories["contact_angle"][:, 1, 1], 3)
    # 3 times from 0.1 of the rest before 45 deg is reached (row 2, 0.02 s): 0.017, 0.0335,
    # 0.05 s, each the first row at or after it
    assert list(rows) == [2, 4, 5]
    with Image.open(tmp_path / "climb-ws2-right.gif") as im:
        assert im.n_frames == len(rows)
    broken = SimpleNamespace(**{**vars(res), "coordinate_names": names[3:],
                                "coordinates": res.coordinates[:, 3:]})
    other = tmp_path / "other"
    other.mkdir()
    with pytest.warns(UserWarning, match="climb animation was not written"):
        assert write_result_animation(broken, other, frames=3) is None
    assert not list(other.iterdir())


def _stored(case, n=6):
    coords = _coords(n, ws2_y=np.linspace(0.0, -0.009, n))
    return SimpleNamespace(t=np.linspace(0.0, 0.04, n), histories=_climb_histories(n),
                           wheelsets=list(WS), coordinate_names=list(coords),
                           coordinates=coords, positions=np.zeros((n, 4)))


@pytest.mark.parametrize("lang", ["en", pytest.param("uk", marks=pytest.mark.slow)])
def test_the_report_draws_the_climbing_wheels_wheelset_at_its_key_instants(case, lang):
    from railforce.climb.section import key_instants
    from railforce.report.i18n import Lang
    from railforce.report.simulate import climb_section

    stored = _stored(case)
    summary = {"events": [{"kind": "derailed", "wheelset": "ws2", "wheel": "right"}]}
    sec = climb_section(case, summary, stored, Lang(lang))
    rows = key_instants(stored.histories["contact_angle"][:, 1, 1],
                        stored.histories["lift"][:, 1, 1], True)
    assert len(sec["figures"]) == len(rows) == 4
    assert all(f["uri"].startswith("data:image/svg+xml;base64,") for f in sec["figures"])
    assert "ws2" in sec["text"] and ".gif" not in sec["text"]  # no folder holds one
    word = {"en": "derailed", "uk": "зійшло з рейки"}[lang]
    assert word in sec["text"]
    last = {"en": "before the derailment", "uk": "перед сходом"}[lang]
    assert last in sec["figures"][-1]["caption"]


def test_no_climb_section_on_the_other_models(case):
    from railforce.report.i18n import Lang
    from railforce.report.simulate import climb_section

    profile = resolve_case(_raw("profile"), base_dir=SAMPLES)
    assert climb_section(profile, {}, _stored(case), Lang("en")) is None
    stored = _stored(case)
    del stored.histories["lift"]  # a folder without the climb histories: nothing drawn
    assert climb_section(case, {}, stored, Lang("en")) is None


@pytest.mark.slow
def test_simulate_writes_the_animation_and_the_report_reads_it(tmp_path):
    """End to end on the paper's car with profiles on contact.model: climb (28 m, a 2 mm
    lateral sinusoid: no flange contact, cheap): simulate writes climb-{ws}-{side}.gif
    beside the result files, in the manifest; the report's data read the climb histories
    and the coordinates from histories.csv, and the state rebuilt from them gives the
    stored lift back (the static state found again from the case is the run's)."""
    import json

    from typer.testing import CliRunner

    from railforce.cli import app
    from railforce.climb.section import run_states
    from railforce.report.data import load_stored, read_folder
    from railforce.report.i18n import Lang
    from railforce.report.simulate import as_run, climb_section

    raw = _raw()
    raw["distance"] = "28 m"
    raw["track"]["irregularities"] = [
        {"type": "sinusoid", "plane": "lateral", "rail": "both", "amplitude": "2 mm",
         "wavelength": "15 m", "phase": "0 deg", "start": "1 m", "fade_in": "5 m"}]
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(raw))
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["simulate", str(path), "--out", str(out)])
    assert res.exit_code == 0, res.output
    [gif] = out.glob("climb-*.gif")
    manifest = json.loads((out / "manifest.json").read_text())
    assert gif.name in json.dumps(manifest)
    run = read_folder(out)
    stored = load_stored(out, run)
    case = as_run(run.case, run.case_dump)
    assert {"lift", "contact_angle"} <= set(stored.histories)
    s = run_states(case, stored.coordinate_names, stored.coordinates, stored.histories)
    for i in range(4):
        for j in range(2):
            side = s.sides[i][j]
            ps, ps0 = side.sign * s.phi[:, i, j], side.sign * s.phi0[i]
            lift = (s.z[:, i, j] + side.datum * np.sin(ps) - side.radius * np.cos(ps)) - (
                s.z0[i] + side.datum * np.sin(ps0) - side.radius * np.cos(ps0))
            np.testing.assert_allclose(lift, stored.histories["lift"][:, i, j], atol=1e-9)
    sec = climb_section(case, run.summary, stored, Lang("en"), out)
    assert sec["figures"] and gif.name in sec["text"]


@pytest.mark.slow
def test_a_derailed_run_animates_and_reports_the_derailed_wheel(lowered_crown, tmp_path):
    """A run stopped by the derailed event (the rails' crown lowered by 28.5 mm, as
    test_vehicle_climb's stop: the new flange's tip passes it at the first flange contact,
    before the results count): the GIF is of the wheel the event names, and the report's
    context builds (the maxima of a run with no sample counted are null) with the section
    naming the derailment at its last instant."""
    from datetime import date

    from railforce.report.i18n import Lang
    from railforce.report.simulate import build_context
    from railforce.simulation import simulate

    raw = _raw()
    raw["track"]["irregularities"] = [
        {"type": "sinusoid", "plane": "lateral", "rail": "both", "amplitude": "6 mm",
         "wavelength": "15 m", "phase": "0 deg", "start": "2 m", "fade_in": "5 m"}]
    result = simulate(resolve_case(raw, base_dir=SAMPLES))
    event = result.events[0]
    assert event["kind"] == "derailed"
    out = result.write(tmp_path / "out")
    gif = out / f"climb-{event['wheelset']}-{event['wheel']}.gif"
    assert gif.is_file()
    ctx = build_context(out, Lang("en"), command="test", report_date=date(2026, 12, 17))
    sec = ctx["results"]["climb_sections"]
    assert "derailed" in sec["text"] and gif.name in sec["text"]
    assert "before the derailment" in sec["figures"][-1]["caption"]


def test_the_view_follows_the_flange_and_the_lift(case, static):
    """The axes show the flange tip wherever the wheel goes (8 mm beyond it), a wheel risen
    by 40 mm (15 mm above) and one dropped 12 mm off its rail (35 mm below, its flange's
    depth); at rest the experiment's view, -50..40 by -35..45 mm, is kept where it suffices."""
    from railforce.climb.section import view_limits

    side = static[2][0][1]  # ws1's right wheel
    rest = view_limits(side, [0.0])
    assert rest[1] == (-35.0, 45.0) and rest[0][1] >= 40.0
    tip = (side.datum + side.ye_fine[0] - side.rail_offset) * 1e3  # its flange tip, centred
    far = view_limits(side, [0.0, 0.020])  # 20 mm to the left: the right flange inward
    assert far[0][0] <= tip - 20.0 - 8.0 + 1e-9
    assert view_limits(side, [0.0], lift=[0.0, 0.040])[1] == (-35.0, 55.0)
    assert view_limits(side, [0.0], lift=[0.0, -0.012])[1] == (-47.0, 45.0)
