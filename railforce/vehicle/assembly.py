"""Assemble M, C, K of a rail vehicle from its suspension elements (docs/model.md).

Every body has six small-motion coordinates about its static position, at its centre of
gravity, in track axes (x forward, y left, z up): ``x, y, z, phi (roll), theta (pitch),
psi (yaw)``. Which of them are degrees of freedom:

=========  ===========================  ======================================================
body        free (integrated)            not free
=========  ===========================  ======================================================
carbody     y, z, phi, theta, psi        x: the car runs at constant speed
frame       y, z, phi, theta, psi        x: as above
wheelset    y, psi                       z, phi *prescribed*: the wheelset follows the rails
                                         vertically (level of each rail); x, theta fixed (the
                                         axle boxes do not turn with the wheel)
=========  ===========================  ======================================================

A suspension element joins an upper body A and a lower body B at a point P. The displacement of
P on a body is ``u = t + theta x p = J(p) q`` with ``J(p) = [I, -[p]x]`` and ``p`` the vector from
the body's centre of gravity to P (small-angle kinematics). The element force on B is
``-k (u_B - u_A) - c (u_B' - u_A')`` per axis, so ``K = sum G^T diag(k) G`` with
``G = [-J(p_A), J(p_B)]``; rotational elements (anti-roll bars) add ``k_r (theta_B - theta_A)``.

The static preloads of the elements also stiffen or soften the rotations ("gravitational"
stiffness of bodies carried on springs below their centre of gravity): a constant force F at a
point p of a body that turns by theta adds the moment ``(theta x p) x F = [F]x [p]x theta``. This
term is assembled from the static element forces; it makes the roll and pitch stiffness of the
body lower by ``m g h`` as in the textbooks. And when the two ends of a preloaded element move
apart by ``d`` (a body shifting laterally over its springs), the force pair acts at their
midpoint: each body gets ``F x d / 2``, so the pair stays on one line and the moment of the
shifted weight reaches the wheels (without it, the whole car's roll balance misses ``W d``;
railforce < 0.4 left it out).

Nothing in this module is specific to a vehicle: bodies, element types and connections come from
the vehicle file.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

GRAVITY = 9.80665  # [m/s^2], standard gravity (ISO 80000-3), used for all loads

_AXES = ("x", "y", "z")
_COORDS = ("x", "y", "z", "phi", "theta", "psi")
_FREE = {"carbody": (1, 2, 3, 4, 5), "frame": (1, 2, 3, 4, 5), "wheelset": (1, 5)}
_PRESCRIBED = {"wheelset": (2, 3)}
#: ``assemble(..., free_wheelsets=True)`` (``contact.model: climb``, docs/climb.md): the
#: wheelsets' vertical position and roll are degrees of freedom too, carried by the elastic
#: wheel-rail contact, and nothing is prescribed
_FREE_CLIMB = dict(_FREE, wheelset=(1, 2, 3, 5))


def _skew(p):
    x, y, z = p
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def _val(param) -> float:
    """SI value of an optional parameter (absent means 0)."""
    return 0.0 if param is None else float(param.value)


def _xyz(group) -> np.ndarray:
    if group is None:
        return np.zeros(3)
    return np.array([_val(getattr(group, a, None)) for a in _AXES])


@dataclass(frozen=True)
class Element:
    """One suspension element instance (a connection, mirrored copies separate)."""

    name: str
    upper: int
    lower: int
    point: np.ndarray  # [m] car coordinates
    k: np.ndarray  # [N/m] per axis
    c: np.ndarray  # [N s/m]
    kr: np.ndarray  # [N m/rad]
    cr: np.ndarray  # [N m s/rad]


@dataclass
class VehicleModel:
    """A vehicle as arrays, ready for the batched right-hand side.

    Attributes (SI units)
    ---------------------
    body_names, body_kinds : per body
    free_labels : "body.coord" of each free degree of freedom, in state order
    prescribed_labels : "wheelset.z" / "wheelset.phi" of each prescribed coordinate
    M : (nf,) diagonal mass matrix of the free coordinates [kg, kg m^2]
    K_ff, K_fp, K_pf, K_pp : stiffness partitions, free/prescribed [N/m, N, N m/rad]
    C_ff, C_fp, C_pf, C_pp : damping partitions [N s/m ...]
    wheelsets : names in running order (leading first)
    ws_lag : (nws,) distance of each wheelset behind the leading one [m]
    ws_y, ws_psi : (nws,) indices of the wheelset lateral and yaw coordinates in the free vector
    ws_mass, ws_jx : (nws,) [kg], [kg m^2]
    static_wheel_load : (nws, 2) static vertical force of left, right wheel [N]
    frame_force_k, frame_force_c : (nws, nf + np) rows that give the lateral force of the primary
        suspension on each wheelset from ``[q, q_p]`` and ``[q', q_p']``: the frame force (3)
    frame_force_geometry : per wheelset dict(frame, a1, a7, s_tran) for formula (3)
    radius, contact_half_distance, tread_conicity, flange_conicity, flange_angle, flange_height
    total_mass : [kg]
    """

    body_names: list[str]
    body_kinds: list[str]
    free_labels: list[str]
    prescribed_labels: list[str]
    M: np.ndarray
    K_ff: np.ndarray
    K_fp: np.ndarray
    K_pf: np.ndarray
    K_pp: np.ndarray
    C_ff: np.ndarray
    C_fp: np.ndarray
    C_pf: np.ndarray
    C_pp: np.ndarray
    wheelsets: list[str]
    ws_lag: np.ndarray
    ws_y: np.ndarray
    ws_psi: np.ndarray
    ws_mass: np.ndarray
    ws_jx: np.ndarray
    static_wheel_load: np.ndarray
    frame_force_k: np.ndarray
    frame_force_c: np.ndarray
    frame_force_geometry: list[dict]
    radius: float
    contact_half_distance: float
    tread_conicity: float
    flange_conicity: float
    flange_angle: float
    flange_height: float
    total_mass: float
    elements: list[Element] = field(default_factory=list, repr=False)
    #: per body (order of ``body_names``): centre of gravity x (forward) and z (height above
    #: the rail) in the vehicle [m]
    body_x: np.ndarray = field(default_factory=lambda: np.zeros(0))
    body_z: np.ndarray = field(default_factory=lambda: np.zeros(0))
    #: with free wheelsets (contact.model: climb) the indices of each wheelset's vertical
    #: position and roll in the free vector (empty otherwise)
    ws_z: np.ndarray = field(default_factory=lambda: np.zeros(0, int))
    ws_phi: np.ndarray = field(default_factory=lambda: np.zeros(0, int))
    #: with rail heads (:func:`with_rail_heads`, contact.model: climb) the indices of each
    #: wheelset's left and right rail head's lateral coordinate in the free vector, (nws, 2)
    #: (empty otherwise)
    ws_rail: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), int))
    #: the part of K_ff, K_fp, K_pf, K_pp that is the geometric stiffness of the static preloads
    #: (K minus it is the elastic stiffness of the elements, which a rigid motion of the whole
    #: vehicle does not deflect: the curved track's frame offsets act through that part)
    Kgeo_ff: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    Kgeo_fp: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    Kgeo_pf: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    Kgeo_pp: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))

    @property
    def n_free(self) -> int:
        return len(self.free_labels)

    @property
    def n_wheelsets(self) -> int:
        return len(self.wheelsets)

    def free_index(self, label: str) -> int:
        return self.free_labels.index(label)


def _elements(vehicle, index) -> list[Element]:
    out = []
    for i, conn in enumerate(vehicle.connections):
        et = vehicle.element_types[conn.type]
        upper, lower = (index[b] for b in conn.bodies)
        p = np.array([_val(conn.at.x), _val(conn.at.y), _val(conn.at.z)])
        k, c = _xyz(et.stiffness), _xyz(et.damping)
        kr, cr = _xyz(et.rotational_stiffness), _xyz(et.rotational_damping)
        points = [p, p * np.array([1.0, -1.0, 1.0])] if conn.mirror_y and p[1] != 0 else [p]
        for j, pt in enumerate(points):
            name = f"{conn.type}[{i}]" + ("" if len(points) == 1 else ("L", "R")[j])
            out.append(Element(name, upper, lower, pt, k, c, kr, cr))
    return out


def assemble(vehicle, *, free_wheelsets: bool = False) -> VehicleModel:
    """Build the :class:`VehicleModel` of a validated vehicle description.

    ``vehicle`` is a :class:`railforce.case.models.Vehicle` (any object with the same
    attributes works: ``bodies``, ``element_types``, ``connections``, ``wheel``).
    ``free_wheelsets``: the wheelsets' z and phi are free coordinates (nothing prescribed;
    ``contact.model: climb``); the static state, its preloads and wheel loads are the same.
    """
    free_of = _FREE_CLIMB if free_wheelsets else _FREE
    names = list(vehicle.bodies)
    index = {n: i for i, n in enumerate(names)}
    kinds = [vehicle.bodies[n].kind for n in names]
    nb = len(names)
    nfull = 6 * nb

    centre = np.zeros((nb, 3))
    mass_full = np.zeros(nfull)
    for i, n in enumerate(names):
        b = vehicle.bodies[n]
        centre[i] = (_val(b.position.x), 0.0, _val(b.position.z))
        m = _val(b.mass)
        mass_full[6 * i : 6 * i + 3] = m
        mass_full[6 * i + 3 : 6 * i + 6] = _xyz(b.inertia)

    elements = _elements(vehicle, index)
    K = np.zeros((nfull, nfull))
    C = np.zeros((nfull, nfull))
    G_of = []
    for e in elements:
        G = np.zeros((3, nfull))
        for body, sign in ((e.upper, -1.0), (e.lower, 1.0)):
            p = e.point - centre[body]
            G[:, 6 * body : 6 * body + 3] += sign * np.eye(3)
            G[:, 6 * body + 3 : 6 * body + 6] += sign * -_skew(p)
        R = np.zeros((3, nfull))
        R[:, 6 * e.upper + 3 : 6 * e.upper + 6] = -np.eye(3)
        R[:, 6 * e.lower + 3 : 6 * e.lower + 6] = np.eye(3)
        K += G.T @ np.diag(e.k) @ G + R.T @ np.diag(e.kr) @ R
        C += G.T @ np.diag(e.c) @ G + R.T @ np.diag(e.cr) @ R
        G_of.append(G)

    # --- static equilibrium under gravity, wheelsets held on the rails --------------------
    static_dofs = [6 * i + j for i, k in enumerate(kinds) if k != "wheelset" for j in _FREE[k]]
    f_grav = np.zeros(nfull)
    f_grav[2::6] = -mass_full[0::6] * GRAVITY
    q_static = np.zeros(nfull)
    if static_dofs:
        Kss = K[np.ix_(static_dofs, static_dofs)]
        # least squares: exact for a restrained vehicle, and tolerant of validation models
        # with bodies that carry no load in some direction
        q_static[static_dofs] = np.linalg.lstsq(Kss, f_grav[static_dofs], rcond=None)[0]
    spring_force = -K @ q_static  # generalised force of the elements on each coordinate

    # --- geometric stiffness of the static preloads ----------------------------------------
    Kgeo = np.zeros((nfull, nfull))
    Kshift = np.zeros((nfull, nfull))
    for e, G in zip(elements, G_of, strict=True):
        f_lower = -e.k * (G @ q_static)  # static element force on the lower body [N]
        for body, f in ((e.lower, f_lower), (e.upper, -f_lower)):
            p = e.point - centre[body]
            sl = slice(6 * body + 3, 6 * body + 6)
            Kgeo[sl, sl] -= _skew(f) @ _skew(p)
        # the preload acts where the element is: when its two ends move apart by
        # d = u_lower - u_upper (G q), the force pair is applied at their midpoint, so each
        # body gets the moment f_lower x d / 2 and the pair stays on one line (angular
        # momentum is conserved: the weight of a body that shifts laterally over its springs
        # loads the outer ones; docs/model.md, "Preloads")
        for body in (e.lower, e.upper):
            Kshift[6 * body + 3: 6 * body + 6] -= 0.5 * _skew(f_lower) @ G
    K = K + Kgeo + Kshift

    # --- partitions ------------------------------------------------------------------------
    free, free_labels, pres, pres_labels = [], [], [], []
    for i, (n, k) in enumerate(zip(names, kinds, strict=True)):
        for j in free_of[k]:
            free.append(6 * i + j)
            free_labels.append(f"{n}.{_COORDS[j]}")
    ws_order = sorted(
        (i for i, k in enumerate(kinds) if k == "wheelset"), key=lambda i: -centre[i, 0]
    )
    for i in ws_order if not free_wheelsets else ():
        for j in _PRESCRIBED["wheelset"]:
            pres.append(6 * i + j)
            pres_labels.append(f"{names[i]}.{_COORDS[j]}")
    ix = np.ix_

    # --- wheelsets ---------------------------------------------------------------------------
    w = vehicle.wheel
    l0 = _val(w.contact_half_distance)
    nws = len(ws_order)
    static_load = np.zeros((nws, 2))
    ws_y = np.zeros(nws, int)
    ws_psi = np.zeros(nws, int)
    ff_k = np.zeros((nws, len(free) + len(pres)))
    ff_c = np.zeros_like(ff_k)
    geometry = []
    cols = free + pres
    for a, i in enumerate(ws_order):
        m = mass_full[6 * i]
        # vertical and roll equilibrium of the wheelset:
        # Q_L + Q_R = m g - f_z,  l0 (Q_L - Q_R) = -f_phi
        q_sum = m * GRAVITY - spring_force[6 * i + 2]
        q_diff = -spring_force[6 * i + 3] / l0
        static_load[a] = (0.5 * (q_sum + q_diff), 0.5 * (q_sum - q_diff))
        ws_y[a] = free.index(6 * i + 1)
        ws_psi[a] = free.index(6 * i + 5)
        frames = set()
        for e, G in zip(elements, G_of, strict=True):
            if i not in (e.upper, e.lower):
                continue
            other = e.upper if e.lower == i else e.lower
            if kinds[other] != "frame":
                continue
            frames.add(other)
            sign = 1.0 if e.lower == i else -1.0  # force on the wheelset
            ff_k[a] += sign * -e.k[1] * G[1, cols]
            ff_c[a] += sign * -e.c[1] * G[1, cols]
        if len(frames) > 1:
            raise ValueError(f"wheelset {names[i]} is connected to more than one bogie frame")
        if not frames:  # a wheelset held by a car body or nothing (validation models)
            geometry.append(dict(frame=None, a1=0.0, a7=0.0, s_tran=0.0, n_springs=0))
            continue
        (frame,) = frames
        prim = [e for e in elements if {e.upper, e.lower} == {frame, i}]
        geometry.append(
            dict(
                frame=names[frame],
                a1=float(centre[i, 0] - centre[frame, 0]),
                a7=float(centre[frame, 2] - prim[0].point[2]),
                s_tran=float(prim[0].k[1]),
                n_springs=len(prim),
            )
        )
    lead_x = centre[ws_order[0], 0]
    return VehicleModel(
        body_names=names,
        body_kinds=kinds,
        free_labels=free_labels,
        prescribed_labels=pres_labels,
        M=mass_full[free],
        K_ff=K[ix(free, free)],
        K_fp=K[ix(free, pres)],
        K_pf=K[ix(pres, free)],
        K_pp=K[ix(pres, pres)],
        C_ff=C[ix(free, free)],
        C_fp=C[ix(free, pres)],
        C_pf=C[ix(pres, free)],
        C_pp=C[ix(pres, pres)],
        wheelsets=[names[i] for i in ws_order],
        ws_lag=np.array([lead_x - centre[i, 0] for i in ws_order]),
        ws_y=ws_y,
        ws_psi=ws_psi,
        ws_mass=np.array([mass_full[6 * i] for i in ws_order]),
        ws_jx=np.array([mass_full[6 * i + 3] for i in ws_order]),
        ws_z=np.array([free.index(6 * i + 2) for i in ws_order] if free_wheelsets else [], int),
        ws_phi=np.array([free.index(6 * i + 3) for i in ws_order] if free_wheelsets else [],
                        int),
        static_wheel_load=static_load,
        frame_force_k=ff_k,
        frame_force_c=ff_c,
        frame_force_geometry=geometry,
        radius=_val(w.radius),
        contact_half_distance=l0,
        tread_conicity=_val(w.tread_conicity),
        flange_conicity=_val(w.flange_conicity),
        flange_angle=_val(w.flange_angle),
        flange_height=_val(w.flange_height),
        total_mass=float(mass_full[0::6].sum()),
        elements=elements,
        body_x=centre[:, 0].copy(),
        body_z=centre[:, 2].copy(),
        Kgeo_ff=Kgeo[ix(free, free)],
        Kgeo_fp=Kgeo[ix(free, pres)],
        Kgeo_pf=Kgeo[ix(pres, free)],
        Kgeo_pp=Kgeo[ix(pres, pres)],
    )


def with_rail_heads(model: VehicleModel, mass: float, stiffness: float,
                    damping: float) -> VehicleModel:
    """``model`` with a rail head under each wheel: per wheelset two more free coordinates,
    ``{wheelset}_rail_left.y`` and ``{wheelset}_rail_right.y``, the lateral displacement of the
    rail head under that wheel toward its field side [m] (left rail +y, right rail -y),
    counted from the static state; a mass ``mass`` [kg] on a spring ``stiffness`` [N/m] and a
    damper ``damping`` [N s/m] to the ground (the track's rail_lateral_stiffness and
    rail_lateral_damping). The rail heads travel with their wheelsets (the contact's rail
    section under the wheel); they carry no other element, so the vehicle's matrices are
    bordered by a diagonal. For contact.model: climb (the free wheelsets' elastic contact:
    railforce.climb.vehicle, docs/climb.md); with nothing prescribed."""
    if model.prescribed_labels:
        raise ValueError("rail heads need free wheelsets (assemble(free_wheelsets=True))")
    if not (mass > 0.0 and stiffness > 0.0 and damping >= 0.0):
        raise ValueError("a rail head needs a mass and a stiffness above 0")
    nf, nws = model.n_free, model.n_wheelsets
    n_new = 2 * nws
    labels = [f"{ws}_rail_{side}.y" for ws in model.wheelsets for side in ("left", "right")]

    def border(a, diag):
        out = np.zeros((nf + n_new, nf + n_new))
        out[:nf, :nf] = a
        out[nf:, nf:] = np.diag(np.full(n_new, diag))
        return out

    def rows(a):  # free x prescribed (none): more rows
        return np.zeros((nf + n_new, a.shape[1]))

    def cols(a):  # prescribed (none) x free: more columns
        return np.zeros((a.shape[0], nf + n_new))

    def frame_rows(a):  # the frame force's rows on [q, q_p]: the rail heads add no term
        return np.concatenate([a[:, :nf], np.zeros((nws, n_new)), a[:, nf:]], axis=1)

    return dataclasses.replace(
        model,
        free_labels=list(model.free_labels) + labels,
        M=np.concatenate([model.M, np.full(n_new, float(mass))]),
        K_ff=border(model.K_ff, stiffness), C_ff=border(model.C_ff, damping),
        K_fp=rows(model.K_fp), C_fp=rows(model.C_fp),
        K_pf=cols(model.K_pf), C_pf=cols(model.C_pf),
        Kgeo_ff=border(model.Kgeo_ff, 0.0), Kgeo_fp=rows(model.Kgeo_fp),
        Kgeo_pf=cols(model.Kgeo_pf),
        frame_force_k=frame_rows(model.frame_force_k),
        frame_force_c=frame_rows(model.frame_force_c),
        ws_rail=nf + np.arange(n_new).reshape(nws, 2),
    )
