"""Where the small-displacement model stops being valid: events in a simulated result.

The model linearises small motions about the static state and keeps every wheel on its rail
(the flange contact is an elastic spring, the wheelset's vertical motion follows the rails).
It cannot represent a wheel that lifts off or climbs over the rail. It can say *that* and
*where* the forces it computed reach such a state; beyond the first event its numbers are
not a description of what happened and must not be read as one.

Events (each with track position, time, wheelset, wheel and a sentence):

- ``wheel_lift``: the tread load of a wheel reaches zero (Q <= 0);
- ``wheel_climb``: with the flange in contact, the wheel's Y/Q stays above Nadal's limit over
  at least ``climb_length`` of track (2 m, the EN 14363 window): friction no longer holds the
  flange down and climbing is predicted;
- ``flange_overrun``: the wheel has moved outward past its clearance by more than the flange
  height: in reality it would be over the rail head;
- ``rail_deflection``: the flange has pushed its rail's head aside by more than
  :data:`RAIL_DEFLECTION_LIMIT` (16 mm). The elastic flange contact makes the flange's
  penetration ``w - clearance`` the rail head's lateral deflection (``H = k_r pen + c_r ramp
  w'``, docs/model.md); the gauge is widened by as much, and the opposite wheel is moved by
  the clearance plus that deflection inward on its rail. The contact geometry railforce
  computes covers outward displacements of -16 mm to +16 mm (the profile tables' range,
  ``railforce.contact.tables.W_RANGE``): past 16 mm of deflection both wheels of the wheelset
  are outside it (the flanging one at ``w_fc + pen`` > 16 mm, the other below -16 mm even at
  zero clearance), whatever the contact model, and a rail rolled or pushed that far is not the
  linear spring the model has. A soft rail (``track.rail_lateral_stiffness`` of kN/m) reaches
  it at small forces. Wheel drop needs far more (the wheel's tread beyond the taping line, about
  60 mm to its outer face, plus the rail head's half width), so the event makes the verdict
  undetermined, not violated (docs/criteria.md §5).
- ``derailed`` (``contact.model: climb`` only, docs/climb.md): the simulation followed the
  wheel up its flange and stopped when the flange tip passed the rail's crown (``mode``
  flange climb), or when the wheel fell off its rail (wheel drop).
"""

from __future__ import annotations

import numpy as np

from railforce.contact.tables import contact_model

SIDES = ("left", "right")

#: the largest lateral deflection of a rail head under the flange the model describes [m]:
#: the lateral range of its contact geometry (railforce.contact.tables.W_RANGE, 16 mm)
RAIL_DEFLECTION_LIMIT = 0.016


def _runs(mask: np.ndarray):
    """(start, stop) index pairs of the True runs of a 1-D mask (stop exclusive)."""
    m = np.concatenate([[False], mask, [False]]).astype(int)
    d = np.diff(m)
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1), strict=True))


def detect_events(result, nadal_limit: float, climb_length: float = 2.0) -> list[dict]:
    """The first event of each kind per wheel, in order of track position."""
    from railforce.contact.tables import flange_reach

    h = result.histories
    nws = len(result.wheelsets)
    reach = flange_reach(result.case)
    if reach is None:  # the conicity model: the case's clearance and flange height
        track = result.case.track
        clearance = np.broadcast_to([track.flange_clearance.left,
                                     track.flange_clearance.right], (nws, 2))
        flange_height = np.full((nws, 2), float(result.case.vehicle.wheel.flange_height.value))
    else:  # profile contact: where each wheel's flange touches, its profile's flange height
        clearance, flange_height = reach
    # contact.model: climb follows the wheel up its flange and off its rail: its range ends
    # where a flange tip passes the crown (the derailed event below), so a wheel lift is a
    # wheel that no contact point carries (Q <= 0, not its tread alone), and the climb and
    # overrun predictions of the small-displacement model are not events there, nor its
    # rail_deflection range (the climb contact has its rail heads and any displacement)
    climb = contact_model(result.case) == "climb"
    events = []
    for i, ws in enumerate(result.wheelsets):
        x_ws = result.x - result.wheelset_lag[i]
        for j, side in enumerate(SIDES):
            def add(kind, k, text, _i=i, _j=j, _side=side, _ws=ws, _x=x_ws, **extra):
                events.append({"kind": kind, "x_m": float(_x[k]), "t_s": float(result.t[k]),
                               "wheelset": _ws, "wheel": _side,
                               "message": f"{text} at x = {_x[k]:.2f} m (t = {result.t[k]:.3f} s),"
                                          f" wheelset {_ws}, {_side} wheel", **extra})

            if climb:
                lift = np.flatnonzero(h["wheel_load"][:, i, j] <= 0.0)
                if lift.size:
                    add("wheel_lift", lift[0], "wheel lift (no contact point carries load, "
                        "Q <= 0)")
                continue
            lift = np.flatnonzero(h["tread_load"][:, i, j] <= 0.0)
            if lift.size:
                add("wheel_lift", lift[0], "wheel lift (tread load Q <= 0) predicted")
            over = np.flatnonzero(h["outward"][:, i, j] - clearance[i, j]
                                  > flange_height[i, j])
            if over.size:
                add("flange_overrun", over[0],
                    "the wheel moved past its flange height beyond the clearance")
            pen = h["outward"][:, i, j] - clearance[i, j]  # the rail head's deflection
            pushed = np.flatnonzero(pen > RAIL_DEFLECTION_LIMIT)
            if pushed.size:
                k_r = float(result.case.track.rail_lateral_stiffness)
                add("rail_deflection", pushed[0],
                    f"the flange pushed the {side} rail's head up to {pen.max() * 1e3:.1f} mm "
                    f"aside (its lateral deflection under track.rail_lateral_stiffness "
                    f"{k_r * 1e-3:.6g} kN/m), more than the {RAIL_DEFLECTION_LIMIT * 1e3:.0f} mm "
                    "the model covers (the gauge widened by as much, the other wheel moved as "
                    "far on its rail, outside the contact geometry railforce computes)",
                    deflection_max_m=float(pen.max()), limit_m=RAIL_DEFLECTION_LIMIT)
            above = (h["flange_contact"][:, i, j] > 0.5) & (h["y_q"][:, i, j] > nadal_limit)
            for a, b in _runs(above):
                if x_ws[b - 1] - x_ws[a] >= climb_length:
                    add("wheel_climb", a,
                        f"wheel climb predicted (Y/Q above Nadal's limit {nadal_limit:.3f} with "
                        f"the flange in contact over {x_ws[b - 1] - x_ws[a]:.2f} m)",
                        to_x_m=float(x_ws[b - 1]), to_t_s=float(result.t[b - 1]),
                        y_q_mean=float(np.mean(h["y_q"][a:b, i, j])))
                    break
    derailed = (getattr(result, "solver", None) or {}).get("derailed")
    if derailed:  # contact.model: climb: the simulation stopped there (docs/climb.md)
        d = derailed
        how = ("wheel drop: the wheel fell off its rail" if d.get("mode") == "wheel drop"
               else "flange climb: the flange tip passed the rail's crown")
        events.append({"kind": "derailed", "x_m": float(d["x_m"]), "t_s": float(d["t_s"]),
                       "wheelset": d["wheelset"], "wheel": d["wheel"],
                       "mode": d.get("mode", "flange climb"),
                       "message": f"derailed ({how}) at x = "
                                  f"{d['x_m']:.2f} m (t = {d['t_s']:.3f} s), wheelset "
                                  f"{d['wheelset']}, {d['wheel']} wheel; the simulation "
                                  "stopped there"})
    events.sort(key=lambda e: e["t_s"])
    return events


def validity_note(events: list[dict]) -> str | None:
    """The sentence a summary or report must carry when the model left its range."""
    if not events:
        return None
    first = events[0]
    if first["kind"] == "derailed":  # contact.model: climb followed the wheel off its rail
        return (f"The simulation followed the wheel to its derailment: {first['message']}. "
                "Nothing after that point is computed.")
    return (f"The small-displacement model is not valid beyond the first event: "
            f"{first['message']}. Results after that point do not describe what happened.")
