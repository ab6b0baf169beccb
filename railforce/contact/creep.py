"""Creep laws: the reference article's Eq. (6), (7), (18), Kalker's linear theory, saturation.

References
----------
[1] "Improving a methodology of theoretical determination of the frame and directing forces in
    modern diesel trains" (DPKr-2), Eastern-European Journal of Enterprise Technologies, 2018,
    doi:10.15587/1729-4061.2018.149838.
[2] Z. Y. Shen, J. K. Hedrick, J. A. Elkins, A comparison of alternative creep force models
    for rail vehicle dynamic analysis, Proc. 8th IAVSD Symposium, 1983, 591-605.
[3] O. Polach, A fast wheel-rail forces calculation computer code, Vehicle System Dynamics
    33 (suppl.), 1999, 728-739.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, fields

import numpy as np

from railforce.contact.hertz import HertzEllipse, hertz_ellipse
from railforce.contact.kalker import kalker_coefficients


def creep_coefficient_paper(wheel_load, radius, gamma):
    """Creep coefficient K = gamma sqrt(R_k r), Eq. (18) in [1], in newtons.

    The paper gives no units for (18). railforce's reading (docs/model.md, "Creep laws"):
    ``R_k`` in kN and ``r`` in m give ``K`` in kN. For the DPKr-2 (R_k about 67 kN,
    r = 0.475 m, gamma = 1000) that is K about 5.6 MN, about half of Kalker's f_22 for that
    load, the usual "half Kalker" of practice.

    Parameters
    ----------
    wheel_load : vertical wheel-rail reaction R_k [N]; negative values (lift) give K = 0
    radius : rolling radius r [m]
    gamma : empirical coefficient [-], 800-1600 in [1]

    Returns
    -------
    K [N]
    """
    r_k_kn = np.maximum(wheel_load, 0.0) / 1e3  # reading of (18): R_k in kN
    return gamma * np.sqrt(r_k_kn * radius) * 1e3  # Eq. (18): K in kN, returned in N


# ------------------------------------------------------------------------------------------
# creep laws of a batch: the linear coefficients, and saturation at the friction limit
# ------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class CreepParameters:
    """The creep law of each case of a batch (every array ``(n,)``).

    law : code into :data:`CREEP_LAWS` (:data:`CREEP_LAW_TABLE`)
    gamma : gamma of Eq. (18) (paper law) [-]
    young, poisson : wheel and rail steel, for the Hertz ellipse (kalker law) [Pa], [-]
    lateral_curvature : relative transverse curvature of the tread contact,
        ``1/R_rail - 1/R_wheel`` (rail crown, hollow tread; ``1/R_wheel`` is 0 for a conical
        tread) [1/m]
    reduction : factor on Kalker's coefficients (1: the full theory) [-]
    saturation : code into :data:`SATURATIONS` (:data:`SATURATION_TABLE`)
    friction : friction coefficient mu on the tread [-]
    friction_flange : on the flange (profile contact's flange point) [-]
    """

    law: np.ndarray
    gamma: np.ndarray
    young: np.ndarray
    poisson: np.ndarray
    lateral_curvature: np.ndarray
    reduction: np.ndarray
    saturation: np.ndarray
    friction: np.ndarray
    friction_flange: np.ndarray

    @classmethod
    def paper(cls, gamma, friction=0.25) -> CreepParameters:
        """The paper's law (18) without saturation, for ``gamma`` of shape ``(n,)``."""
        gamma = np.asarray(gamma, float)
        n = gamma.shape[0]
        return cls(law=np.zeros(n, np.int64), gamma=gamma, young=np.full(n, 210e9),
                   poisson=np.full(n, 0.28), lateral_curvature=np.full(n, 1.0 / 0.3),
                   reduction=np.ones(n),
                   saturation=np.zeros(n, np.int64),
                   friction=np.broadcast_to(np.asarray(friction, float), (n,)).copy(),
                   friction_flange=np.full(n, 0.3))

    @classmethod
    def of_cases(cls, contacts) -> CreepParameters:
        """From the ``contact`` sections of resolved cases."""
        def arr(get, dtype=float):
            return np.array([get(c) for c in contacts], dtype)

        return cls(
            law=arr(lambda c: CREEP_LAWS.index(c.creep_law), np.int64),
            gamma=arr(lambda c: c.creep_gamma),
            young=arr(lambda c: c.hertz.young_modulus),
            poisson=arr(lambda c: c.hertz.poisson_ratio),
            lateral_curvature=arr(lambda c: c.hertz.lateral_curvature),
            reduction=arr(lambda c: c.kalker_reduction),
            saturation=arr(lambda c: SATURATIONS.index(c.saturation), np.int64),
            friction=arr(lambda c: c.friction_tread),
            friction_flange=arr(lambda c: c.friction_flange),
        )

    def subset(self, idx) -> CreepParameters:
        idx = np.asarray(idx, int)
        return CreepParameters(**{f.name: getattr(self, f.name)[idx] for f in fields(self)})


@dataclass(frozen=True)
class KalkerContact:
    """Kalker's linear theory for one wheel: its Hertz ellipse, C11, C22, C23, and
    ``f11 = G a b C11``, ``f22 = G a b C22`` [N] (before any reduction factor)."""

    ellipse: HertzEllipse
    c11: float
    c22: float
    c23: float

    @property
    def f11(self) -> float:
        e = self.ellipse
        return e.shear_modulus * e.a * e.b * self.c11

    @property
    def f22(self) -> float:
        e = self.ellipse
        return e.shear_modulus * e.a * e.b * self.c22


def kalker_contact(load, radius, lateral_curvature, young, poisson) -> KalkerContact:
    """Kalker's coefficients of a wheel of rolling ``radius`` [m] under ``load`` [N] on a
    contact of relative transverse curvature ``lateral_curvature`` [1/m] (see
    :class:`CreepParameters`), steel of ``young`` [Pa] and ``poisson``.

    Raises ``ValueError`` for a geometry outside Hertz's theory or Kalker's table.
    """
    e = hertz_ellipse(load, 1.0 / radius, lateral_curvature, young, poisson)
    return KalkerContact(e, *kalker_coefficients(e.a_over_b, poisson))


#: Saturation codes (the compiled :func:`railforce.contact.wheel.saturation` branches on them).
SAT_NONE, SAT_SHEN_HEDRICK_ELKINS, SAT_POLACH = 0, 1, 2


def _paper_coefficients(creep: CreepParameters, case: int, radius: np.ndarray, memo: dict):
    """Eq. (18): ``K = gamma sqrt(R_k[kN] r) [kN]``, so ``c_x = c_y = gamma sqrt(1e3 r)``."""
    c = creep_coefficient_paper(1.0, radius, creep.gamma[case])
    return c, c


def _kalker_coefficients(creep: CreepParameters, case: int, radius: np.ndarray, memo: dict):
    """``f11 = G a b C11``, ``f22 = G a b C22`` at Q = 1 N, times the reduction factor."""
    c_x, c_y = np.empty(radius.shape), np.empty(radius.shape)
    for j, r in enumerate(radius):
        key = (r, creep.lateral_curvature[case], creep.young[case], creep.poisson[case])
        if key not in memo:
            k = kalker_contact(1.0, *key)
            memo[key] = (k.f11, k.f22)
        c_x[j] = creep.reduction[case] * memo[key][0]
        c_y[j] = creep.reduction[case] * memo[key][1]
    return c_x, c_y


def _paper_summary(contact, radius: float, static_load: float) -> dict:
    k = float(creep_coefficient_paper(static_load, radius, contact.creep_gamma))
    return dict(creep_gamma=contact.creep_gamma, load_exponent=0.5,
                k_longitudinal_static_MN=k / 1e6, k_lateral_static_MN=k / 1e6)


def _kalker_summary(contact, radius: float, static_load: float) -> dict:
    h = contact.hertz
    k = kalker_contact(static_load, radius, h.lateral_curvature, h.young_modulus,
                       h.poisson_ratio)
    e = k.ellipse
    red = contact.kalker_reduction
    return dict(
        # which Hertz inputs the case file wrote (the rest are the documented defaults)
        hertz_given_in_case=sorted(h.model_fields_set),
        kalker_reduction=red, load_exponent=2.0 / 3.0,
        young_modulus_GPa=h.young_modulus / 1e9, poisson_ratio=h.poisson_ratio,
        shear_modulus_GPa=e.shear_modulus / 1e9,
        rail_crown_radius_mm=h.rail_crown_radius * 1e3,
        wheel_tread_radius_mm=None if h.wheel_tread_radius is None
        else h.wheel_tread_radius * 1e3,
        ellipse_static={"a_mm": e.a * 1e3, "b_mm": e.b * 1e3, "a_over_b": e.a_over_b,
                        "max_pressure_MPa": e.max_pressure / 1e6},
        kalker_c11=k.c11, kalker_c22=k.c22, kalker_c23=k.c23,
        k_longitudinal_static_MN=red * k.f11 / 1e6,
        k_lateral_static_MN=red * k.f22 / 1e6,
    )


@dataclass(frozen=True)
class CreepLaw:
    """One linear creep law: ``K_x = c_x Q^p``, ``K_y = c_y Q^p`` with ``Q`` the tread load.

    name : the case file's ``contact.creep_law``
    load_exponent : p
    coefficients : ``(creep, case, radius (nws,), memo) -> (c_x, c_y)`` per wheelset
        [N^(1-p)]; ``memo`` a dict the function may use to cache across the cases of a batch
    equation, source : what the summary and the docs state
    summary : ``(contact, radius, static load) -> dict``, its numbers at the static load for
        summary.json's ``contact`` block
    """

    name: str
    load_exponent: float
    coefficients: Callable
    equation: str
    source: str
    summary: Callable


@dataclass(frozen=True)
class Saturation:
    """A saturation of the linear law at the friction limit; ``code`` selects its branch of
    the compiled :func:`railforce.contact.wheel.saturation`."""

    name: str
    code: int
    equation: str
    source: str


#: The creep laws, in code order (the code of a law is its index; docs/model.md "Creep laws").
#: A law is a row here and a coefficient function: the compiled path needs only c_x, c_y, p.
CREEP_LAW_TABLE = (
    CreepLaw("paper", 0.5, _paper_coefficients,
             "K = gamma sqrt(R_k r), Eq. (18), R_k in kN, r in m, K in kN",
             "[1] Eq. (6), (7), (18)", _paper_summary),
    CreepLaw("kalker", 2.0 / 3.0, _kalker_coefficients,
             "f11 = G a b C11, f22 = G a b C22 (Kalker 1990, Table E3), a b ~ Q^(2/3)",
             "J. J. Kalker, Three-dimensional elastic bodies in rolling contact, 1990",
             _kalker_summary),
)
#: The saturations, in code order (codes of railforce.contact.wheel).
SATURATION_TABLE = (
    Saturation("none", SAT_NONE, "F = F_lin", "the linear law as it is ([1])"),
    Saturation("shen-hedrick-elkins", SAT_SHEN_HEDRICK_ELKINS,
               "F = mu N (u - u^2/3 + u^3/27) for u < 3, else mu N; u = |F_lin| / (mu N)", "[2]"),
    Saturation("polach", SAT_POLACH,
               "F = (2 mu N / pi) (eps / (1 + eps^2) + arctan eps), eps = pi u / 4", "[3]"),
)
#: Creep laws and saturations by name; the index is the code the batch arrays carry.
CREEP_LAWS = tuple(law.name for law in CREEP_LAW_TABLE)
SATURATIONS = tuple(sat.name for sat in SATURATION_TABLE)
assert all(sat.code == k for k, sat in enumerate(SATURATION_TABLE))


def linear_coefficients(creep: CreepParameters, radius) -> tuple[np.ndarray, np.ndarray,
                                                                 np.ndarray]:
    """Longitudinal and lateral creep coefficients per unit load, and their load exponent.

    Every law of :data:`CREEP_LAW_TABLE` has the form ``K_x = c_x Q^p``, ``K_y = c_y Q^p``
    with ``Q`` the tread load [N]: paper, Eq. (18), ``c_x = c_y = gamma sqrt(1e3 r)``,
    ``p = 1/2``; kalker ``c = reduction G (a b)|_{Q = 1 N} C``, ``p = 2/3`` (Hertz).

    Parameters
    ----------
    creep : the laws of ``n`` cases
    radius : rolling radius per case and wheelset, ``(n, nws)`` [m]

    Returns
    -------
    c_x, c_y : ``(n, nws)`` [N^(1-p)]; p : ``(n, 1)``
    """
    radius = np.asarray(radius, float)
    n, nws = radius.shape
    c_x = np.empty((n, nws))
    c_y = np.empty((n, nws))
    p = np.empty((n, 1))
    memo: dict = {}
    for i in range(n):
        law = CREEP_LAW_TABLE[int(creep.law[i])]
        p[i] = law.load_exponent
        c_x[i], c_y[i] = law.coefficients(creep, i, radius[i], memo)
    return c_x, c_y, p


def saturation_factor(linear_force, normal_force, friction, mode):
    """Factor on the linear creep force vector that limits it by friction.

    ``linear_force`` ``|F_lin|`` [N], ``normal_force`` N [N], ``friction`` mu, ``mode`` a code
    into :data:`SATURATIONS` (arrays broadcast). With ``u = |F_lin| / (mu N)``:

    - none: 1;
    - shen-hedrick-elkins: ``F = mu N (u - u^2/3 + u^3/27)`` for ``u < 3``, else ``mu N``;
    - polach: ``F = (2 mu N / pi) (eps / (1 + eps^2) + arctan eps)``, ``eps = pi u / 4``
      (Polach's gradient ``eps = pi G a b C s / (4 mu N)`` with ``G a b C s = |F_lin|``).

    Both limits keep the slope at zero creep (factor -> 1) and never exceed ``mu N``. A wheel
    without load (N <= 0) has no creep force: factor 0.
    """
    from railforce.contact.wheel import saturation_array  # compiled: the solver's law

    return saturation_array(linear_force, normal_force, friction, mode)


def creep_law_summary(contact, radius: float, static_load: float) -> dict:
    """What the creep law of a case is, with its numbers at the static wheel load.

    ``contact`` is a case's ``contact`` section, ``radius`` the rolling radius [m],
    ``static_load`` the mean static wheel load [N]. The summary.json block ``contact``.
    """
    law = CREEP_LAW_TABLE[CREEP_LAWS.index(contact.creep_law)]
    out = {"creep_law": contact.creep_law, "saturation": contact.saturation,
           "friction_tread": contact.friction_tread, "static_wheel_load_kN": static_load / 1e3,
           "spin_creep": "not modelled", "equation": law.equation}
    out.update(law.summary(contact, radius, static_load))
    from railforce.contact.profiles import chosen_profiles
    from railforce.contact.tables import contact_model

    out["contact_model"] = contact_model(contact)
    chosen = chosen_profiles(contact)
    if chosen is not None:
        out["profiles"] = {**chosen, "friction_flange": contact.friction_flange}
        out["spin_creep"] = ("at the flange (FASTSIM), not on the tread"
                             if chosen["flange_creep"] == "fastsim" else "not modelled")
        if contact.creep_law == "kalker":
            out["note"] = (
                "profile contact: Kalker's coefficients are computed at each contact point "
                "from the profiles' curvatures (docs/model.md 4.2); the ellipse above is of "
                "the case's contact.hertz inputs, which the profile contact does not use")
    return out
