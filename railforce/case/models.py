"""Strict pydantic models of vehicle files and case files (``docs/case-format.md``).

Every model forbids unknown keys and is frozen; every field has a description with its unit
and bounds. Dimensional values are read from quantity strings (:mod:`railforce.case.units`)
and stored as SI floats: after validation ``case.speed`` is in m/s, ``case.track.gauge`` in m,
``vehicle.bodies["body"].mass.value`` in kg, angles in rad.

Cross-field checks (a connection names a body that exists, ...) raise :class:`FieldProblems`,
which keeps one field path per problem so that the loader can name each line.

The models are plain data: loading files, presets and overrides is :mod:`railforce.case.loader`.
"""

from __future__ import annotations

import hashlib
import json
import math
from typing import Annotated, Any, ClassVar, Literal, Union

from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    PrivateAttr,
    ValidationInfo,
    model_validator,
)
from pydantic.json_schema import SkipJsonSchema
from pydantic_core import PydanticCustomError, PydanticUndefined

from railforce.case.units import (
    QUANTITY_TYPES,
    SI_CONTEXT,
    SI_UNIT,
    Angle,
    Damping,
    Frequency,
    Length,
    Mass,
    Number,
    Pressure,
    QuantityError,
    Speed,
    Stiffness,
    Time,
    accepted_units,
    describe_input,
    format_quantity,
    parse_quantity,
)
from railforce.contact.creep import CREEP_LAWS, SATURATIONS  # the tables of laws

__all__ = [
    "Body", "Case", "Connection", "Contact", "ContactProfiles", "Criteria", "ElementType",
    "Eq20Inputs",
    "FieldProblems",
    "FlangeClearance", "Inertia3", "Irregularity", "Output", "Param", "Point", "Position",
    "ResolvedCase", "Sinusoid", "SolverSettings", "Track", "Vehicle", "VehicleRef", "Wheel",
    "case_json_schema", "case_sha256", "param_of", "vehicle_json_schema",
]

Status = Literal["paper", "assumed", "identified", "measured", "standard", "override"]
BodyKind = Literal["carbody", "frame", "wheelset"]


class FieldProblems(ValueError):
    """Problems found by a cross-field check, each with the field path it concerns.

    ``items`` is a list of ``(path, message)``, ``path`` a tuple of keys and indices relative
    to the model that raised it.
    """

    def __init__(self, items: list[tuple[tuple[str | int, ...], str]]):
        self.items = items
        super().__init__("; ".join(
            f"{'.'.join(map(str, p)) or '(top level)'}: {m}" for p, m in items))


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)


# -- small types ---------------------------------------------------------------------------

def _not_blank(value: str) -> str:
    if not value.strip():
        raise PydanticCustomError("rf_blank", "must not be empty or blank")
    return value


def _text(max_length: int):
    """A string of 1..max_length characters that is not only white space."""
    return Annotated[str, Field(min_length=1, max_length=max_length),
                     AfterValidator(_not_blank)]


def _identifier(value: str) -> str:
    ok = (0 < len(value) <= 40 and value[0].isascii() and value[0].islower()
          and all(c.isascii() and (c.islower() or c.isdigit() or c == "_") for c in value))
    if not ok:
        raise PydanticCustomError(
            "rf_identifier", "{msg}",
            {"msg": f"'{value}' is not a valid name: use at most 40 lower-case letters, "
                    "digits and '_', starting with a letter"})
    return value


#: A name of a body or element type: ``[a-z][a-z0-9_]*``, at most 40 characters.
Identifier = Annotated[str, AfterValidator(_identifier),
                       Field(json_schema_extra={"pattern": "^[a-z][a-z0-9_]{0,39}$"})]
Title = _text(200)
SourceText = _text(1000)
PresetText = _text(500)


def _range_text(kind: str, unit: str, gt, ge, lt, le) -> str:
    def fmt(v: float) -> str:
        return f"{v:.6g}" if kind == "dimensionless" else format_quantity(v, unit, kind)

    low = f"{fmt(gt)} < " if gt is not None else f"{fmt(ge)} <= " if ge is not None else ""
    high = f" < {fmt(lt)}" if lt is not None else f" <= {fmt(le)}" if le is not None else ""
    return f" Range: {low}value{high}." if low or high else ""


def qfield(description: str, kind: str, *, unit: str | None = None,
           default: Any = PydanticUndefined, default_text: str | None = None,
           gt: float | None = None, ge: float | None = None,
           lt: float | None = None, le: float | None = None) -> Any:
    """A ``Field`` for a quantity of ``kind`` with bounds in SI.

    The description gets the accepted units, the range and the default, written in ``unit``
    (default: the SI unit), so that the schema and the error messages say the same thing as
    the bounds that are enforced.
    """
    unit = unit or SI_UNIT.get(kind, "")
    text = description.rstrip(".") + "."
    if kind == "dimensionless":
        text += " A plain number [-]."
    else:
        text += f" A quantity string [{accepted_units(kind)}]."
    text += _range_text(kind, unit, gt, ge, lt, le)
    extra = None
    if default_text is not None:
        text += f" Default: {default_text}."
    elif default is not PydanticUndefined and default is not None:
        shown = f"{default:.6g}" if kind == "dimensionless" else format_quantity(
            default, unit, kind)
        text += f" Default: {shown}."
        if kind != "dimensionless":
            # the schema's default as a case file writes it (the field takes quantity
            # strings; the SI float pydantic would show fails the field's own pattern)
            extra = {"default": shown}
    return Field(default, description=text, gt=gt, ge=ge, lt=lt, le=le,
                 json_schema_extra=extra)


# -- parameters with provenance ------------------------------------------------------------

class Param(_Strict):
    """A vehicle parameter with its provenance: ``{value, status, source}``.

    Use a subclass made by :func:`param_of`, which fixes the kind and the bounds of ``value``.

    Attributes
    ----------
    value
        The value in SI (see :data:`railforce.case.units.SI_UNIT` for the kind).
    written
        The value as written in the file, e.g. ``"39.65 t"`` (filled in by railforce).
    status
        ``paper``, ``assumed``, ``identified``, ``measured``, ``standard`` or ``override``.
    source
        Where the value comes from, or why it was assumed.
    """

    kind: ClassVar[str] = "dimensionless"

    value: float
    written: SkipJsonSchema[str] = Field(
        description="The value as written in the file (filled in by railforce).")
    status: Status = Field(description=(
        "Provenance: paper (from the reference article), assumed (typical value; the source "
        "gives the reason), identified (fitted; the source names the target), measured, "
        "standard, override (set by a case file)."))
    source: SourceText = Field(description=(
        "Where the value comes from (article section, standard, measurement) or why it was "
        "assumed; 1-1000 characters."))
    # a plausible range for 'railforce uncertainty' (docs/uncertainty.md), checked there with
    # its file and line; not part of the resolved vehicle (no dump, no case hash)
    range: dict[str, Any] | None = Field(None, exclude=True, description=(
        "A plausible range or distribution of the value with its reason, for 'railforce "
        "uncertainty': {uniform: {from, to}} | {normal: {mean, sd}} | {lognormal: {median, "
        "factor}} | {discrete: [...]}, and reason (docs/uncertainty.md)."))

    @model_validator(mode="before")
    @classmethod
    def _record_written(cls, data: Any, info: ValidationInfo) -> Any:
        if not isinstance(data, dict):
            return data
        if "written" in data:
            if not (info.context or {}).get("railforce_si"):
                raise PydanticCustomError(
                    "rf_written", "'written' is filled in by railforce: give only value, "
                                  "status and source")
            return data
        return {**data, "written": as_written(data.get("value"))}

    @model_validator(mode="after")
    def _check_written(self, info: ValidationInfo) -> Param:
        # Read back from a dump (SI context): value and written must agree.
        if (info.context or {}).get("railforce_si"):
            try:
                again = (float(self.written) if self.kind == "dimensionless"
                         else parse_quantity(self.written, self.kind))
            except (ValueError, QuantityError):
                again = math.nan
            if not math.isclose(again, self.value, rel_tol=1e-12, abs_tol=1e-300):
                raise PydanticCustomError(
                    "rf_written", "{msg}",
                    {"msg": f"value {self.value!r} disagrees with written '{self.written}'"})
        return self


def as_written(value: Any) -> str:
    """A parameter value as it was written, for ``Param.written`` and override sources."""
    if isinstance(value, str):
        return value.strip()
    if isinstance(value, int | float) and not isinstance(value, bool):
        return repr(value)
    return describe_input(value)


_PARAM_TYPES: dict[tuple, type[Param]] = {}


def param_of(kind: str, *, name: str | None = None, unit: str | None = None,
             gt: float | None = None, ge: float | None = None, lt: float | None = None,
             le: float | None = None) -> type[Param]:
    """A :class:`Param` model whose ``value`` is a quantity of ``kind`` within SI bounds.

    ``param_of("mass", gt=0)`` refuses ``"6 mm"`` and ``"0 t"``. ``kind`` is a key of
    :data:`railforce.case.units.KINDS` or ``"dimensionless"`` (then the value is a plain
    number). ``name`` names the model in the JSON schema (default from kind and bounds);
    ``unit`` is the unit the bounds are shown in. The same arguments give the same class.
    """
    if name is None:
        bounds = "".join(f"_{op}{v:g}" for op, v in (("gt", gt), ("ge", ge), ("lt", lt),
                                                      ("le", le)) if v is not None)
        name = "".join(w.title() for w in kind.split("_")) + "Param" + bounds.replace(
            ".", "p").replace("-", "m").replace("+", "")
    key = (kind, name, gt, ge, lt, le)
    if key in _PARAM_TYPES:
        return _PARAM_TYPES[key]
    value_field = qfield("The value", kind, unit=unit, gt=gt, ge=ge, lt=lt, le=le)
    from pydantic import create_model

    cls = create_model(
        name, __base__=Param, __module__=__name__,
        __doc__=f"A parameter with provenance whose value is {kind}.",
        value=(Annotated[QUANTITY_TYPES[kind], value_field], ...))
    cls.kind = kind
    _PARAM_TYPES[key] = cls
    return cls


_DEG = math.pi / 180.0
MassParam = param_of("mass", name="MassParam", unit="t", gt=0.0, le=500e3)
InertiaParam = param_of("inertia", name="InertiaParam", unit="t m2", gt=0.0, le=1e8)
CoordinateParam = param_of("length", name="CoordinateParam", ge=-50.0, le=50.0)
HeightParam = param_of("length", name="HeightParam", ge=0.0, le=10.0)
StiffnessParam = param_of("stiffness", name="StiffnessParam", unit="kN/m", ge=0.0, le=1e10)
DampingParam = param_of("damping", name="DampingParam", unit="kN s/m", ge=0.0, le=1e8)
RotStiffnessParam = param_of("rotational_stiffness", name="RotStiffnessParam",
                             unit="kN m/rad", ge=0.0, le=1e10)
RotDampingParam = param_of("rotational_damping", name="RotDampingParam",
                           unit="kN m s/rad", ge=0.0, le=1e8)
WheelLengthParam = param_of("length", name="WheelLengthParam", gt=0.0, le=1.5)
FlangeHeightParam = param_of("length", name="FlangeHeightParam", unit="mm", gt=0.0, le=0.1)
ConicityParam = param_of("dimensionless", name="ConicityParam", ge=0.0, le=2.0)
FlangeAngleParam = param_of("angle", name="FlangeAngleParam", unit="deg",
                            gt=30 * _DEG, lt=89 * _DEG)


# -- vehicle -------------------------------------------------------------------------------

class Inertia3(_Strict):
    """Moments of inertia about axes through the centre of gravity [kg m^2]."""

    x: InertiaParam = Field(description="Roll inertia J_x [kg m2], > 0.")
    y: InertiaParam | None = Field(None, description=(
        "Pitch inertia J_y [kg m2], > 0. Required for a carbody or frame; a wheelset may omit "
        "it (not used: the axle boxes do not turn with the wheel)."))
    z: InertiaParam = Field(description="Yaw inertia J_z [kg m2], > 0.")


class Position(_Strict):
    """Centre of gravity of a body in car coordinates (y = 0)."""

    x: CoordinateParam = Field(description="Along the car, forward positive [m], -50..50 m.")
    z: HeightParam = Field(description="Height above the top of rail [m], 0..10 m.")


class Body(_Strict):
    """A rigid body: car body, bogie frame or wheelset."""

    kind: BodyKind = Field(description="carbody, frame (bogie frame) or wheelset.")
    mass: MassParam = Field(description="Mass [kg], > 0 (at most 500 t).")
    inertia: Inertia3 = Field(description="Moments of inertia about the centre of gravity.")
    position: Position = Field(description="Centre of gravity: x along the car, z above "
                                           "top of rail.")

    @model_validator(mode="after")
    def _check_inertia(self) -> Body:
        if self.kind != "wheelset" and self.inertia.y is None:
            raise FieldProblems([(("inertia", "y"),
                                  f"required for a {self.kind} (only a wheelset may omit it)")])
        return self


class _XYZ(_Strict):
    """Per-axis components in track axes; an absent component is 0."""

    def si(self) -> tuple[float, float, float]:
        """The (x, y, z) components in SI, 0.0 for an absent one."""
        return tuple(0.0 if p is None else p.value
                     for p in (self.x, self.y, self.z))  # type: ignore[attr-defined]


def _xyz_of(param: type[Param], name: str, what: str, unit: str) -> type[_XYZ]:
    from pydantic import create_model

    def axis(a: str, meaning: str):
        return (param | None, Field(None, description=(
            f"{what} along/about {a} ({meaning}) [{unit}], >= 0; absent means 0.")))

    return create_model(name, __base__=_XYZ, __module__=__name__,
                        __doc__=f"{what} per axis; an absent component is 0.",
                        x=axis("x", "longitudinal"), y=axis("y", "lateral"),
                        z=axis("z", "vertical"))


StiffnessXYZ = _xyz_of(StiffnessParam, "StiffnessXYZ", "Stiffness", "N/m")
DampingXYZ = _xyz_of(DampingParam, "DampingXYZ", "Damping", "N s/m")
RotStiffnessXYZ = _xyz_of(RotStiffnessParam, "RotStiffnessXYZ", "Rotational stiffness",
                          "N m/rad")
RotDampingXYZ = _xyz_of(RotDampingParam, "RotDampingXYZ", "Rotational damping", "N m s/rad")


class ElementType(_Strict):
    """A linear spring-damper, per axis in track axes; connections place instances of it."""

    stiffness: StiffnessXYZ = Field(default_factory=StiffnessXYZ, description=(
        "Translational stiffness per axis [N/m]; absent components are 0."))
    damping: DampingXYZ = Field(default_factory=DampingXYZ, description=(
        "Translational (viscous) damping per axis [N s/m]; absent components are 0."))
    rotational_stiffness: RotStiffnessXYZ = Field(default_factory=RotStiffnessXYZ, description=(
        "Rotational stiffness per axis [N m/rad], e.g. an anti-roll bar about x; absent 0."))
    rotational_damping: RotDampingXYZ = Field(default_factory=RotDampingXYZ, description=(
        "Rotational damping per axis [N m s/rad]; absent components are 0."))

    def is_zero(self) -> bool:
        """True if every component is 0 or absent (the element would do nothing)."""
        return not any(any(v != 0.0 for v in part.si()) for part in (
            self.stiffness, self.damping, self.rotational_stiffness, self.rotational_damping))


class Point(_Strict):
    """An attachment point in car coordinates [m]."""

    x: CoordinateParam = Field(description="Along the car, forward positive [m], -50..50 m.")
    y: CoordinateParam = Field(description="Lateral, to the left positive [m], -50..50 m.")
    z: HeightParam = Field(description="Height above the top of rail [m], 0..10 m.")


class Connection(_Strict):
    """An instance of an element type between two bodies."""

    type: Identifier = Field(description="Name of the element type (a key of element_types).")
    bodies: Annotated[tuple[Identifier, Identifier], Field(strict=False)] = Field(
        description=("[upper, lower]: two different bodies, the upper one first (carbody "
                     "above frame above wheelset). The element force acts on the second body "
                     "as -k (u_second - u_first)."))
    at: Point = Field(description="Attachment point in car coordinates.")
    mirror_y: bool = Field(True, description=(
        "If true (default), a second identical element is placed at -y."))


class Wheel(_Strict):
    """Wheel and wheel-rail contact geometry (the same for every wheel)."""

    radius: WheelLengthParam = Field(description="Nominal rolling radius r0 [m], 0 < r0 <= 1.5 m.")
    contact_half_distance: WheelLengthParam = Field(description=(
        "S (l0): half the distance between the contact points of a wheelset [m], "
        "0 < S <= 1.5 m."))
    tread_conicity: ConicityParam = Field(description=(
        "Conicity n_2 inside the flange clearance [-], 0..2."))
    flange_conicity: ConicityParam = Field(description=(
        "Conicity n_1 beyond the clearance, Eq. (14)-(17) [-], 0..2."))
    flange_angle: FlangeAngleParam = Field(description=(
        "Flange angle gamma_1 from the horizontal [rad], 30 deg < gamma_1 < 89 deg."))
    flange_height: FlangeHeightParam = Field(description="Flange height [m], 0 < h <= 100 mm.")

    @model_validator(mode="after")
    def _check_load_loop(self) -> Wheel:
        # the loads carry the roll moment r0 sum(Y), whose normal components grow with them by
        # tan(delta): at a loop gain r0 tan(delta) / S of 1 or more they have no common
        # solution (docs/model.md, "Wheel loads")
        name = max(("tread_conicity", "flange_conicity"), key=lambda f: getattr(self, f).value)
        gain = self.radius.value * getattr(self, name).value / self.contact_half_distance.value
        if gain >= 1.0:
            raise FieldProblems([((name,), f"radius x {name} / contact_half_distance is "
                                  f"{gain:.3g}; it must be below 1, or the wheel loads and "
                                  "the lateral forces have no common solution")])
        return self


_KIND_RANK = {"carbody": 0, "frame": 1, "wheelset": 2}


class Vehicle(_Strict):
    """A vehicle as data: bodies, element types, connections and the wheel."""

    name: Title = Field(description="Name of the vehicle, free text (1-200 characters).")
    description: str = Field("", max_length=20_000,
                             description="Free text: what the vehicle is, where its data is from.")
    bodies: dict[Identifier, Body] = Field(min_length=1, max_length=100, description=(
        "Name -> body. Names are identifiers [a-z][a-z0-9_]*. At least one carbody and one "
        "wheelset; every body takes part in a connection; a wheelset in one bogie frame at "
        "most."))
    element_types: dict[Identifier, ElementType] = Field(min_length=1, max_length=100,
                                                         description=(
        "Name -> linear spring-damper type; at least one non-zero component each."))
    connections: list[Connection] = Field(min_length=1, max_length=1000, description=(
        "Elements between bodies. A wheelset is connected to one bogie frame at most."))
    wheel: Wheel = Field(description="Wheel and contact geometry.")

    @model_validator(mode="after")
    def _check_topology(self) -> Vehicle:
        problems: list[tuple[tuple[str | int, ...], str]] = []
        kinds = {name: body.kind for name, body in self.bodies.items()}
        for needed in ("carbody", "wheelset"):
            if needed not in kinds.values():
                problems.append((("bodies",), f"there must be at least one body of kind "
                                              f"{needed}"))
        frames_of: dict[str, set[str]] = {n: set() for n, k in kinds.items() if k == "wheelset"}
        connected: set[str] = set()
        names_ok = True   # the checks of the whole topology need every name to exist
        for i, conn in enumerate(self.connections):
            if conn.type not in self.element_types:
                problems.append((("connections", i, "type"),
                                 f"unknown element type '{conn.type}'; defined: "
                                 f"{', '.join(self.element_types)}"))
            missing = [j for j, b in enumerate(conn.bodies) if b not in kinds]
            for j in missing:
                problems.append((("connections", i, "bodies", j),
                                 f"unknown body '{conn.bodies[j]}'; defined: "
                                 f"{', '.join(kinds)}"))
            if missing:
                names_ok = False
                continue
            upper, lower = conn.bodies
            if upper == lower:
                problems.append((("connections", i, "bodies"),
                                 f"connects '{upper}' to itself: the two bodies must differ"))
                continue
            connected.update(conn.bodies)
            if _KIND_RANK[kinds[upper]] > _KIND_RANK[kinds[lower]]:
                problems.append((("connections", i, "bodies"),
                                 f"list the upper body first: [{lower}, {upper}] (a "
                                 f"{kinds[lower]} is above a {kinds[upper]})"))
            for ws, other in ((upper, lower), (lower, upper)):
                if kinds[ws] == "wheelset" and kinds[other] == "frame":
                    frames_of[ws].add(other)
            if conn.mirror_y and conn.at.y.value == 0.0:
                problems.append((("connections", i, "at", "y"),
                                 "y is 0 with mirror_y: true, so the mirrored element would "
                                 "coincide with this one; set mirror_y: false for a single "
                                 "central element"))
        for ws, frames in frames_of.items() if names_ok else ():
            # none is allowed: a two-axle vehicle has its wheelsets under the car body
            if len(frames) > 1:
                problems.append((("bodies", ws),
                                 f"wheelset '{ws}' is connected to {len(frames)} bogie frames"
                                 f" ({', '.join(sorted(frames))}); it can belong to one at "
                                 "most"))
        for name in kinds if names_ok else ():
            if name not in connected:
                problems.append((("bodies", name),
                                 f"body '{name}' is not connected to anything"))
        for name, element in self.element_types.items():
            if element.is_zero():
                problems.append((("element_types", name),
                                 "every stiffness and damping component is 0 or absent: "
                                 "the element would do nothing"))
        if problems:
            raise FieldProblems(problems)
        return self

    def bodies_of_kind(self, kind: BodyKind) -> list[str]:
        """Names of the bodies of a kind, in file order."""
        return [name for name, body in self.bodies.items() if body.kind == kind]

    @property
    def wheelsets(self) -> list[str]:
        """Wheelset names in running order: the largest x (the leading one) first."""
        names = self.bodies_of_kind("wheelset")
        return sorted(names, key=lambda n: -self.bodies[n].position.x.value)

    def frame_of(self, wheelset: str) -> str | None:
        """The bogie frame a wheelset is connected to, or None if it hangs directly from a
        car body (a two-axle vehicle)."""
        if self.bodies[wheelset].kind != "wheelset":
            raise ValueError(f"'{wheelset}' is a {self.bodies[wheelset].kind}, not a wheelset")
        for conn in self.connections:
            if wheelset in conn.bodies:
                other = conn.bodies[1] if conn.bodies[0] == wheelset else conn.bodies[0]
                if self.bodies[other].kind == "frame":
                    return other
        return None

    def wheelsets_of(self, frame: str) -> list[str]:
        """The wheelsets of a bogie frame, in running order (largest x first)."""
        return [ws for ws in self.wheelsets if self.frame_of(ws) == frame]


# -- case ----------------------------------------------------------------------------------

def _check_override_value(value: Any) -> Any:
    if isinstance(value, str) or (isinstance(value, int | float)
                                  and not isinstance(value, bool)):
        return value
    raise PydanticCustomError("rf_override", "{msg}", {
        "msg": f"expected a quantity string or a plain number, got {describe_input(value)}"})


OverrideValue = Annotated[str | float, BeforeValidator(_check_override_value)]


class VehicleRef(_Strict):
    """Which vehicle a case runs, and the parameters it changes."""

    preset: PresetText = Field(description=(
        "A preset name in configs/vehicles/ (e.g. dpkr2), or a path to a vehicle file "
        "(containing '/' or ending in .yaml) relative to the case file's folder, inside it."))
    overrides: dict[str, OverrideValue] = Field(default_factory=dict, max_length=1000,
                                                description=(
        "Dotted path of a vehicle parameter -> new value (quantity string, or number for a "
        "dimensionless one), e.g. element_types.primary.stiffness.y: '1500 kN/m'. The "
        "parameter gets status override."))


class Sinusoid(_Strict):
    """A sinusoidal irregularity, Eq. (4), (5): eta(s) = w(s) H sin(2 pi (s - start) / L + phase),
    w the raised-cosine window of fade_in (and of length, if given)."""

    type: Literal["sinusoid"] = Field(description="The kind of irregularity: sinusoid.")
    plane: Literal["lateral", "vertical"] = Field(description=(
        "lateral (alignment, eta_hor) or vertical (level, eta_ver)."))
    rail: Literal["left", "right", "both"] = Field(description=(
        "Which rail is displaced: left, right, or both (the same displacement on both)."))
    amplitude: Length = qfield("Amplitude H", "length", unit="mm", ge=0.0, le=0.1)
    wavelength: Length = qfield("Wavelength L", "length", unit="m", ge=0.5, le=1000.0)
    phase: Angle = qfield("Phase at s = start", "angle", unit="deg", default=0.0,
                          ge=-2 * math.pi, le=2 * math.pi)
    start: Length = qfield("Track position s where it begins; the leading wheelset starts "
                           "at s = 0", "length", unit="m", default=0.0, ge=0.0, le=100e3)
    fade_in: Length = qfield("Length of the raised-cosine run-in from start (0: full "
                             "amplitude at once); with length, also of the run-out",
                             "length", unit="m", default=None, default_text="one wavelength",
                             ge=0.0, le=100e3)
    length: Length | None = qfield("Full amplitude until s = start + length, then a "
                                   "raised-cosine run-out over fade_in; the run-in is part of "
                                   "length (length >= fade_in); absent: no end", "length",
                                   unit="m", default=None, default_text="none (no end)",
                                   gt=0.0, le=100e3)

    @model_validator(mode="before")
    @classmethod
    def _default_fade_in(cls, data: Any) -> Any:
        if isinstance(data, dict) and data.get("fade_in") is None and "wavelength" in data:
            return {**data, "fade_in": data["wavelength"]}
        return data

    @model_validator(mode="after")
    def _check_length(self) -> Sinusoid:
        if self.length is not None and self.length < self.fade_in:
            raise FieldProblems([(("length",),
                                  f"length {self.length:.6g} m is shorter than the run-in "
                                  f"fade_in {self.fade_in:.6g} m")])
        return self


class Defect(_Strict):
    """An isolated defect (railforce.track.defects): kink, cusp, cosine dip or bump, twist over
    a base, local gauge narrowing or widening. It spans position +- length / 2."""

    type: Literal["defect"] = Field(description="The kind of irregularity: defect.")
    shape: Literal["kink", "cusp", "cosine", "twist", "gauge"] = Field(description=(
        "kink: angular misalignment (a triangle with rounded corners); cusp: pointed, concave "
        "flanks; cosine: raised-cosine dip or bump (with a plateau if base < length / 2); "
        "twist: cross-level change over base; gauge: local gauge change."))
    plane: Literal["lateral", "vertical"] | None = Field(None, description=(
        "lateral (alignment) or vertical (level); required for kink, cusp and cosine. A twist "
        "is vertical and a gauge change lateral (may be written, must then agree)."))
    rail: Literal["left", "right", "both"] = Field("both", description=(
        "Which rail moves. kink, cusp, cosine: left, right or both (alike). twist, gauge: both "
        "(each rail half the amplitude, opposite ways) or one rail the whole amplitude. "
        "Default both."))
    amplitude: Length = qfield(
        "Signed size of the defect. kink, cusp, cosine: displacement of the rail(s) at the "
        "peak, + left (lateral) or up (vertical), so a dip is negative; twist: change of "
        "cross-level z_L - z_R; gauge: change of gauge, + wider, - narrower", "length",
        unit="mm", ge=-0.1, le=0.1)
    length: Length = qfield("Total length over which the defect is not zero", "length",
                            unit="m", ge=0.5, le=1000.0)
    position: Length = qfield("Track position s of the centre (the peak) of the defect; "
                              "position - length / 2 must be >= 0 (ahead of the vehicle)",
                              "length", unit="m", ge=0.0, le=100e3)
    base: Length | None = qfield(
        "cosine, gauge, twist: length of each raised-cosine ramp; the plateau between them is "
        "length - 2 base. Required for a twist (its base); for cosine and gauge the default "
        "length / 2 gives a plain cosine bump", "length", unit="m", default=None,
        default_text="length / 2 (cosine, gauge); required (twist)", gt=0.0, le=500.0)
    rounding: Length | None = qfield(
        "kink, cusp: length of the moving average that rounds the corners (the apex, and the "
        "ends of a kink)", "length", unit="m", default=None,
        default_text="the smaller of 0.5 m and length / 2", ge=0.2, le=500.0)

    @model_validator(mode="after")
    def _check_shape(self) -> Defect:
        problems: list[tuple[tuple[str | int, ...], str]] = []
        update: dict[str, Any] = {}
        implied = {"twist": "vertical", "gauge": "lateral"}.get(self.shape)
        if implied is None and self.plane is None:
            problems.append((("plane",), f"required for a {self.shape}: lateral or vertical"))
        elif implied is not None:
            if self.plane not in (None, implied):
                problems.append((("plane",), f"a {self.shape} is {implied}, got {self.plane}"))
            update["plane"] = implied
        half = 0.5 * self.length
        if self.shape in ("kink", "cusp"):
            if self.base is not None:
                problems.append((("base",), f"a {self.shape} has no base (rounding rounds its "
                                            "corners)"))
            rounding = min(0.5, half) if self.rounding is None else self.rounding
            if rounding > half * (1 + 1e-12) or rounding < 0.2:
                problems.append((("rounding",), (
                    f"rounding {rounding:.6g} m must be between 0.2 m and length / 2 = "
                    f"{half:.6g} m")))
            update["rounding"] = rounding
        else:
            if self.rounding is not None:
                problems.append((("rounding",), f"a {self.shape} has no rounding (only kink "
                                                "and cusp)"))
            if self.base is None and self.shape == "twist":
                problems.append((("base",), "required for a twist: the length over which the "
                                            "cross-level changes by the amplitude"))
            base = half if self.base is None else self.base
            if base > half * (1 + 1e-12):
                problems.append((("base",), f"base {base:.6g} m is more than length / 2 = "
                                            f"{half:.6g} m"))
            update["base"] = base
        if self.position - half < -1e-9:
            problems.append((("position",), (
                f"the defect begins at {self.position - half:.6g} m (position - length / 2), "
                "behind the leading wheelset's start at s = 0: move it ahead")))
        if problems:
            raise FieldProblems(problems)
        return self.model_copy(update=update)


class RandomTrack(_Strict):
    """Random track synthesised from a PSD (railforce.track.psd): FRA class or ERRI B176, in a
    wavelength band, reproducible from its seed. Spans start .. start + length."""

    type: Literal["psd"] = Field(description="The kind of irregularity: psd.")
    spectrum: Literal["fra", "erri"] = Field(description=(
        "fra: US FRA track classes 1-6 (fra_class); erri: ERRI/ORE B176 low or high "
        "disturbance (erri_disturbance)."))
    fra_class: int | None = Field(None, ge=1, le=6, description=(
        "FRA track class 1..6 (6 the best track); with spectrum fra only."))
    erri_disturbance: Literal["low", "high"] | None = Field(None, description=(
        "ERRI B176 spectrum: low or high disturbance; with spectrum erri only."))
    components: list[Literal["alignment", "level", "cross_level", "gauge"]] = Field(
        default_factory=lambda: ["alignment", "level", "cross_level", "gauge"], min_length=1,
        max_length=4, description=(
            "Which independent components to synthesise: alignment and level of the track "
            "centre line, cross_level (left minus right height), gauge (deviation). Default "
            "all four."))
    shortest_wavelength: Length = qfield("Shortest wavelength of the band", "length",
                                         unit="m", ge=1.0, le=1000.0)
    longest_wavelength: Length = qfield("Longest wavelength of the band", "length", unit="m",
                                        ge=1.0, le=1000.0)
    seed: int = Field(ge=0, le=2**32 - 1, description=(
        "Seed of the random phases, 0..4294967295: the same seed gives the same track."))
    start: Length = qfield("Track position s where the random track begins", "length",
                           unit="m", default=0.0, ge=0.0, le=100e3)
    length: Length = qfield("Length of the stretch of random track; at least the longest "
                            "wavelength and twice fade_in", "length", unit="m", gt=0.0,
                            le=100e3)
    fade_in: Length = qfield("Raised-cosine run-in from start, and run-out at the end",
                             "length", unit="m", default=20.0, ge=1.0, le=50e3)

    @model_validator(mode="after")
    def _check_spectrum(self) -> RandomTrack:
        problems: list[tuple[tuple[str | int, ...], str]] = []
        if self.spectrum == "fra":
            if self.fra_class is None:
                problems.append((("fra_class",), "required with spectrum fra: 1..6"))
            if self.erri_disturbance is not None:
                problems.append((("erri_disturbance",), "only with spectrum erri"))
        else:
            if self.erri_disturbance is None:
                problems.append((("erri_disturbance",), "required with spectrum erri: low or "
                                                        "high"))
            if self.fra_class is not None:
                problems.append((("fra_class",), "only with spectrum fra"))
        if len(set(self.components)) != len(self.components):
            problems.append((("components",), "a component is listed twice"))
        if self.shortest_wavelength >= self.longest_wavelength:
            problems.append((("longest_wavelength",), (
                f"must be longer than shortest_wavelength ({self.shortest_wavelength:.6g} m)")))
        need = max(self.longest_wavelength, 2.0 * self.fade_in)
        if self.length < need * (1 - 1e-12):
            problems.append((("length",), (
                f"length {self.length:.6g} m is shorter than {need:.6g} m (the longest "
                "wavelength, and the run-in plus run-out 2 fade_in)")))
        if problems:
            raise FieldProblems(problems)
        return self


def _column_field(meaning: str):
    return Field(None, min_length=1, max_length=200, description=(
        f"Header name of the column with {meaning}."))


class MeasuredColumns(_Strict):
    """Which column of the file holds what: column key -> header name (railforce.track
    .measured). Lateral: alignment_left and alignment_right, or alignment and/or gauge;
    vertical: level_left and level_right, or level and/or cross_level."""

    distance: str = Field(min_length=1, max_length=200, description=(
        "Header name of the distance column (increasing strictly)."))
    alignment_left: str | None = _column_field("the lateral position of the left rail, + left")
    alignment_right: str | None = _column_field(
        "the lateral position of the right rail, + left")
    alignment: str | None = _column_field("the lateral position of the track centre line")
    gauge: str | None = _column_field("the gauge minus its nominal value, + wider")
    level_left: str | None = _column_field("the vertical position of the left rail, + up")
    level_right: str | None = _column_field("the vertical position of the right rail, + up")
    level: str | None = _column_field("the vertical position of the track centre line")
    cross_level: str | None = _column_field(
        "the height of the left rail minus the right one, + left high")


_UNIT_DESCRIPTION = "Length unit of the values of that column: m, cm, mm or km."
LengthUnit = Literal["m", "cm", "mm", "km"]


class MeasuredUnits(_Strict):
    """The length unit of each mapped column (required for each, and only for those)."""

    distance: LengthUnit | None = Field(None, description=_UNIT_DESCRIPTION)
    alignment_left: LengthUnit | None = Field(None, description=_UNIT_DESCRIPTION)
    alignment_right: LengthUnit | None = Field(None, description=_UNIT_DESCRIPTION)
    alignment: LengthUnit | None = Field(None, description=_UNIT_DESCRIPTION)
    gauge: LengthUnit | None = Field(None, description=_UNIT_DESCRIPTION)
    level_left: LengthUnit | None = Field(None, description=_UNIT_DESCRIPTION)
    level_right: LengthUnit | None = Field(None, description=_UNIT_DESCRIPTION)
    level: LengthUnit | None = Field(None, description=_UNIT_DESCRIPTION)
    cross_level: LengthUnit | None = Field(None, description=_UNIT_DESCRIPTION)


class MeasuredSamples(_Strict):
    """The measured file as read at load (filled in by railforce; SI)."""

    sha256: str = Field(description="SHA-256 of the file's bytes.")
    rows: int = Field(description="Number of data rows.")
    distance: list[float] = Field(description="Distance of each row as in the file [m].")
    lateral_left: list[float] = Field(description="Lateral position of the left rail [m].")
    lateral_right: list[float] = Field(description="Lateral position of the right rail [m].")
    vertical_left: list[float] = Field(description="Vertical position of the left rail [m].")
    vertical_right: list[float] = Field(description="Vertical position of the right rail [m].")
    notes: list[str] = Field(default_factory=list, description=(
        "What railforce did to the data or warns about (removed spikes, versine conversion, "
        "short-wavelength content); they appear among the result's warnings."))


def _chord_field(key: str):
    return qfield(f"Chord length of the symmetric-chord versine in column {key}", "length",
                  unit="m", default=None, default_text="not a versine", ge=1.0, le=100.0)


class MeasuredVersine(_Strict):
    """Columns that are versines (mid-chord offsets) over a symmetric chord, with the chord:
    railforce converts them to geometry in the band the chord allows (docs/track.md)."""

    alignment_left: Length | None = _chord_field("alignment_left")
    alignment_right: Length | None = _chord_field("alignment_right")
    alignment: Length | None = _chord_field("alignment")
    level_left: Length | None = _chord_field("level_left")
    level_right: Length | None = _chord_field("level_right")
    level: Length | None = _chord_field("level")


MeasuredKey = Literal["alignment_left", "alignment_right", "alignment", "gauge", "level_left",
                      "level_right", "level", "cross_level"]


def _refuse_written_samples(data: Any, info: ValidationInfo) -> Any:
    """A file's data ('samples') is filled in by railforce when it reads the file; a case file
    names the file only (a resolved case read back carries them, in SI)."""
    if isinstance(data, dict) and "samples" in data and not (
            info.context or {}).get("railforce_si"):
        raise PydanticCustomError("rf_samples", "'samples' is filled in by railforce: "
                                                "name the file only")
    return data


class Measured(_Strict):
    """Measured track geometry: a CSV file of a recording car or trolley (docs/track.md),
    read when the case is loaded; its first row lies at s = start."""

    type: Literal["measured"] = Field(description="The kind of irregularity: measured.")
    file: PresetText = Field(description=(
        "The CSV file, relative to the case file's folder and inside it."))
    columns: MeasuredColumns = Field(description="Column key -> header name in the file.")
    units: MeasuredUnits = Field(description="Column key -> unit of its values.")
    negate: list[MeasuredKey] = Field(default_factory=list, max_length=8, description=(
        "Mapped columns whose sign is opposite to railforce's (alignment + left, level + up, "
        "gauge + wider, cross-level + left rail high)."))
    delimiter: Literal[",", ";", "tab"] = Field(",", description=(
        "Field separator of the file: ',', ';' or tab. Default ','."))
    start: Length = qfield("Track position s of the file's first row", "length", unit="m",
                           default=0.0, ge=0.0, le=100e3)
    fade_in: Length = qfield("Raised-cosine run-in from the first row, and run-out to the "
                             "last", "length", unit="m", default=20.0, ge=1.0, le=50e3)
    max_gap: Length = qfield("Largest distance step allowed between two rows", "length",
                             unit="m", default=1.0, gt=0.0, le=100.0)
    decimal: Literal[".", ","] = Field(".", description=(
        "Decimal separator of the file's numbers: '.' or ','. Default '.'; with ',' the "
        "delimiter must be ';' or tab."))
    spikes: Literal["error", "remove", "keep"] = Field("error", description=(
        "Glitch rows (a row off the line through its neighbours by an outlier against the "
        "column's own spread, or a step much shorter than the typical one): error refuses "
        "them naming line, column and size; remove replaces a spike by the line through its "
        "neighbours (a short step: the two rows by their mean) and says so in the result's "
        "warnings; keep leaves them (also said). Default error."))
    interpolation: Literal["cubic", "pchip", "linear"] = Field("cubic", description=(
        "Between rows: cubic (not-a-knot cubic spline: value, slope and curvature accurate "
        "for smooth geometry; refused where it leaves the rows' local range), pchip "
        "(monotone, never leaves that range, but its curvature is off by up to 2x) or "
        "linear. Default cubic."))
    band: Literal["D1", "D2", "D3", "D1+D2", "D1+D2+D3", "none"] | None = Field(
        None, description=(
            "Wavelength band of EN 13848-1 to which alignment and level are limited (zero-"
            "phase Butterworth magnitude, order 4): D1 3-25 m, D2 25-70 m, D3 70-200 m "
            "(alignment) / 70-150 m (level), D1+D2, D1+D2+D3, or none. Gauge and cross-level "
            "are limited at the band's short end only. Default D1+D2 unless "
            "shortest_wavelength or longest_wavelength is given."))
    shortest_wavelength: Length | None = qfield(
        "Shortest wavelength kept (instead of band)", "length", unit="m", default=None,
        default_text="from band", ge=0.5, le=1000.0)
    longest_wavelength: Length | None = qfield(
        "Longest wavelength kept in alignment and level (instead of band)", "length",
        unit="m", default=None, default_text="from band", ge=1.0, le=10000.0)
    versine: MeasuredVersine | None = Field(None, description=(
        "Columns that hold symmetric-chord versines, with the chord length; converted to "
        "geometry in the band the chord allows."))
    samples: SkipJsonSchema[MeasuredSamples | None] = Field(None, description=(
        "The file's data as read (filled in by railforce)."))

    @model_validator(mode="before")
    @classmethod
    def _no_samples_written(cls, data: Any, info: ValidationInfo) -> Any:
        return _refuse_written_samples(data, info)

    @model_validator(mode="after")
    def _read_file(self, info: ValidationInfo) -> Measured:
        from railforce.track.measured import (
            DEFAULT_BAND,
            VERSINE_EDGE,
            MeasuredFileError,
            band_limits,
            check_column_set,
            read_geometry_csv,
            resolve_data_file,
            versine_band,
        )

        cols = {k: v for k, v in self.columns.model_dump().items() if v is not None}
        units = {k: v for k, v in self.units.model_dump().items() if v is not None}
        problems: list[tuple[tuple[str | int, ...], str]] = [
            (("columns",), m) for m in check_column_set(cols)]
        for key in cols:
            if key not in units:
                problems.append((("units", key), f"give the unit of column '{cols[key]}' "
                                                 "(m, cm, mm or km)"))
        for key in units:
            if key not in cols:
                problems.append((("units", key), f"no column is mapped to {key}"))
        for i, key in enumerate(self.negate):
            if key not in cols:
                problems.append((("negate", i), f"no column is mapped to {key}"))
        if self.decimal == "," and self.delimiter == ",":
            problems.append((("decimal",), "decimal ',' needs delimiter ';' or tab (a ','-"
                                           "separated file cannot have decimal commas)"))
        explicit = self.shortest_wavelength is not None or self.longest_wavelength is not None
        if self.band is not None and explicit:
            problems.append((("band",), "give either band or shortest_wavelength / "
                                        "longest_wavelength, not both"))
        if (self.shortest_wavelength is not None and self.longest_wavelength is not None
                and self.shortest_wavelength >= self.longest_wavelength):
            problems.append((("longest_wavelength",), (
                f"must be longer than shortest_wavelength ({self.shortest_wavelength:.6g} m)")))
        chords = {k: v for k, v in (self.versine.model_dump() if self.versine else {}).items()
                  if v is not None}
        for key, chord in chords.items():
            if key not in cols:
                problems.append((("versine", key), f"no column is mapped to {key}"))
            need = VERSINE_EDGE * versine_band(chord)[1]
            if self.fade_in < need * (1 - 1e-12):
                problems.append((("fade_in",), (
                    f"a {chord:.3g} m versine (versine.{key}) converts to geometry that is "
                    f"reliable only from {need:.3g} m after the first row (and before the "
                    f"last): give fade_in of at least {need:.3g} m")))
        if problems:
            raise FieldProblems(problems)
        context = info.context or {}
        if self.samples is not None or context.get("railforce_si"):
            if self.samples is None:
                raise FieldProblems([(("samples",), "a resolved case carries the samples of "
                                                    "its measured file")])
            return self
        band = self.band if self.band is not None or explicit else DEFAULT_BAND
        try:
            path, display = resolve_data_file(self.file, context.get("railforce_base_dir"))
            geo = read_geometry_csv(
                path, cols, units, negate=self.negate, max_gap=self.max_gap, display=display,
                delimiter="\t" if self.delimiter == "tab" else self.delimiter,
                decimal=self.decimal, spikes=self.spikes, versine=chords,
                interpolation=self.interpolation,
                band=band_limits(band, self.shortest_wavelength, self.longest_wavelength))
        except MeasuredFileError as exc:
            raise FieldProblems([(("file",), line) for line in exc.lines()]) from None
        extent = float(geo.distance[-1] - geo.distance[0])
        if extent < 2.0 * self.fade_in * (1 - 1e-12):
            raise FieldProblems([(("fade_in",), (
                f"the file covers {extent:.6g} m, less than the run-in plus run-out "
                f"2 fade_in = {2 * self.fade_in:.6g} m"))])
        samples = MeasuredSamples(
            sha256=geo.sha256, rows=geo.rows, distance=geo.distance.tolist(),
            lateral_left=geo.rails[:, 0].tolist(), lateral_right=geo.rails[:, 1].tolist(),
            vertical_left=geo.rails[:, 2].tolist(), vertical_right=geo.rails[:, 3].tolist(),
            notes=list(geo.notes))
        return self.model_copy(update={"samples": samples, "band": band})


#: A track irregularity; the ``type`` tag selects the model: ``sinusoid``, ``defect``,
#: ``psd`` (random track) or ``measured``.
Irregularity = Annotated[Union[Sinusoid, Defect, RandomTrack, Measured],  # noqa: UP007
                         Field(discriminator="type")]


class FlangeClearance(_Strict):
    """Nominal lateral gap between flange and rail on each side, delta_nom."""

    left: Length = qfield("Gap on the left rail", "length", unit="mm", ge=0.0, le=0.03)
    right: Length = qfield("Gap on the right rail", "length", unit="mm", ge=0.0, le=0.03)


#: Smallest curve radius railforce integrates [m]: the track frame uses small angles between
#: the frames of a car's bodies, and the contact is a conicity law (docs/track.md, "Curves").
MIN_CURVE_RADIUS = 100.0


class AlignmentSection(_Strict):
    """One section of the design geometry (docs/track.md, "Curves")."""

    type: Literal["tangent", "transition", "curve"] = Field(description=(
        "tangent: straight, no cant; curve: circular, of radius, hand and cant; transition: "
        "from the curvature, cant and widening at the end of the section before to those at "
        "the start of the section after (a clothoid with a linear cant ramp, or Bloss)."))
    length: Length = qfield("Length of the section along the track", "length", unit="m",
                            gt=0.0, le=100e3)
    radius: Length | None = qfield(
        "Radius of a curve", "length", unit="m", default=None,
        default_text="required for a curve", ge=MIN_CURVE_RADIUS, le=1e6)
    hand: Literal["left", "right"] | None = Field(None, description=(
        "Which way a curve turns, seen in the direction of travel (left: its centre on the +y "
        "side). Required for a curve."))
    cant: Length = qfield("Cant of a curve: the outer rail above the inner one", "length",
                          unit="mm", default=0.0, ge=0.0, le=0.2)
    widening: Length = qfield("Gauge widening in a curve (each rail outward by half of it)",
                              "length", unit="mm", default=0.0, ge=0.0, le=0.03)
    shape: Literal["clothoid", "bloss"] | None = Field(None, description=(
        "Shape of a transition: clothoid (curvature and cant linear along it, the default) or "
        "bloss (both follow 3u^2 - 2u^3, u = 0..1: no kinks at its ends)."))

    @model_validator(mode="after")
    def _check_kind(self) -> AlignmentSection:
        problems: list[tuple[tuple[str | int, ...], str]] = []
        if self.type == "curve":
            for name in ("radius", "hand"):
                if getattr(self, name) is None:
                    problems.append(((name,), "required for a curve"))
        else:
            for name in ("radius", "hand"):
                if getattr(self, name) is not None:
                    problems.append(((name,), f"only a curve has a {name} (this is a "
                                              f"{self.type}: a transition takes its values from "
                                              "the sections on both sides)"))
            for name in ("cant", "widening"):
                if getattr(self, name) != 0.0:
                    problems.append(((name,), f"only a curve has a {name} (this is a "
                                              f"{self.type})"))
        if self.shape is not None and self.type != "transition":
            problems.append((("shape",), f"only a transition has a shape (this is a "
                                         f"{self.type})"))
        if problems:
            raise FieldProblems(problems)
        return self


class RecordedColumns(_Strict):
    """Column key -> header name of a curvature-and-cant file."""

    distance: str = Field(min_length=1, max_length=200, description=(
        "Header name of the distance column (increasing strictly)."))
    curvature: str = Field(min_length=1, max_length=200, description=(
        "Header name of the curvature column (+ for a curve to the left; negate it if the "
        "file counts curves to the right +)."))
    cant: str = Field(min_length=1, max_length=200, description=(
        "Header name of the cant column (+ when the left rail is the higher one)."))


class RecordedUnits(_Strict):
    """The unit of each column of a curvature-and-cant file."""

    distance: Literal["m", "km"] = Field("m", description="Unit of the distance: m or km.")
    curvature: Literal["1/m", "1/km"] = Field(description="Unit of the curvature: 1/m or 1/km.")
    cant: Literal["mm", "m"] = Field(description="Unit of the cant: mm or m.")


class RecordedSamples(_Strict):
    """The curvature-and-cant file as read at load (filled in by railforce; SI)."""

    sha256: str = Field(description="SHA-256 of the file's bytes.")
    distance: list[float] = Field(description="Distance of each row from the first [m].")
    curvature: list[float] = Field(description="Curvature [1/m], + to the left.")
    cant: list[float] = Field(description="Cant [m], + left rail high.")


class RecordedDesign(_Strict):
    """Curvature and cant as a track-recording car writes them (docs/track.md, "Measured
    curvature and cant"): a CSV file read when the case is loaded."""

    file: PresetText = Field(description=(
        "The CSV file, relative to the case file's folder and inside it."))
    columns: RecordedColumns = Field(description="Column key -> header name in the file.")
    units: RecordedUnits = Field(description="Column key -> unit of its values.")
    negate: list[Literal["curvature", "cant"]] = Field(default_factory=list, max_length=2,
                                                      description=(
        "Columns whose sign is opposite to railforce's (curvature + left, cant + left rail "
        "high)."))
    delimiter: Literal[",", ";", "tab"] = Field(",", description="Field separator: ',', ';' "
                                                                 "or tab.")
    start: Length = qfield("Track position s of the file's first row", "length", unit="m",
                           default=0.0, ge=0.0, le=100e3)
    max_gap: Length = qfield("Largest distance step allowed between two rows", "length",
                             unit="m", default=10.0, gt=0.0, le=100.0)
    samples: SkipJsonSchema[RecordedSamples | None] = Field(None, description=(
        "The file's data as read (filled in by railforce)."))

    @model_validator(mode="before")
    @classmethod
    def _no_samples_written(cls, data: Any, info: ValidationInfo) -> Any:
        return _refuse_written_samples(data, info)

    @model_validator(mode="after")
    def _read_file(self, info: ValidationInfo) -> RecordedDesign:
        from railforce.track.measured import MeasuredFileError
        from railforce.track.recorded_design import read_recorded_design

        context = info.context or {}
        if self.samples is not None or context.get("railforce_si"):
            if self.samples is None:
                raise FieldProblems([(("samples",), "a resolved case carries the samples of "
                                                    "its recorded file")])
            return self
        try:
            rec = read_recorded_design(
                self.file, context.get("railforce_base_dir"), self.columns.model_dump(),
                self.units.model_dump(), negate=self.negate, max_gap=self.max_gap,
                delimiter="\t" if self.delimiter == "tab" else self.delimiter,
                min_radius=MIN_CURVE_RADIUS, max_cant=0.2)
        except MeasuredFileError as exc:
            raise FieldProblems([(("file",), line) for line in exc.lines()]) from None
        return self.model_copy(update={"samples": RecordedSamples(
            sha256=rec.sha256, distance=rec.distance.tolist(),
            curvature=rec.curvature.tolist(), cant=rec.cant.tolist())})


class Alignment(_Strict):
    """The design geometry of the track: a sequence of sections (docs/track.md, "Curves")
    and/or the curvature and cant of a recording (``recorded``), which add to them."""

    start: Length = qfield("Track position s where the first section begins; the track is "
                           "tangent before it", "length", unit="m", default=0.0, ge=0.0,
                           le=100e3)
    cant_base: Length | None = qfield(
        "Distance between the running circles of the two rails over which the cant is given",
        "length", unit="mm", default=None,
        default_text="1500 mm for gauges below 1.5 m, 1600 mm otherwise (1520 mm track)",
        ge=1.0, le=2.0)
    sections: list[AlignmentSection] = Field(default_factory=list, max_length=1000,
                                             description=(
        "The sections in order along the track. Wherever the curvature, cant or widening "
        "changes, a transition must lie between. May be empty with recorded."))
    recorded: RecordedDesign | None = Field(None, description=(
        "Curvature and cant as a track-recording car writes them (a CSV file); they add to "
        "the sections' and, without sections, replace them (docs/track.md, \"Measured "
        "curvature and cant\")."))

    @model_validator(mode="after")
    def _check_sequence(self) -> Alignment:
        problems: list[tuple[tuple[str | int, ...], str]] = []
        if not self.sections and self.recorded is None:
            raise FieldProblems([(("sections",), "give at least one section, or a recorded "
                                                 "curvature-and-cant file (recorded)")])

        def values(sec):
            if sec.type == "tangent":
                return (0.0, 0.0, 0.0)
            sign = 1.0 if sec.hand == "left" else -1.0
            return (sign / sec.radius, sec.cant, sec.widening)

        before, before_name = (0.0, 0.0, 0.0), "the tangent track before the first section"
        for k, sec in enumerate(self.sections):
            if sec.type == "transition":
                before, before_name = None, None
                if k + 1 < len(self.sections) and self.sections[k + 1].type == "transition":
                    problems.append((("sections", k + 1), "two transitions in a row: put a "
                                                          "tangent or a curve between them"))
                continue
            now = values(sec)
            if before is not None and any(abs(a - b) > 1e-12 for a, b in zip(
                    before, now, strict=True)):
                problems.append((("sections", k), (
                    f"this {sec.type} follows {before_name} with another curvature, cant or "
                    "widening: put a transition between them (a jump in curvature is a jump "
                    "in lateral acceleration, a jump in cant a step in rail level)")))
            before, before_name = now, f"section {k} ({sec.type})"
        if problems:
            raise FieldProblems(problems)
        return self


class Track(_Strict):
    """The track: gauge, clearance, rail lateral elasticity, irregularities and the design
    geometry (straight unless ``alignment`` gives curves)."""

    gauge: Length = qfield("Track gauge", "length", unit="mm", default=1.52, ge=1.0, le=2.0)
    flange_clearance: FlangeClearance = Field(description=(
        "Nominal flange clearance per side, delta_nom [m], 0..30 mm each."))
    rail_lateral_stiffness: Stiffness = qfield(
        "Lateral stiffness of one rail, for the elastic flange contact", "stiffness",
        unit="MN/m", gt=0.0, le=1e10)
    rail_lateral_damping: Damping = qfield(
        "Lateral damping of one rail, for the elastic flange contact", "damping",
        unit="kN s/m", ge=0.0, le=1e8)
    # written into the resolved case (and its hash) only when given, so that the hash of
    # every case written before stays what it was
    rail_lateral_mass: Mass | None = Field(None, ge=1.0, le=1000.0,
                                           exclude_if=lambda v: v is None, description=(
        "The rail head's lateral mass under one wheel, for contact.model: climb only (the "
        "rail head is a mass on rail_lateral_stiffness and rail_lateral_damping; the other "
        "models' rail is massless). A quantity string [kg, t], 1 kg .. 1 t. Default (when "
        "absent): 60 kg, the mass of a rail on an elastic foundation that moves with a "
        "point load, 1.5 m'/beta (docs/climb.md, 'In the vehicle model')."))
    irregularities: list[Irregularity] = Field(default_factory=list, max_length=100,
                                               description=(
        "Rail irregularities, each with a type tag (sinusoid, defect, psd, measured); they "
        "add up; empty: ideal track."))
    alignment: Alignment | None = Field(None, description=(
        "Design geometry: tangents, transitions and curves with cant (docs/track.md, "
        "\"Curves\"); the irregularities add to it. None: straight track."))

    @property
    def cant_base(self) -> float:
        """The cant base of the alignment [m]: as given, or by the gauge."""
        if self.alignment is not None and self.alignment.cant_base is not None:
            return float(self.alignment.cant_base)
        return 1.5 if self.gauge < 1.5 else 1.6


class HertzContact(_Strict):
    """Material and transverse geometry of the Hertz contact (used by the kalker law)."""

    young_modulus: Pressure = qfield(
        "Young's modulus of wheel and rail steel (both the same); assumed: the usual value "
        "for rail and wheel steel", "pressure", unit="GPa", default=210e9, ge=50e9, le=500e9)
    poisson_ratio: Number = qfield(
        "Poisson's ratio of wheel and rail steel; assumed: the usual value for steel",
        "dimensionless", default=0.28, ge=0.0, le=0.5)
    rail_crown_radius: Length = qfield(
        "Transverse radius of the rail head at the tread contact; default: R65 crown radius "
        "300 mm (unconfirmed: commonly quoted, not checked against the standard)", "length",
        unit="mm",
        default=0.3, ge=0.05, le=5.0)
    wheel_tread_radius: Length | None = qfield(
        "Transverse radius of a hollow (concave) worn tread, larger than rail_crown_radius; "
        "null: a conical new tread (straight in section)", "length", unit="mm",
        default=None, default_text="null (conical tread)", ge=0.05, le=100.0)

    @model_validator(mode="after")
    def _check_conformity(self) -> HertzContact:
        if self.wheel_tread_radius is not None \
                and self.wheel_tread_radius <= self.rail_crown_radius * (1 + 1e-9):
            raise FieldProblems([(("wheel_tread_radius",),
                                  f"a hollow tread of radius {self.wheel_tread_radius * 1e3:.6g}"
                                  f" mm must be larger than the rail crown radius "
                                  f"{self.rail_crown_radius * 1e3:.6g} mm: a hollow no wider "
                                  "than the rail head's crown conforms to it (or cannot touch "
                                  "it at one point), and Hertz's theory does not apply")])
        return self

    @property
    def lateral_curvature(self) -> float:
        """``1/R_rail - 1/R_wheel`` [1/m]: the relative transverse curvature of the contact."""
        hollow = 0.0 if self.wheel_tread_radius is None else 1.0 / self.wheel_tread_radius
        return 1.0 / self.rail_crown_radius - hollow


def _inclination(value: Any) -> float:
    from railforce.contact.profiles import parse_inclination

    try:
        return parse_inclination(value)
    except ValueError as exc:
        raise PydanticCustomError("rf_inclination", "{msg}", {"msg": str(exc)}) from None


def _wheel_key(value: str) -> str:
    import re

    if not re.fullmatch(r"[a-z][a-z0-9_]{0,39}\.(left|right)", value):
        raise PydanticCustomError("rf_wheel_key", "{msg}", {"msg": (
            f"'{value}': expected a wheel as '<wheelset>.left' or '<wheelset>.right', e.g. "
            "ws1.left")})
    return value


WheelKey = Annotated[str, AfterValidator(_wheel_key)]


class LoadedProfile(_Strict):
    """A profile as read when the case was loaded (filled in by railforce): the resolved
    case carries its points, so a case read back from an output folder has them."""

    kind: Literal["wheel", "rail"] = Field(description="wheel or rail.")
    name: str = Field(description="The shipped name, or the file's stem or '# name:'.")
    source: str = Field(description="Where the profile comes from (standard, measurement).")
    status: str = Field(description=(
        "standard-table, built-from-dimensions, measured or synthetic."))
    file: str | None = Field(description="The file it was read from; null for none.")
    sha256: str = Field(description="Hex sha256 of its y then z points as float64 bytes.")
    flange_back_y: float | None = Field(description=(
        "A wheel's inner face y [m] (-0.070 for S1002 and GOST 10791); null for a rail."))
    y: list[float] = Field(description="Lateral coordinates [m], increasing, toward the field "
                                       "side (docs/profiles.md).")
    z: list[float] = Field(description="Vertical coordinates [m], up.")


class ContactProfiles(_Strict):
    """Wheel and rail profiles of the contact (docs/profiles.md, "The case file"): read and
    validated when the case is loaded. Not used by the dynamics yet: its presence changes
    no result."""

    wheel: PresetText = Field(description=(
        "The wheel profile of every wheel: a shipped name (S1002, GOST-10791-new) or a file "
        "relative to the case file's folder and inside it (.csv/.txt/.dat, .prw, .whl)."))
    wheels: dict[WheelKey, PresetText] = Field(
        default_factory=dict, description=(
            "Per-wheel overrides of wheel: keys '<wheelset>.left' / '<wheelset>.right' "
            "(e.g. ws1.left), values as for wheel."))
    rail: PresetText = Field(description=(
        "The rail profile of both rails: a shipped name (60E1, R65) or a file (.csv/.txt/"
        ".dat, .prr, .ban), as for wheel."))
    rails: dict[Literal["left", "right"], PresetText] = Field(default_factory=dict, description=(
        "Per-rail overrides of rail: keys left / right."))
    inclination: Annotated[Any, BeforeValidator(_inclination)] = Field(description=(
        "Rail inclination toward the track's centre: '1:40', '1:20' (1520 mm track), or 0 "
        "(stored as its tangent, 1:40 = 0.025); required."),
        json_schema_extra={"type": ["string", "number"]})
    gauge: Length | None = qfield(
        "Track gauge between the gauge faces at gauge_depth below the top of rail, for the "
        "contact geometry", "length", unit="mm", default=None,
        default_text="null (track.gauge)", ge=1.3, le=1.7)
    gauge_depth: Length = qfield("Depth below the top of rail at which the gauge is measured "
                                 "(EN 13848-1, GOST: 14 mm)", "length", unit="mm",
                                 default=0.014, ge=0.005, le=0.025)
    back_to_back: Length | None = qfield(
        "Distance between the inner faces of the two wheels of a wheelset", "length",
        unit="mm", default=None,
        default_text="null (nominal: 1360 mm on 1435 mm gauge, 1440 mm on 1520 mm)",
        ge=1.2, le=1.6)
    radius: Length | None = qfield("Nominal rolling radius of every wheel", "length",
                                   unit="mm", default=None,
                                   default_text="null (the vehicle's wheel.radius)",
                                   gt=0.1, le=0.8)
    radii: dict[WheelKey, Length] = Field(
        default_factory=dict, description=(
            "Per-wheel rolling radii (measured wheels): keys as for wheels, values lengths "
            "such as '447.5 mm'."))
    loaded: SkipJsonSchema[dict[str, LoadedProfile] | None] = Field(None, description=(
        "The profiles as read (filled in by railforce)."))
    # written only when true: a case that names its profiles keeps its hash
    default: SkipJsonSchema[bool] = Field(False, exclude_if=lambda v: not v, description=(
        "True when railforce chose these profiles as the default of the track's gauge, "
        "because the case named none (filled in by railforce)."))

    @model_validator(mode="before")
    @classmethod
    def _no_loaded_written(cls, data: Any, info: ValidationInfo) -> Any:
        context = info.context or {}
        if isinstance(data, dict) and "loaded" in data and not context.get("railforce_si"):
            raise PydanticCustomError("rf_loaded", "'loaded' is filled in by railforce: name "
                                                   "the profiles only")
        if isinstance(data, dict) and "default" in data and not (
                context.get("railforce_si") or context.get("railforce_default_profiles")):
            raise PydanticCustomError("rf_default", "'default' is filled in by railforce "
                                                    "(profiles it chose by the gauge): name "
                                                    "the profiles only")
        return data

    @model_validator(mode="after")
    def _read_profiles(self, info: ValidationInfo) -> ContactProfiles:
        from railforce.contact.profiles import load_named
        from railforce.errors import CaseError

        problems: list[tuple[tuple[str | int, ...], str]] = []
        for key, radius in self.radii.items():
            if not 0.1 < radius <= 0.8:
                problems.append((("radii", key), f"{radius * 1e3:.6g} mm: expected a rolling "
                                                 "radius above 100 mm and at most 800 mm"))
        if problems:
            raise FieldProblems(problems)
        context = info.context or {}
        if self.loaded is not None or context.get("railforce_si"):
            if self.loaded is None:
                raise FieldProblems([(("loaded",), "a resolved case carries its profiles")])
            return self
        wanted: list[tuple[tuple[str, ...], str, str, str]] = [
            (("wheel",), "wheel", self.wheel, "wheel"), (("rail",), "rail", self.rail, "rail")]
        wanted += [(("wheels", k), f"wheels.{k}", v, "wheel") for k, v in self.wheels.items()]
        wanted += [(("rails", k), f"rails.{k}", v, "rail") for k, v in self.rails.items()]
        loaded: dict[str, LoadedProfile] = {}
        for where, key, name, kind in wanted:
            try:
                p = load_named(name, kind, context.get("railforce_base_dir"))
            except CaseError as exc:
                problems += [(where, str(problem)) for problem in exc.problems]
                continue
            loaded[key] = LoadedProfile(
                # the file as the case names it: the hash must not depend on the folder
                kind=p.kind, name=p.name, source=p.source, status=p.status,
                file=None if p.path is None else name,
                sha256=p.sha256, flange_back_y=p.flange_back_y, y=p.y.tolist(), z=p.z.tolist())
        if problems:
            raise FieldProblems(problems)
        return self.model_copy(update={"loaded": loaded})


class Contact(_Strict):
    """Wheel-rail contact model."""

    creep_law: Literal[CREEP_LAWS] = Field("kalker", description=(
        "paper: F = K v_slip / v with K = gamma sqrt(R_k r), Eq. (6), (7), (18), the same K "
        "longitudinally and laterally; kalker: Kalker's linear theory, f11 = G a b C11 and "
        "f22 = G a b C22 on the Hertz ellipse of each wheel's tread load (see 'hertz'; spin "
        "creep is not modelled on the tread by either law; at the flange of profile contact "
        "see flange_creep)."))
    creep_gamma: Number = qfield("Coefficient gamma of Eq. (18), 800-1600 in the paper "
                                 "(paper law only)", "dimensionless", default=1000.0,
                                 ge=100.0, le=5000.0)
    kalker_reduction: Number = qfield(
        "Factor on Kalker's coefficients (kalker law only); 1: the full theory, practice "
        "often uses 0.5-1 for real, contaminated rails", "dimensionless", default=1.0,
        ge=0.05, le=1.0)
    saturation: Literal[SATURATIONS] = Field("polach", description=(
        "Limit of the creep force by friction on the tread: polach (Polach 1999, without "
        "spin; the default, because a creep force above mu Q cannot be transmitted), "
        "shen-hedrick-elkins (cubic up to 3 mu Q, then mu Q) or none (the linear law as it "
        "is, as the reference article uses it; the result warns where it exceeds mu Q); "
        "applied to the resultant of the longitudinal and lateral creep forces."))
    hertz: HertzContact = Field(default_factory=HertzContact, description=(
        "Material and transverse radii of the Hertz contact ellipse (kalker law)."))
    friction_tread: Number = qfield("Friction coefficient on the tread", "dimensionless",
                                    default=0.25, ge=0.05, le=1.0)
    friction_flange: Number = qfield("Friction coefficient on the flange", "dimensionless",
                                     default=0.30, ge=0.05, le=1.0)
    # written into the resolved case (and its hash) only when given, so that the hash of a
    # case without profiles stays what it was
    profiles: ContactProfiles | None = Field(None, exclude_if=lambda v: v is None, description=(
        "Wheel and rail profiles, rail inclination, gauge, back-to-back distance and wheel "
        "radii for the profile contact geometry (docs/profiles.md); the dynamics use them "
        "with model: profile."))
    model: Literal["conicity", "profile", "climb"] = Field(
        "conicity", exclude_if=lambda v: v == "conicity", description=(
            "conicity: the reference article's wheel, a tread and a flange-side conicity with "
            "an elastic flange (Eq. (14)-(17)); profile: contact from the wheel and rail "
            "profiles of 'profiles', per wheel (rolling radius, contact angle and Hertz "
            "ellipse of the tread point; the flange an elastic contact point with its own "
            "angle, ellipse and friction), with Kalker's law (creep_law: kalker) per point "
            "(docs/model.md, 'Profile contact'). A case that does not choose gets profile "
            "contact (and the profiles of its gauge when it names none), unless its "
            "creep_law is paper or its model is article: those get conicity (docs/"
            "case-format.md, 'The contact model a case gets'). climb: the wheelsets free "
            "vertically and in roll on elastic contact found on the profiles at every step, "
            "so that a wheel can climb its flange; the run stops with a 'derailed' event when "
            "a flange tip passes its rail's crown (docs/climb.md, 'In the vehicle model')."))

    # written into the resolved case (and its hash) only when not the default, so that the
    # hash of every case written before 0.7.0 stays what it was
    flange_creep: Literal["fastsim", "polach"] = Field(
        "fastsim", exclude_if=lambda v: v == "fastsim", description=(
            "Creep forces of the flange contact (model: profile): fastsim (default since "
            "0.7.0): Kalker's FASTSIM on the flange's Hertz ellipse with its spin (sin of the "
            "flange angle over the rolling radius, 1.8-2 1/m on standard flanges), tabulated "
            "per wheel and flange friction; polach: Kalker's linear theory saturated by "
            "Polach without spin, as railforce 0.5.0-0.6.0 computed it (docs/model.md §4.2)."))

    @model_validator(mode="after")
    def _check_profile_model(self) -> Contact:
        if self.model in ("profile", "climb"):
            bad = []
            if self.profiles is None:
                bad.append((("profiles",), f"model: {self.model} needs the wheel and rail "
                            "profiles "
                            "(contact.profiles: wheel, rail, ...; docs/profiles.md)"))
            if self.creep_law != "kalker":
                bad.append((("creep_law",), f"model: {self.model} computes Kalker's "
                            f"coefficients "
                            f"at each contact point: creep_law must be kalker, not "
                            f"{self.creep_law!r}"))
            if bad:
                raise FieldProblems(bad)
        return self


class SolverSettings(_Strict):
    """Time integration settings."""

    method: Literal["dopri5", "rk4"] = Field("dopri5", description=(
        "dopri5: adaptive Dormand-Prince 5(4), error-controlled (default); rk4: classical "
        "Runge-Kutta with fixed_step."))
    rtol: Number = qfield("Relative tolerance (dopri5)", "dimensionless", default=1e-6,
                          ge=1e-12, le=1e-2)
    atol: Number = qfield("Absolute tolerance, SI units of the state (dopri5)",
                          "dimensionless", default=1e-9, ge=1e-15, le=1e-2)
    max_step: Time = qfield("Largest step (dopri5)", "time", unit="ms", default=1e-3,
                            ge=1e-6, le=0.1)
    fixed_step: Time = qfield("Step of rk4", "time", unit="ms", default=2e-4, ge=1e-6,
                              le=0.01)
    output_step: Time = qfield("Interval of the stored histories; at least the step of the "
                               "method (max_step for dopri5, fixed_step for rk4)", "time",
                               unit="ms", default=2e-3, ge=1e-4, le=1.0)

    accuracy_check: bool = Field(False, description=(
        "Run the case again with 100 times tighter tolerances (dopri5) or half the step "
        "(rk4) and report the largest relative change of the peak forces; above 0.5 % the "
        "result says that its accuracy check failed (default false: it doubles the cost)."))

    @model_validator(mode="after")
    def _check_steps(self) -> SolverSettings:
        step_name = "max_step" if self.method == "dopri5" else "fixed_step"
        step = getattr(self, step_name)
        if self.output_step < step * (1 - 1e-12):
            raise FieldProblems([(("output_step",),
                                  f"output_step {self.output_step * 1e3:.6g} ms is smaller "
                                  f"than {step_name} {step * 1e3:.6g} ms of {self.method}")])
        return self


class Eq20Inputs(_Strict):
    """The two inputs of Eq. (20) of the reference article that the article leaves open
    (docs/criteria.md, "Directing force"). Eq. (20) is compared with the simulated directing
    force (summary ``directing_force``); no criterion uses it."""

    xi: Number = qfield(
        "xi of Eq. (20), read as S1 / S2: where the vertical part of the directing force acts "
        "between the two tread contacts (the article does not define xi). Default 1: railforce's "
        "contact model applies the flange force at the flanging wheel's tread contact (S1 = S2), "
        "so (20) assumes what the model it is compared with computes; on a real wheel the "
        "flange contact lies a few centimetres inside the tread contact and xi is slightly "
        "below 1", "dimensionless", default=1.0, ge=0.0, le=1.0)
    frame_force_arm: Length | None = qfield(
        "b3 of Eq. (20): height of the line of action of the frame force Y_fr above the "
        "contact points; null: the wheel radius r0, because the frame force acts on the "
        "wheelset at its axle boxes, at axle height", "length", unit="mm", default=None,
        default_text="null (the wheel radius r0)", ge=0.0, le=2.0)


class Criteria(_Strict):
    """The safety criteria a verdict rests on (docs/criteria.md, "Criteria")."""

    derailment_limit: Literal["nadal", "fixed", "en14363"] = Field("nadal", description=(
        "How the Y/Q limit of Eq. (23) is set: nadal (from the vehicle's flange angle and "
        "contact.friction_flange, default), fixed (derailment_limit_value) or en14363 (the "
        "limit of the curve radius where the wheelset is: 0.8 on straight track and for "
        "R >= 250 m, 1.2 for R < 250 m, as commonly quoted for EN 14363:2016, unconfirmed; "
        "docs/criteria.md, \"Limits by curve radius\")."))
    derailment_limit_value: Number | None = qfield(
        "Fixed Y/Q limit, with derailment_limit: fixed", "dimensionless", default=None,
        gt=0.0, le=5.0)
    derailment_limit_source: str | None = Field(None, max_length=500, description=(
        "Where the fixed limit comes from (standard, clause, edition); required with a fixed "
        "limit."))
    vehicle_class: Literal["passenger", "freight"] = Field("passenger", description=(
        "Vehicle class for the Prud'homme track-shift limit: alpha 1.0 passenger (locomotives, "
        "multiple units, coaches) or 0.85 freight."))
    unloading_limit: Number = qfield("Limit of the wheel unloading dQ/Q0", "dimensionless",
                                     default=0.6, gt=0.0, le=1.0)
    stability_limit: Number = qfield(
        "Limit of the 1520 mm coefficient of stability against derailment", "dimensionless",
        default=1.2, gt=0.5, le=5.0)
    overturning_limit: Number = qfield(
        "Limit of the quasi-static wheel unloading (dQ/Q0)2m, the overturning criterion "
        "(docs/criteria.md, \"Overturning\"; 0.9 as quoted for EN 14067-6, unconfirmed)",
        "dimensionless", default=0.9, gt=0.0, le=1.0)
    lowpass_cutoff: Frequency = qfield("Low-pass cut-off of EN 14363 processing", "frequency",
                                       unit="Hz", default=20.0, gt=0.0, le=200.0)
    window: Length = qfield("Sliding-mean window over track distance (EN 14363: 2 m)",
                            "length", unit="m", default=2.0, gt=0.0, le=100.0)
    step: Length = qfield("Evaluation step of the sliding mean (EN 14363: 0.5 m)", "length",
                          unit="m", default=0.5, gt=0.0, le=100.0)
    eq20: Eq20Inputs = Field(default_factory=Eq20Inputs, description=(
        "xi and b3 of Eq. (20), the directing force the forensic practice computes without "
        "creep forces; the article leaves both open."))

    @model_validator(mode="after")
    def _check_fixed(self) -> Criteria:
        if self.derailment_limit == "fixed":
            missing = [(("derailment_limit_value",), "required with derailment_limit: fixed")
                       ] if self.derailment_limit_value is None else []
            if not (self.derailment_limit_source or "").strip():
                missing.append((("derailment_limit_source",),
                                "say where the fixed limit comes from (standard, clause, "
                                "edition)"))
            if missing:
                raise FieldProblems(missing)
        return self


class Output(_Strict):
    """What a simulation stores."""

    histories: bool = Field(True, description="Store the time histories (default true).")


MAX_DURATION = 3600.0  #: longest simulated time [s]


class _CaseBase(_Strict):
    """Fields shared by a case file and a resolved case."""

    title: Title = Field(description="What is simulated; 1-200 characters, required.")
    # written into the resolved case (and its hash) only when it is not the default, so the
    # hash of every physical case stays what it was
    model: Literal["physical", "article"] = Field("physical", exclude_if=lambda v: v == "physical",
                                                  description=(
        "physical: railforce's model (default); article: the reference article's method, "
        "no flange force in the equations of motion, a conical tread, the article's creep "
        "law unsaturated, the directing force by Eq. (19) afterwards wherever the gap is "
        "exceeded (docs/model.md, \"The article mode\"); needs contact.creep_law: paper and "
        "contact.saturation: none; its verdict is not a physical one."))
    investigator: str = Field("", max_length=200, description="Who set up the case.")
    notes: str = Field("", max_length=20_000, description="Free text.")
    vehicle: Any = Field(description="The vehicle.")
    track: Track = Field(description="Track description.")
    speed: Speed = qfield("Constant running speed v", "speed", unit="m/s", ge=0.0, le=150.0)
    distance: Length | None = qfield("Distance run by the leading wheelset (exactly one of "
                                     "distance, duration)", "length", unit="m", default=None,
                                     ge=1.0, le=100e3)
    duration: Time | None = qfield("Simulated time (exactly one of distance, duration)",
                                   "time", unit="s", default=None, ge=0.01,
                                   le=MAX_DURATION)
    start_position: Length = qfield(
        "Track position s of the leading wheelset at t = 0, for a car at rest (speed 0): "
        "it stands there with every wheelset on the track under it (docs/case-format.md, "
        "\"A car at rest\"); a moving car starts at s = 0", "length", unit="m", default=0.0,
        ge=0.0, le=100e3)
    contact: Contact = Field(default_factory=Contact, description="Contact model.")
    solver: SolverSettings = Field(default_factory=SolverSettings,
                                   description="Time integration.")
    criteria: Criteria = Field(default_factory=Criteria, description="Safety criteria.")
    output: Output = Field(default_factory=Output, description="What is stored.")
    # the ranges of 'railforce uncertainty' (docs/uncertainty.md), checked there with their
    # lines; not part of the case that is simulated (no dump, no case hash)
    uncertainty: dict[str, Any] | None = Field(None, exclude=True, description=(
        "Plausible ranges of parameters for 'railforce uncertainty' (docs/uncertainty.md); "
        "ignored by 'railforce simulate'."))

    @model_validator(mode="after")
    def _check_article_mode(self) -> _CaseBase:
        if self.model == "article":
            wrong = [(("contact", k), f"model: article uses the article's creep law "
                      f"unsaturated: set contact.{k}: {want} (it is {getattr(self.contact, k)})")
                     for k, want in (("creep_law", "paper"), ("saturation", "none"))
                     if getattr(self.contact, k) != want]
            if wrong:
                raise FieldProblems(wrong)
        return self

    @model_validator(mode="after")
    def _check_run_length(self) -> _CaseBase:
        if self.distance is not None and self.duration is not None:
            raise FieldProblems([(("duration",), "give exactly one of distance and duration, "
                                                 "not both")])
        if self.distance is None and self.duration is None:
            raise FieldProblems([((), "give exactly one of distance and duration (neither "
                                      "is given)")])
        if self.speed == 0.0 and self.track.alignment is not None:
            raise FieldProblems([(("track", "alignment"), (
                "a car at rest (speed 0) on a curved alignment is not modelled yet: the "
                "static state in cant is not solved (docs/track.md, \"Curves\"); give a speed "
                "above 0, or no alignment"))])
        if self.start_position != 0.0 and self.speed > 0.0:
            raise FieldProblems([(("start_position",), (
                "a start position places a car at rest (speed 0); a moving car starts with "
                "its leading wheelset at s = 0: move the irregularities instead"))])
        if self.distance is not None:
            if self.speed == 0.0:
                raise FieldProblems([(("distance",), "a distance needs a speed above 0; "
                                                     "give a duration at speed 0")])
            if self.distance / self.speed > MAX_DURATION:
                raise FieldProblems([(("distance",),
                                      f"distance / speed = {self.distance / self.speed:.6g} s"
                                      f" exceeds the limit of {MAX_DURATION:g} s")])
        return self

    @property
    def simulated_duration(self) -> float:
        """The simulated time [s]: ``duration``, or ``distance / speed``."""
        if self.duration is not None:
            return self.duration
        return self.distance / self.speed  # type: ignore[operator]


#: The profiles a new case's contact takes by default, per nominal gauge [m] (docs/profiles.md,
#: "Default profiles"): the new wheel and the rail of that gauge's standards, the rail
#: inclination its track is laid with. Shipped in configs/profiles/, each with its source
#: and status in the file.
DEFAULT_PROFILES: dict[float, dict[str, str]] = {
    1.520: {"wheel": "GOST-10791-new", "rail": "R65", "inclination": "1:20"},
    1.435: {"wheel": "S1002", "rail": "60E1", "inclination": "1:40"},
}
#: The vehicle file's wheel values that profile contact does not use (docs/model.md 4.2: the
#: profiles give the rolling radii, contact angles, the lever arm and the flange): a sweep or
#: a range over one of them changes nothing on a case with profile contact.
PROFILE_CONTACT_UNUSED = ("wheel.tread_conicity", "wheel.flange_conicity",
                          "wheel.contact_half_distance", "wheel.flange_angle",
                          "wheel.flange_height")
#: How far a track's gauge may lie from a nominal one to take its default profiles [m]:
#: 1524 mm (the older 1520 mm standard) and gauge widening on curves stay with their system.
DEFAULT_PROFILE_GAUGE_TOLERANCE = 0.030


def default_profiles_for(gauge: float) -> dict[str, str] | None:
    """The default profile names for a track gauge [m], or None if railforce has none."""
    for nominal, names in DEFAULT_PROFILES.items():
        # 1e-9 m: 1.465 - 1.435 is 0.030000000000000027 in floating point, and the docs'
        # "1435 mm +- 30 mm" includes its ends
        if abs(gauge - nominal) <= DEFAULT_PROFILE_GAUGE_TOLERANCE + 1e-9:
            return dict(names)
    return None


class Case(_CaseBase):
    """A case file as written: the vehicle is a reference (preset + overrides)."""

    vehicle: VehicleRef = Field(description="Vehicle preset and overrides.")

    @model_validator(mode="after")
    def _default_contact_model(self, info: ValidationInfo) -> Case:
        """A case that does not choose ``contact.model`` gets profile contact (with the
        profiles of its gauge if it names none), unless it asks for the article's creep law
        or the article mode, which exist on the article's conicity model only
        (docs/case-format.md, "The contact model a case gets")."""
        contact = self.contact
        if "model" in contact.model_fields_set or self.model == "article" \
                or contact.creep_law != "kalker":
            return self
        profiles = contact.profiles
        if profiles is None:
            names = default_profiles_for(self.track.gauge)
            if names is None:
                raise FieldProblems([(("contact", "model"), (
                    f"no default wheel and rail profiles for a {self.track.gauge * 1e3:.6g} mm "
                    "gauge (railforce ships them for 1520 and 1435 mm): name them in "
                    "contact.profiles (docs/profiles.md), or choose contact.model: conicity "
                    "(the reference article's wheel)"))])
            profiles = ContactProfiles.model_validate(
                {**names, "default": True}, context={**(info.context or {}),
                                                    "railforce_default_profiles": True})
        return self.model_copy(update={"contact": contact.model_copy(
            update={"model": "profile", "profiles": profiles})})


class ResolvedCase(_CaseBase):
    """A case with its vehicle loaded and the overrides applied: what a simulation runs.

    ``vehicle_preset`` and ``vehicle_overrides`` are the case file's, as written; overridden
    parameters in ``vehicle`` have status ``override`` and a source that records the old value.
    """

    vehicle: Vehicle = Field(description="The vehicle, overrides applied.")
    vehicle_preset: str = Field(description="The preset as written in the case file.")
    vehicle_overrides: dict[str, str | float] = Field(
        default_factory=dict, description="The overrides as written in the case file.")

    # the case file it was read from, for messages; not part of the case (no field, no hash)
    _source: str = PrivateAttr("<dict>")

    @property
    def source(self) -> str:
        """The case file as the user named it (``"<dict>"`` for in-memory data), for messages.

        Not part of the resolved case: not dumped, not in the hash, not compared by ``==``.
        """
        return self._source

    def with_source(self, source: str) -> ResolvedCase:
        """This case, naming ``source`` in messages (sets it in place and returns it)."""
        self._source = str(source)
        return self

    def __eq__(self, other: object) -> bool:
        # what the resolved case holds (its dump): the same case read from two files is the
        # same case, and what is not part of it (a parameter's plausible range, which only
        # 'railforce uncertainty' reads from the case file) does not count
        if not isinstance(other, ResolvedCase):
            return NotImplemented
        return type(self) is type(other) and self.model_dump() == other.model_dump()

    __hash__ = _CaseBase.__hash__

    @property
    def sha256(self) -> str:
        """The hex sha256 of the canonical JSON of this resolved case (see case_sha256)."""
        return case_sha256(self)

    @classmethod
    def from_dump(cls, data: dict[str, Any]) -> ResolvedCase:
        """Read back ``model_dump(mode="json")`` of a resolved case (values in SI)."""
        return cls.model_validate(data, context=SI_CONTEXT)


def canonical_json(resolved: ResolvedCase) -> str:
    """The canonical JSON text of a resolved case: sorted keys, no spaces, SI values."""
    return json.dumps(resolved.model_dump(mode="json"), sort_keys=True, separators=(",", ":"),
                      allow_nan=False)


def case_sha256(resolved: ResolvedCase) -> str:
    """The hex sha256 of :func:`canonical_json`: identifies the input of a simulation."""
    return hashlib.sha256(canonical_json(resolved).encode("utf-8")).hexdigest()


_SCHEMA_DIALECT = "https://json-schema.org/draft/2020-12/schema"


def case_json_schema() -> dict[str, Any]:
    """The JSON Schema of a case file."""
    return {"$schema": _SCHEMA_DIALECT, **Case.model_json_schema()}


def vehicle_json_schema() -> dict[str, Any]:
    """The JSON Schema of a vehicle file."""
    return {"$schema": _SCHEMA_DIALECT, **Vehicle.model_json_schema()}
