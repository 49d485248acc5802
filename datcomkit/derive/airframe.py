"""The airframe file: what DATCOM does not know (mass, inertia, CG, trim, propulsion), in TOML.

Every quantity carries its unit in its key (``mass_kg``, ``airspeed_m_s``,
``alpha0_rad`` or ``alpha0_deg``); the model holds SI units and radians.
Sections (all but ``[mass]`` and ``[flight]`` optional; README.md's "The airframe file" has every key
with its unit and default in a table, which ``tests/test_airframe_docs.py`` holds to the fields here)::

    name = "UX-6"  (the model's name, default "airframe")
    [mass]         mass_kg, Ix_kg_m2, Iy_kg_m2, Iz_kg_m2, Ixz_kg_m2 (default 0): about the CG, body axes
    [reference]    S_m2, cbar_m, b_m       (default: the DATCOM output's reference)
                   xcg_m, zcg_m            the CG in DATCOM's axes: the card's origin, x aft, z up
                                           (default: DATCOM's moment reference, its XCG, ZCG)
    [flight]       airspeed_m_s, altitude_m (geometric, as DATCOM's ALT; default 0), density_kg_m3
                   (default the U.S. Standard Atmosphere 1976 at altitude_m, -5 to 86 km), g_m_s2 (default 9.80665),
                   gamma_rad|_deg (flight-path angle, default 0), delta_f_rad|_deg (flap, default 0):
                   the trim datcomkit.trim solves (alpha, elevator, throttle); mach (default V over
                   the standard atmosphere's speed of sound at altitude_m); alpha0_rad|_deg, theta0_rad|_deg,
                   phi0_rad|_deg, delta_e0_rad|_deg: a given point, for linearize(at="given") and
                   the "paper" method
    [propulsion]   law = "constant" (T = dT thrust_max_N; default the weight) or "propeller" (seed
                   000's law, with S_prop_C_prop_m2 and k_m_s); thrust_z_m (the thrust line below
                   the CG, default 0); for the "paper" method S_prop_C_prop_m2 (or S_prop_m2 and
                   C_prop), k2_delta_T (or k_m_s and delta_T), or X_dT_m_s2; the JSBSim aircraft's
                   engine = "thrust_law" (default: the law above, flown exactly) | "piston" | "electric" (a
                   propeller, :mod:`datcomkit.targets.jsbsim_engines`) with power_W (shaft power at full
                   throttle, required), propeller_diameter_m (default Raymer's 22 in x (power/hp)^(1/4),
                   with a known rpm a tip speed of at most 290 m/s), propeller_rpm (default 2700 for a
                   piston, for an electric motor the rpm of a power coefficient 0.04) and, piston only,
                   fuel_kg (default 10 % of mass_kg, which includes it)
    [gear]         type = "tricycle" | "taildragger" | "none" (launch = "hand" | "catapult",
                   launch_speed_m_s); nose_x_m, main_x_m, main_y_m, tail_x_m, ground_z_m (DATCOM's
                   axes), static_compression_m, damping_ratio: the JSBSim aircraft's landing gear
                   (default: a tricycle placed from the card's geometry, :mod:`datcomkit.aero.gear`)
    [coefficients] terms of the model by the names of :mod:`datcomkit.vocabulary` (CL0, CLa, Cmq,
                   Clp, Cnda, ...; seed 000's CMq, CMa, ... are accepted as aliases), per radian;
                   they are constant over alpha and Mach and override DATCOM's (source "given")

Coefficient names are case sensitive: ``CL...`` is lift, ``Cl...`` rolling moment.
Values are TOML numbers and finite: ``nan``, ``inf``, ``"2.5"`` or ``true`` in place of a
number are errors, not read as some number.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path
from typing import Any, Literal

from pydantic import ConfigDict, Field, ValidationError, field_validator, model_validator

from .. import vocabulary
from ..base import Frozen
from ..errors import DatcomError
from ..sizes import MAX_AIRFRAME_BYTES, read_bytes
from .atmosphere import GRAVITY, density

# The vocabulary's names a value can be given for: every coefficient but DATCOM's tables over
# alpha or a deflection (CL, CD, Cm and the increment tables) and the sums CY, Cl, Cn, which have
# no single value.
COEFFICIENT_NAMES = tuple(name for name in vocabulary.NAMES
                          if name not in ("CL", "CD", "Cm", *vocabulary.SUMS) and "_" not in name)


class AirframeError(DatcomError):
    """An airframe file that is missing a value or holds an impossible one."""


class _Finite(Frozen):
    """A part of an airframe file: numbers are TOML numbers (not strings or booleans) and finite."""

    model_config = ConfigDict(allow_inf_nan=False, strict=True)


class Mass(_Finite):
    """Mass [kg] and inertia about the body axes through the CG [kg m^2]."""

    mass: float = Field(alias="mass_kg", gt=0)
    Ix: float = Field(alias="Ix_kg_m2", gt=0)
    Iy: float = Field(alias="Iy_kg_m2", gt=0)
    Iz: float = Field(alias="Iz_kg_m2", gt=0)
    Ixz: float = Field(0.0, alias="Ixz_kg_m2")

    @model_validator(mode="after")
    def _positive_definite(self) -> Mass:
        # The lateral equations divide by Ix Iz - Ixz^2 (the primed derivatives of Table 4).
        if self.Ixz * self.Ixz >= self.Ix * self.Iz:
            raise ValueError(f"Ixz {self.Ixz:g} is too large for Ix {self.Ix:g} and Iz {self.Iz:g}: Ixz^2 must be "
                             "smaller than Ix Iz (no rigid body has a larger product of inertia)")
        return self


class Reference(_Finite):
    """Reference area [m^2], chord [m], span [m] and the CG [m] in DATCOM's axes (x aft, z up); None: DATCOM's."""

    S: float | None = Field(None, alias="S_m2", gt=0)
    cbar: float | None = Field(None, alias="cbar_m", gt=0)
    b: float | None = Field(None, alias="b_m", gt=0)
    xcg: float | None = Field(None, alias="xcg_m")
    zcg: float | None = Field(None, alias="zcg_m")


def _angles(data: dict[str, Any], names: tuple[str, ...]) -> dict[str, Any]:
    """Turn ``<name>_deg`` keys into ``<name>_rad``; both given is an error."""
    data = dict(data)
    for name in names:
        if f"{name}_deg" in data:
            if f"{name}_rad" in data:
                raise ValueError(f"give {name}_rad or {name}_deg, not both")
            degrees = data.pop(f"{name}_deg")
            if isinstance(degrees, bool) or not isinstance(degrees, (int, float)) or not math.isfinite(degrees):
                raise ValueError(f"{name}_deg must be a finite number of degrees, not {degrees!r}")
            data[f"{name}_rad"] = math.radians(degrees)
    return data


class Flight(_Finite):
    """The trim / flight condition the model is linearised about (SI, radians)."""

    airspeed: float = Field(alias="airspeed_m_s", gt=0)
    alpha0: float | None = Field(None, alias="alpha0_rad")
    theta0: float | None = Field(None, alias="theta0_rad")
    phi0: float = Field(0.0, alias="phi0_rad")
    delta_e0: float = Field(0.0, alias="delta_e0_rad")
    altitude: float = Field(0.0, alias="altitude_m")
    rho: float | None = Field(None, alias="density_kg_m3", gt=0)
    g: float = Field(GRAVITY, alias="g_m_s2", gt=0)
    mach: float | None = Field(None, ge=0)
    gamma: float = Field(0.0, alias="gamma_rad")  # flight-path angle of the trim, climb positive
    delta_f: float = Field(0.0, alias="delta_f_rad")  # flap setting of the trim

    @model_validator(mode="after")
    def _physical(self) -> Flight:
        """Refuse a condition no aircraft flies in: faster than 12 km/s (past orbital speed), Mach above 40,
        air thinner than 1e-12 kg/m^3 (above 400 km) or denser than 10 kg/m^3 (air is 1.2 at sea level),
        gravity above 100 m/s^2, a flight-path angle or bank past 90 deg."""
        limits = [(self.airspeed <= 12000.0, f"airspeed_m_s {self.airspeed:g} is faster than 12 km/s: past orbital "
                   "speed, no flight in an atmosphere"),
                  (self.mach is None or self.mach <= 40.0, f"mach {self.mach} is above 40: no atmospheric flight"),
                  (self.rho is None or 1e-12 <= self.rho <= 10.0, f"density_kg_m3 {self.rho:g} is no air an "
                   "aircraft flies in (1e-12 to 10 kg/m^3; 1.225 at sea level)" if self.rho is not None else ""),
                  (self.g <= 100.0, f"g_m_s2 {self.g:g} is above 100 m/s^2 (9.81 on earth)"),
                  (abs(self.gamma) <= math.pi / 2, f"gamma {math.degrees(self.gamma):g} deg is past 90 deg"),
                  (abs(self.phi0) <= math.pi / 2, f"phi0 {math.degrees(self.phi0):g} deg is past 90 deg")]
        problems = [why for ok, why in limits if not ok]
        if problems:
            raise ValueError("; ".join(problems))
        return self

    @model_validator(mode="before")
    @classmethod
    def _degrees(cls, data: Any) -> Any:
        names = ("alpha0", "theta0", "phi0", "delta_e0", "gamma", "delta_f")
        return _angles(data, names) if isinstance(data, dict) else data

    @property
    def density(self) -> float:
        """The given air density, else the standard atmosphere's (U.S. 1976) at the geometric altitude [kg/m^3]."""
        return self.rho if self.rho is not None else density(self.altitude)

    @property
    def alpha(self) -> float:
        """The trim angle of attack [rad]: alpha0, else theta0 (level flight), else 0."""
        if self.alpha0 is not None:
            return self.alpha0
        return self.theta0 if self.theta0 is not None else 0.0

    @property
    def theta(self) -> float:
        """The trim pitch angle [rad]: theta0, else alpha0 (level flight)."""
        return self.theta0 if self.theta0 is not None else self.alpha


class Propulsion(_Finite):
    """The thrust: along the body x axis, through the CG or ``thrust_z_m`` below it, T = dT T_max (``law``
    "constant", T_max ``thrust_max_N``: default the weight), or seed 000's propeller law
    T = 1/2 rho S_prop C_prop [(k dT)^2 - V^2] (``law = "propeller"``: S_prop_C_prop and k).

    Seed 000's Table 3 (the "paper" linear model) reads the propeller's constants as it prints them:
    X_u gets -rho S_prop C_prop u/m, X_dT = rho S_prop C_prop k^2 dT / m (``k2_delta_T``), or ``X_dT_m_s2``.

    ``engine`` is what the JSBSim aircraft flies: "thrust_law" (the default) the law above, exactly; "piston" or
    "electric" a fixed-pitch propeller turned by a JSBSim engine of ``power_W`` [W], whose thrust is then the
    propeller's, not the law's (:mod:`datcomkit.targets.jsbsim_engines` states every default and rule).
    """

    law: Literal["constant", "propeller"] = "constant"
    thrust_max: float | None = Field(None, alias="thrust_max_N", gt=0)
    thrust_z: float = Field(0.0, alias="thrust_z_m")

    S_prop_C_prop: float | None = Field(None, alias="S_prop_C_prop_m2", ge=0)
    S_prop: float | None = Field(None, alias="S_prop_m2", ge=0)
    C_prop: float | None = Field(None, ge=0)
    k2_delta_T: float | None = Field(None, ge=0)
    k: float | None = Field(None, alias="k_m_s", ge=0)
    delta_T: float | None = Field(None, ge=0)
    X_dT: float | None = Field(None, alias="X_dT_m_s2")

    # The JSBSim aircraft's engine (datcomkit.targets.jsbsim_engines); "thrust_law" flies the law above exactly.
    engine: Literal["thrust_law", "piston", "electric"] = "thrust_law"
    power: float | None = Field(None, alias="power_W", gt=0)  # W, shaft power at full throttle
    propeller_diameter: float | None = Field(None, alias="propeller_diameter_m", gt=0)  # m
    propeller_rpm: float | None = Field(None, gt=0)  # rev/min at the design point
    fuel: float | None = Field(None, alias="fuel_kg", gt=0)  # kg, piston only; part of [mass] mass_kg

    @model_validator(mode="after")
    def _engine(self) -> Propulsion:
        """power_W is required by a piston or electric engine; the engine keys are refused without one, and
        fuel_kg without a piston, so that a key that changes nothing is not taken for one that does."""
        given = [key for key, value in (("power_W", self.power), ("propeller_diameter_m", self.propeller_diameter),
                                        ("propeller_rpm", self.propeller_rpm), ("fuel_kg", self.fuel))
                 if value is not None]
        if self.engine == "thrust_law":
            if given:
                raise ValueError(f"{', '.join(given)}: for engine = \"piston\" or \"electric\" (the JSBSim "
                                 "aircraft's propeller); engine = \"thrust_law\" (the default) flies the thrust law")
        elif self.power is None:
            raise ValueError(f"engine = \"{self.engine}\" needs power_W, the shaft power at full throttle [W]")
        elif self.engine == "electric" and self.fuel is not None:
            raise ValueError("fuel_kg is a piston engine's fuel: an electric motor burns none")
        return self

    @property
    def thrust_constant(self) -> float:
        """k^2 * dT [m^2/s^2]: given, or from k [m/s] and dT (0 without a propeller model)."""
        if self.k2_delta_T is not None:
            return self.k2_delta_T
        if self.k is not None and self.delta_T is not None:
            return self.k ** 2 * self.delta_T
        return 0.0

    @property
    def area_coefficient(self) -> float:
        """S_prop * C_prop [m^2] (0 without a propeller model)."""
        if self.S_prop_C_prop is not None:
            return self.S_prop_C_prop
        if self.S_prop is not None and self.C_prop is not None:
            return self.S_prop * self.C_prop
        return 0.0


class Gear(_Finite):
    """The landing gear of the JSBSim aircraft (:mod:`datcomkit.aero.gear`), in DATCOM's axes [m] (card origin,
    x aft, z up; ``main_y_m`` the half-track).  Each place not given is taken from the card's geometry.

    ``type`` "tricycle" (nose wheel) or "taildragger" (tail wheel); "none" for an aircraft launched by hand or
    by catapult (``launch``), whose JSBSim script then starts it in the air at ``launch_speed_m_s`` (default
    the trim airspeed).  ``static_compression_m`` is each leg's deflection under its share of the weight (the
    spring is sized from it), ``damping_ratio`` each leg's fraction of critical damping.
    """

    kind: Literal["tricycle", "taildragger", "none"] = Field("tricycle", alias="type")
    nose_x: float | None = Field(None, alias="nose_x_m")
    main_x: float | None = Field(None, alias="main_x_m")
    main_y: float | None = Field(None, alias="main_y_m", gt=0)
    tail_x: float | None = Field(None, alias="tail_x_m")
    ground_z: float | None = Field(None, alias="ground_z_m")
    static_compression: float | None = Field(None, alias="static_compression_m", gt=0)
    damping_ratio: float = Field(0.6, gt=0, le=2.0)
    launch: Literal["hand", "catapult"] | None = None
    launch_speed: float | None = Field(None, alias="launch_speed_m_s", gt=0)

    @model_validator(mode="after")
    def _consistent(self) -> Gear:
        if self.kind == "none":
            wheels = [key for key, value in (("nose_x_m", self.nose_x), ("main_x_m", self.main_x),
                                             ("main_y_m", self.main_y), ("tail_x_m", self.tail_x)) if value is not None]
            if wheels:
                raise ValueError(f"type = \"none\" has no wheels to place: {', '.join(wheels)} given")
        elif self.launch is not None or self.launch_speed is not None:
            raise ValueError(f"launch and launch_speed_m_s are for type = \"none\" (a {self.kind} takes off)")
        if self.kind == "tricycle" and self.tail_x is not None:
            raise ValueError("tail_x_m is a taildragger's tail wheel: a tricycle has a nose wheel (nose_x_m)")
        if self.kind == "taildragger" and self.nose_x is not None:
            raise ValueError("nose_x_m is a tricycle's nose wheel: a taildragger has a tail wheel (tail_x_m)")
        return self


class Airframe(_Finite):
    """An airframe file, validated (see the module docstring for the keys and units)."""

    name: str = "airframe"
    mass: Mass
    reference: Reference = Reference()
    flight: Flight
    propulsion: Propulsion = Propulsion()
    gear: Gear | None = None  # None: no [gear] section, a tricycle placed from the card's geometry
    coefficients: dict[str, float] = {}
    source: str | None = None

    @model_validator(mode="after")
    def _fuel_in_mass(self) -> Airframe:
        fuel = self.propulsion.fuel
        if fuel is not None and not fuel < self.mass.mass:
            raise ValueError(f"[propulsion] fuel_kg {fuel:g} is not less than [mass] mass_kg {self.mass.mass:g}: "
                             "mass_kg is the aircraft with its fuel")
        return self

    @field_validator("coefficients", mode="before")
    @classmethod
    def _vocabulary(cls, value: Any) -> Any:
        """Coefficient names as the vocabulary spells them; unknown names and two spellings of one are errors."""
        if not isinstance(value, dict):
            return value
        names: dict[str, str] = {}
        unknown, twice = [], []
        for key in value:
            try:
                name = vocabulary.canonical(key)
            except vocabulary.UnknownCoefficient as error:
                unknown.append(str(error))
                continue
            if name not in COEFFICIENT_NAMES:
                unknown.append(f"{key} (a table of DATCOM's or a sum of terms, which has no single value: give "
                               "its terms, its slope or its value at alpha 0)")
            elif name in names:
                twice.append(f"{names[name]} and {key} (both {name})")
            else:
                names[name] = key
        if unknown:
            raise ValueError(f"unknown coefficient(s): {', '.join(sorted(unknown))}")
        if twice:
            raise ValueError(f"the same coefficient given twice: {'; '.join(twice)}")
        return {name: value[key] for name, key in names.items()}


def loads_airframe(text: str, source: str | None = None) -> Airframe:
    """An airframe from TOML text."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise AirframeError(f"not valid TOML: {error}", file=source) from None
    except RecursionError:  # tomllib recurses into nested arrays and tables
        raise AirframeError("not an airframe file: its arrays or tables are nested too deeply", file=source) from None
    try:
        return Airframe.model_validate({**data, "source": source})
    except ValidationError as error:
        problems = "; ".join(f"{'.'.join(str(p) for p in e['loc']) or 'file'}: {e['msg']}"
                             for e in error.errors())
        raise AirframeError(f"invalid airframe: {problems}", file=source) from None


def load_airframe(path: str | Path) -> Airframe:
    """Read the airframe TOML file at ``path``."""
    path = Path(path)
    data = read_bytes(path, "airframe file", MAX_AIRFRAME_BYTES)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise AirframeError(f"not UTF-8 text (TOML is UTF-8): byte {data[error.start]:#04x} at offset {error.start}",
                            file=str(path)) from None
    return loads_airframe(text, source=str(path))
