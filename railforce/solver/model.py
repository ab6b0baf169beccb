"""The batched right-hand side: ``M q'' + C q' + K q = F_contact(q, q', t) + F_track(t)``.

One vehicle topology, ``n`` cases at once: every array carries the case on its first axis.
:class:`BatchedModel` gathers the parameters of a batch; the physics is evaluated by the one
compiled implementation, :func:`railforce.solver.rhs.case_eval` with the contact of
:mod:`railforce.contact.wheel` and the track of :mod:`railforce.track.compiled`, for the
integrator and for the outputs alike.
State ``X = [q, q']`` of shape ``(n, 2 nf)`` with ``q`` the free coordinates of
:class:`railforce.vehicle.VehicleModel`, perturbations about the static equilibrium.

Wheel-rail contact per wheelset ``i`` and wheel (L left, R right), docs/model.md ("Wheel-rail
contact") and the paper's section 5 [1]:

- outward displacement of each wheel relative to its rail: ``w_L = y - eta_L``,
  ``w_R = -(y - eta_R)``; rolling-radius increments Eq. (14)-(17);
- creep law Eq. (6), (7) with slip speeds (8)-(13) and ``K = gamma sqrt(R_k r)`` (18), or
  Kalker's linear coefficients ``f11``, ``f22`` on the Hertz ellipse; optionally saturated at
  ``mu Q`` (:mod:`railforce.contact.creep`);
- elastic flange contact once ``w`` exceeds the clearance: horizontal force ``H``, normal force
  ``N = H / sin gamma_1`` (the simulated directing force), vertical part ``H / tan gamma_1``;
- lateral components of the tread normal forces (gravitational stiffness), ``-Q tan(delta)``
  with ``tan(delta)`` the local profile slope;
- wheel loads Q from the wheelset's vertical and roll equilibrium with its prescribed vertical
  motion (inertia included) and the roll moment of the lateral contact forces.

Sign conventions (docs/glossary.md): all contact forces are forces *of the rail on the wheel*
in track axes (y left). Creep forces oppose the slip: the paper's (6) with (8) already gives the
force on the wheel, (7) with (12) gives the slip speed, whose force is ``-K v_y / v``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from railforce.contact.creep import CreepParameters, linear_coefficients
from railforce.contact.tables import ProfileTables
from railforce.track.design import DesignTrack
from railforce.track.excitation import SinusoidSet

#: The wheel loads and the lateral forces are solved as one fixed point per wheelset (Newton's
#: method, railforce.contact.wheel.wheelset_contact): the iteration stops when the residual
#: G(sum(Y)) - sum(Y) is at most LOAD_TOLERANCE times the static axle load (the loads used and
#: the loads in equilibrium with the forces then differ by at most r0 / (2 l0) of that), after
#: at most LOAD_PASSES evaluations of the forces. The compiled kernel reads both from here.
LOAD_TOLERANCE = 1e-12
LOAD_PASSES = 40


@dataclass(frozen=True)
class BatchParameters:
    """Per-case parameters of a batch (each array has the case on axis 0).

    speed : (n,) [m/s], > 0
    creep : the creep law of every case
    clearance : (n, 2) nominal flange clearance, left and right [m]
    rail_stiffness : (n,) lateral stiffness of each rail at the flange contact [N/m]
    rail_damping : (n,) [N s/m]
    excitation : the rail irregularities of every case
    design : the design geometry (curves, cant) of every case; None: straight track
    contact_tables : the profile contact's tables of every wheel
        (:class:`railforce.contact.tables.ProfileTables`); None: every case on the conicity
        model
    climb : the elastic profile contact of contact.model: climb, or None
    """

    speed: np.ndarray
    creep: CreepParameters
    clearance: np.ndarray
    rail_stiffness: np.ndarray
    rail_damping: np.ndarray
    excitation: SinusoidSet
    design: DesignTrack | None = None
    contact_tables: ProfileTables | None = None
    #: the climb contact of every case (:class:`railforce.climb.vehicle.ClimbArrays`;
    #: contact.model: climb, the vehicles assembled with free wheelsets); None: none
    climb: object | None = None

    @property
    def n_cases(self) -> int:
        return self.speed.shape[0]


class BatchedModel:
    """Right-hand side and force outputs for a batch of cases on one vehicle.

    Vehicle matrices may differ per case (parameter sweeps): pass a list of
    :class:`~railforce.vehicle.VehicleModel` of one topology, or a single one shared by all.
    """

    def __init__(self, vehicles, params: BatchParameters):
        n = params.n_cases
        vehicles = vehicles if isinstance(vehicles, list | tuple) else [vehicles]
        if len(vehicles) not in (1, n):
            raise ValueError("give one vehicle, or one per case")
        v0 = vehicles[0]
        for v in vehicles[1:]:
            if v.free_labels != v0.free_labels or v.prescribed_labels != v0.prescribed_labels:
                raise ValueError("all vehicles of a batch must have the same topology")
        if np.any(params.speed <= 0):
            raise ValueError("the batched model needs speed > 0 (v = 0 is the static state)")
        self.vehicle = v0
        self.params = params
        self.n = n
        self.nf = v0.n_free
        self.nws = v0.n_wheelsets
        self.shared = len(vehicles) == 1

        def stack(attr):
            a = np.array([np.asarray(getattr(v, attr), float) for v in vehicles])
            return a[0] if self.shared else a

        # the big matrices: [K_ff C_ff K_fp C_fp] act on [q q' qp qp'] -> free forces
        self.A_free = stack_blocks(vehicles, ("K_ff", "C_ff", "K_fp", "C_fp"), self.shared)
        self.A_pres = stack_blocks(vehicles, ("K_pf", "C_pf", "K_pp", "C_pp"), self.shared)
        self.minv = 1.0 / stack("M")
        self.ff_k = stack("frame_force_k")
        self.ff_c = stack("frame_force_c")
        def per_case(attr):
            # (n, nws) for per-wheelset arrays, (n, 1) for scalars: broadcast against (n, nws)
            a = np.array([np.atleast_1d(getattr(v, attr)) for v in vehicles], float)
            return np.broadcast_to(a, (n, a.shape[1]))

        self.lag = per_case("ws_lag")
        self.m_w = per_case("ws_mass")
        self.jx_w = per_case("ws_jx")
        self.r0 = per_case("radius")
        self.l0 = per_case("contact_half_distance")
        self.n_t = per_case("tread_conicity")
        self.n_f = per_case("flange_conicity")
        g1 = per_case("flange_angle")
        self.sin_g1, self.tan_g1 = np.sin(g1), np.tan(g1)
        # the gain of the loop between the loads and the lateral forces, r0 tan(delta) / l0 at
        # its largest: at 1 or more sum(Y) = G(sum(Y)) has no solution (docs/model.md)
        gain = self.r0 * np.maximum(self.n_t, self.n_f) / self.l0
        if np.any(gain >= 1.0):
            raise ValueError(f"wheel radius x conicity / contact half-distance is "
                             f"{gain.max():.3g}: it must be below 1, or the wheel loads and the "
                             "lateral forces have no common solution")
        self.q0 = np.broadcast_to(
            np.array([v.static_wheel_load for v in vehicles]), (n, self.nws, 2)
        )
        self.ws_y = v0.ws_y
        self.ws_psi = v0.ws_psi
        p = params
        self.v = p.speed[:, None]
        # creep coefficients K_x = c_x Q^p, K_y = c_y Q^p per case and wheelset
        self.c_x, self.c_y, self.k_exp = linear_coefficients(p.creep, self.r0)
        self.sat_mode = p.creep.saturation[:, None]
        self.mu = p.creep.friction[:, None]
        self.clr_l, self.clr_r = p.clearance[:, 0:1], p.clearance[:, 1:2]
        self.k_rail = p.rail_stiffness[:, None]
        self.c_rail = p.rail_damping[:, None]
        # curved track (railforce.track.design): every body's position, height, mass and
        # inertia, and the elastic part of the suspension matrices, through which the frames of
        # the bodies' positions along the curve act (a rigid motion deflects no element)
        self.curved = (np.zeros(n, bool) if p.design is None
                       else np.asarray(p.design.curved, bool))
        # distance of each body behind the leading wheelset [m], as ws_lag
        self.body_lag = np.array([v.body_x[v.body_names.index(v.wheelsets[0])] - v.body_x
                                  for v in vehicles])
        self.body_h = np.array([v.body_z for v in vehicles])
        self.body_lag = np.broadcast_to(self.body_lag, (n, len(v0.body_names)))
        self.body_h = np.broadcast_to(self.body_h, (n, len(v0.body_names)))
        self.A_free_el = self.A_free - _geometric_blocks(vehicles, "Kgeo_ff", "Kgeo_fp",
                                                         self.shared)
        self.A_pres_el = self.A_pres - _geometric_blocks(vehicles, "Kgeo_pf", "Kgeo_pp",
                                                         self.shared)
        self._packed = None

    # ------------------------------------------------------------------------------------
    # evaluation: the compiled right-hand side of railforce.solver.rhs, nothing else
    # ------------------------------------------------------------------------------------
    @property
    def packed(self):
        """The arrays of the compiled right-hand side (:func:`railforce.solver.rhs.pack`)."""
        if self._packed is None:
            from railforce.solver.rhs import pack

            self._packed = pack(self, LOAD_TOLERANCE, LOAD_PASSES)
        return self._packed

    def rhs(self, t, X):
        """dX/dt of shape ``(n, 2 nf)``."""
        from railforce.solver.rhs import batch_eval

        X = np.ascontiguousarray(X, float)
        out = np.empty_like(X)
        batch_eval(float(t), X, self.packed, 0, out, _NO_OUTS, np.arange(X.shape[0]))
        return out

    def evaluate(self, t, X, full=False):
        """Accelerations ``(n, nf)`` at time ``t`` [s] for states ``X``; with ``full`` the dict
        of every force of :meth:`evaluate_many` at that one time (no time axis)."""
        if full:
            return {k: a[0] for k, a in self.evaluate_many([t], np.asarray(X)[None]).items()}
        from railforce.solver.rhs import batch_eval

        X = np.ascontiguousarray(X, float)
        out = np.empty((X.shape[0], self.nf))
        batch_eval(float(t), X, self.packed, 1, out, _NO_OUTS, np.arange(X.shape[0]))
        return out

    def evaluate_many(self, t_out, X_out) -> dict:
        """Every force at many times: ``t_out`` (T,) [s], ``X_out`` (T, n, 2 nf).

        Returns a dict of arrays with a leading ``(T, n)``: ``qdd`` (nf), ``s`` (nws) the track
        position of each wheelset, ``eta`` (nws, 4) the rail positions, ``qp`` (2 nws) the
        prescribed wheelset coordinates, ``frame_force`` and ``frame_force_total`` (nws)
        Eq. (3) without and with the dampers, ``sum_y`` (nws), and per wheel (nws, 2, left and
        right) the fields of :data:`railforce.contact.wheel.WHEEL_FIELDS` (``flange_contact``
        boolean). SI units. The right-hand side that was integrated computes them.
        """
        from railforce.contact.wheel import WHEEL_FIELDS
        from railforce.solver.rhs import WHEELSET_FIELDS, histories

        t_out = np.ascontiguousarray(t_out, float)
        X_out = np.ascontiguousarray(X_out, float)
        T, n = t_out.size, self.n
        if X_out.shape != (T, n, 2 * self.nf):
            raise ValueError(f"X_out must have the shape ({T}, {n}, {2 * self.nf})")
        nws = self.nws
        qdd = np.empty((T, n, self.nf))
        eta = np.empty((T, n, nws, 4))
        qp = np.empty((T, n, 2 * nws))
        wheel = np.empty((T, n, len(WHEEL_FIELDS), nws, 2))
        wheelset = np.empty((T, n, len(WHEELSET_FIELDS), nws))
        histories(t_out, X_out, self.packed, qdd, eta, qp, wheel, wheelset)
        out = dict(qdd=qdd, eta=eta, qp=qp)
        out.update({name: wheelset[:, :, k] for k, name in enumerate(WHEELSET_FIELDS)})
        out.update({name: wheel[:, :, k] for k, name in enumerate(WHEEL_FIELDS)})
        out["flange_contact"] = out["flange_contact"] > 0.5
        return out


_NO_OUTS = np.empty((0, 6, 1, 2))  # no peak outputs (rhs.PEAK_FIELDS has 6)


def _geometric_blocks(vehicles, free, pres, shared):
    """The geometric-stiffness part of ``[K_f C_f K_p C_p]`` (zeros where the dampers are)."""
    blocks = [np.concatenate([getattr(v, free), np.zeros_like(getattr(v, free)),
                              getattr(v, pres), np.zeros_like(getattr(v, pres))], axis=1)
              for v in vehicles]
    return blocks[0] if shared else np.array(blocks)


def stack_blocks(vehicles, names, shared):
    blocks = [np.concatenate([np.asarray(getattr(v, a)) for a in names], axis=1)
              for v in vehicles]
    return blocks[0] if shared else np.array(blocks)
