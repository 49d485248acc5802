"""The JSBSim aircraft's optional engine: a piston engine or an electric motor turning a fixed-pitch propeller.

With the airframe file's ``[propulsion] engine = "piston"`` or ``"electric"`` the JSBSim target
(:mod:`datcomkit.targets.jsbsim`) writes, in JSBSim's own formats, instead of the model's thrust law::

    aircraft/<name>/engine/datcomkit_piston.xml      <piston_engine>    (engine = "piston")
    aircraft/<name>/engine/datcomkit_electric.xml    <electric_engine>  (engine = "electric")
    aircraft/<name>/engine/datcomkit_propeller.xml   <propeller>: C_THRUST(J), C_POWER(J)

and, for the piston, a fuel tank in the aircraft file's ``<propulsion>``.  The thrust is then the
propeller's at its own rpm (an RPM state, JSBSim's engine and propeller dynamics), not the model's
law: **JSBSim's trim is no longer datcomkit's** (the aircraft file, every emitted banner and
``convert``'s summary say so).  The throttle is ``fcs/throttle-cmd-norm[0]`` (0..1, the position
follows the command).

**The design point** is full power ``power_W`` at ``propeller_rpm`` (n, rev/s = rpm / 60) at the
airframe's ``airspeed_m_s`` V in sea-level air (rho0 = 1.225 kg/m^3, where engines are rated):
the design advance ratio J_d = V / (n D) and the design power coefficient
C_P,d = power / (rho0 n^3 D^5), so that the propeller absorbs the engine's power at its rpm there.

**Defaults** (each stated in the emitted XML and listed as defaulted in the banner):

* ``propeller_diameter_m``: D. P. Raymer, *Aircraft Design: A Conceptual Approach*, sec. 10.4, for a
  two-blade propeller D = 22 in x (power / 1 hp)^(1/4) (1 hp = 745.7 W, JSBSim's); when the rpm is
  known first (a piston's, or a given ``propeller_rpm``) at most 290 m/s / (pi n) (Raymer's 950 ft/s
  tip speed of a metal propeller);
* ``propeller_rpm``: piston 2700 rpm (the rated speed of the direct-drive aircraft engine, Lycoming
  O-360 / IO-540); electric: the rpm at which C_P,d = 0.04, n = (power / (rho0 0.04 D^5))^(1/3),
  the design power coefficient of a piston default (the Navion's 205 hp at 2700 rpm on Raymer's
  diameter: 0.038), since a motor is matched to its propeller and has no rated speed of its own;
* ``fuel_kg`` (piston): 10 % of ``mass_kg``.  ``mass_kg`` is the aircraft with its fuel: JSBSim's
  empty weight is mass_kg - fuel_kg and the full tank is at the CG (so the CG and the inertia are
  the airframe file's with a full tank).

**The propeller** (:func:`propeller`), two blades, fixed pitch.  Five numbers fix its C_T(J), C_P(J):

* C_P(J_d) = C_P,d (the design point above);
* C_T(J_d) = eta_d C_P,d / J_d, with the design efficiency eta_d = 0.85 x eta_i: eta_i the ideal
  (momentum theory) efficiency at the design thrust, eta_i = 2 / (1 + sqrt(1 + T / (1/2 rho0 V^2 A))),
  T = eta_d power / V, A = pi D^2 / 4 (solved by iteration), and 0.85 the blades' profile and swirl
  losses (B. W. McCormick, *Aerodynamics, Aeronautics and Flight Mechanics*, ch. 6: peak efficiencies
  of 0.8-0.85 where eta_i is 0.9-0.95);
* C_P(0) = 1.3 C_P,d: a fixed-pitch propeller turns slower at rest than at its design point; an
  engine of constant torque (power ~ n) turns it at (1 / 1.3)^(1/2) = 88 % of its rated rpm there,
  2370 of 2700 rpm (a fixed-pitch Cessna 172's static rpm is 2300-2420);
* C_T(0) from the static figure of merit FM = 0.75 (momentum theory, T0 = (FM P0)^(2/3) (2 rho A)^(1/3)):
  C_T(0) = (FM sqrt(pi / 2) C_P(0))^(2/3);
* zero thrust at J_0 = 1.25 J_d, where C_P(J_0) = 0.25 C_P,d (the blades' profile drag): a
  fixed-pitch propeller's peak efficiency lies near 0.8 of its zero-thrust advance ratio, and a
  quarter of its design power is absorbed there (APC's published data of its 18x8E: zero thrust at
  J = 0.587, peak efficiency near 0.45, C_P 0.004 there against 0.0155 at 0.45).

Each coefficient is the cubic C(J) = C(0) + a J^2 + b J^3 through its three points, flat at rest
(dC/dJ = 0 at J = 0, as measured coefficients are), tabulated at steps of J_0 / 10 to 1.2 J_0
(past J_0 thrust and power are negative: the propeller windmills; JSBSim holds the last row
beyond).  Its peak efficiency is near J_d (0.785 at 0.88 J_d for the Navion), its static figure of
merit 0.75.  The moment of inertia ixx = m D^2 / 12 (two slender blades tip to tip) with the
propeller's mass m = 2 kg/m^3 x D^3 (a 74 in, 1.88 m, fixed-pitch metal propeller weighs about
13 kg); it sets only how fast the rpm follows the throttle (about 1.5 s for the Navion).  Refused:
a static thrust coefficient not above the design one (a propeller loaded too heavily at its design
point: a larger diameter or less power) and a helical tip speed at the design point at or above
the sea-level speed of sound (340.294 m/s).

**The piston engine** (``<piston_engine>``, JSBSim's FGPiston): maxhp = power_W / 745.7, maxrpm =
idem the propeller's rpm (direct drive, gear ratio 1), displacement 2 in^3 per hp (the Lycoming
O-320, O-360, IO-540 and Continental O-200 make 0.5 hp per in^3), bore and stroke JSBSim's
defaults (an O-360's 5.125 in, 4.375 in) scaled by (displacement / 360 in^3)^(1/3), idle at
600/2700 of maxrpm, static friction 1.5 hp per 200 hp (JSBSim's O-360 default, in proportion),
manifold pressure 10 inHg closed to 28.5 inHg open (29.92 inHg ambient less the intake's loss),
throttle 0.1 (idle stop) to 1; JSBSim sizes its fuel consumption (ISFC) from these so that it
makes maxhp at maxrpm at sea level.  **To run it** JSBSim needs spark (magnetos), fuel (mixture,
a tank) and a starter or an rpm above 0.8 idle: after ``run_ic()`` set ``propulsion/set-running``
to -1 (all engines: magnetos both, mixture 1, the propeller at twice idle rpm, running), or put
``<running> -1 </running>`` in the initialization file; by hand, ``fcs/mixture-cmd-norm[0]`` 1,
``propulsion/magneto_cmd`` 3 and ``propulsion/starter_cmd`` 1 until
``propulsion/engine[0]/set-running`` reads 1 (FlightGear does this from its
``/controls/engines/engine/{mixture,magnetos,starter}``).  The electric motor needs nothing: it
turns the propeller from rest with its power x the throttle position.
"""

from __future__ import annotations

import math
import textwrap
from dataclasses import dataclass

from ..aero.model import AeroModel
from ..derive.atmosphere import SEA_LEVEL_DENSITY, SEA_LEVEL_TEMPERATURE, speed_of_sound  # the design point's air
from ..errors import EmitError
from ..units import FOOT, INCH, POUND_MASS
from .base import comment_text
from .jsbsim import HP, SLUG_FT2, number, xml_comment

SOUND_SPEED_SEA_LEVEL = speed_of_sound(SEA_LEVEL_TEMPERATURE)  # m/s, U.S. Standard Atmosphere 1976
RAYMER_DIAMETER = 22.0 * INCH  # m per hp^(1/4): Raymer's two-blade propeller
TIP_SPEED_LIMIT = 950.0 * FOOT  # m/s: Raymer's metal-propeller tip speed (290 m/s)
PISTON_RPM = 2700.0  # rev/min
ELECTRIC_POWER_COEFFICIENT = 0.04  # C_P at the design point, for an electric motor's default rpm
PROFILE_EFFICIENCY = 0.85  # eta_d / eta_i
FIGURE_OF_MERIT = 0.75  # static
STATIC_POWER_RATIO = 1.3  # C_P(0) / C_P(J_d)
ZERO_THRUST_RATIO = 1.25  # J_0 / J_d
WINDMILL_POWER_RATIO = 0.25  # C_P(J_0) / C_P(J_d)
TABLE_STEPS = 12  # rows after J = 0, at J_0 / 10 each: to 1.2 J_0
BLADES = 2
PROPELLER_DENSITY = 2.0  # kg/m^3: propeller mass over D^3
FUEL_FRACTION = 0.10  # of mass_kg
DISPLACEMENT_PER_HP = 2.0  # in^3
O360_BORE, O360_STROKE, O360_DISPLACEMENT = 5.125, 4.375, 360.0  # in, in, in^3 (JSBSim's defaults)
IDLE_FRACTION = 600.0 / 2700.0
STATIC_FRICTION_FRACTION = 1.5 / 200.0
MANIFOLD_PRESSURE = (10.0, 28.5)  # inHg, throttle closed and open
THROTTLE_RANGE = (0.1, 1.0)
FILES = {"piston": "datcomkit_piston", "electric": "datcomkit_electric"}
PROPELLER_FILE = "datcomkit_propeller"


@dataclass(frozen=True)
class Propeller:
    """A fixed-pitch propeller sized for its design point (module docstring); SI units, rev/min."""

    diameter: float  # m
    rpm: float  # rev/min at the design point
    J_design: float
    CP_design: float
    CT_design: float
    efficiency: float  # eta_d
    CT_static: float
    CP_static: float
    J_zero: float
    rows: tuple[tuple[float, float, float], ...]  # (J, C_T, C_P)
    ixx: float  # kg m^2


def _cubic(y0: float, x1: float, y1: float, x2: float, y2: float):
    """y(x) = y0 + a x^2 + b x^3 through (x1, y1) and (x2, y2): flat at x = 0."""
    det = x1 * x1 * x2 ** 3 - x1 ** 3 * x2 * x2
    a = ((y1 - y0) * x2 ** 3 - (y2 - y0) * x1 ** 3) / det
    b = ((y2 - y0) * x1 * x1 - (y1 - y0) * x2 * x2) / det
    return lambda x: y0 + a * x * x + b * x ** 3


def design_efficiency(power: float, speed: float, diameter: float, rho: float = SEA_LEVEL_DENSITY) -> float:
    """eta_d = 0.85 eta_i, eta_i momentum theory's at the design thrust eta_d power / V (fixed point)."""
    area = math.pi * diameter * diameter / 4.0
    eta = PROFILE_EFFICIENCY
    for _ in range(100):
        loading = eta * power / speed / (0.5 * rho * speed * speed * area)
        new = PROFILE_EFFICIENCY * 2.0 / (1.0 + math.sqrt(1.0 + loading))
        if abs(new - eta) < 1e-15:
            break
        eta = new
    return eta


def propeller(kind: str, power: float, speed: float, diameter: float | None, rpm: float | None) -> tuple[
        Propeller, list[str]]:
    """The propeller for ``power`` [W] at ``speed`` [m/s] (the design point), and the defaults it took."""
    defaulted = []
    if rpm is None and kind == "piston":
        rpm = PISTON_RPM
        defaulted.append(f"propeller_rpm {rpm:g} (a direct-drive aircraft piston engine's rated speed)")
    if diameter is None:
        diameter = RAYMER_DIAMETER * (power / HP) ** 0.25
        why = "Raymer's 22 in x (power/hp)^(1/4)"
        if rpm is not None and math.pi * diameter * rpm / 60.0 > TIP_SPEED_LIMIT:
            diameter = TIP_SPEED_LIMIT / (math.pi * rpm / 60.0)
            why = f"a tip speed of {TIP_SPEED_LIMIT:.1f} m/s at {rpm:g} rpm, below Raymer's 22 in x (power/hp)^(1/4)"
        defaulted.append(f"propeller_diameter_m {diameter:.4g} ({why})")
    if rpm is None:
        rpm = 60.0 * (power / (SEA_LEVEL_DENSITY * ELECTRIC_POWER_COEFFICIENT * diameter ** 5)) ** (1.0 / 3.0)
        defaulted.append(f"propeller_rpm {rpm:.5g} (a design power coefficient of {ELECTRIC_POWER_COEFFICIENT})")
    n = rpm / 60.0
    tip = math.hypot(math.pi * n * diameter, speed)
    if not tip < SOUND_SPEED_SEA_LEVEL:
        raise EmitError(f"the propeller's helical tip speed at the design point is {tip:.4g} m/s (diameter "
                        f"{diameter:.4g} m at {rpm:.5g} rpm, {speed:g} m/s), not below the speed of sound "
                        f"({SOUND_SPEED_SEA_LEVEL:.1f} m/s): give [propulsion] a lower propeller_rpm or a smaller "
                        "propeller_diameter_m")
    J_d = speed / (n * diameter)
    CP_d = power / (SEA_LEVEL_DENSITY * n ** 3 * diameter ** 5)
    eta = design_efficiency(power, speed, diameter)
    CT_d = eta * CP_d / J_d
    CP_0 = STATIC_POWER_RATIO * CP_d
    CT_0 = (FIGURE_OF_MERIT * math.sqrt(math.pi / 2.0) * CP_0) ** (2.0 / 3.0)
    if not CT_0 > CT_d:
        raise EmitError(f"the propeller ({diameter:.4g} m at {rpm:.5g} rpm) would give more thrust per rev^2 at "
                        f"{speed:g} m/s than at rest (C_T {CT_d:.4g} against {CT_0:.4g}): it is loaded too heavily "
                        "for a fixed pitch; give [propulsion] a larger propeller_diameter_m or a lower power_W")
    J_0 = ZERO_THRUST_RATIO * J_d
    thrust = _cubic(CT_0, J_d, CT_d, J_0, 0.0)
    power_coefficient = _cubic(CP_0, J_d, CP_d, J_0, WINDMILL_POWER_RATIO * CP_d)
    steps = [J_0 * k / 10.0 for k in range(TABLE_STEPS + 1)]
    rows = tuple((J, thrust(J) if k != 10 else 0.0, power_coefficient(J))  # C_T(J_0) = 0 exactly
                 for k, J in enumerate(steps))
    mass = PROPELLER_DENSITY * diameter ** 3
    return Propeller(diameter=diameter, rpm=rpm, J_design=J_d, CP_design=CP_d, CT_design=CT_d, efficiency=eta,
                     CT_static=CT_0, CP_static=CP_0, J_zero=J_0, rows=rows,
                     ixx=mass * diameter * diameter / 12.0), defaulted


@dataclass(frozen=True)
class Engine:
    """What the JSBSim aircraft flies in place of the thrust law: the engine, its propeller and fuel [kg]."""

    kind: str  # "piston" | "electric"
    power: float  # W
    propeller: Propeller
    fuel: float | None  # kg, piston only
    defaulted: tuple[str, ...]

    @property
    def file(self) -> str:
        return FILES[self.kind]


def plan(model: AeroModel) -> Engine | None:
    """The engine of ``model``'s airframe file, None for ``engine = "thrust_law"`` (the model's law)."""
    propulsion = model.propulsion
    if propulsion.engine == "thrust_law":
        return None
    if propulsion.power is None:
        raise EmitError(f"engine = \"{propulsion.engine}\" needs [propulsion] power_W")
    if model.flight is None:
        raise EmitError(f"engine = \"{propulsion.engine}\" sizes its propeller at the airframe file's "
                        "[flight] airspeed_m_s: the model has no flight condition")
    prop, defaulted = propeller(propulsion.engine, propulsion.power, model.flight.airspeed,
                                propulsion.propeller_diameter, propulsion.propeller_rpm)
    fuel = None
    if propulsion.engine == "piston":
        fuel = propulsion.fuel
        if fuel is None:
            fuel = FUEL_FRACTION * model.mass.mass
            defaulted.append(f"fuel_kg {fuel:.4g} ({FUEL_FRACTION:.0%} of mass_kg)")
        if not fuel < model.mass.mass:
            raise EmitError(f"[propulsion] fuel_kg {fuel:g} is not less than the mass {model.mass.mass:g} kg")
    return Engine(kind=propulsion.engine, power=propulsion.power, propeller=prop, fuel=fuel,
                  defaulted=tuple(defaulted))


def notes(engine: Engine) -> list[str]:
    """Sentences for the banner and ``convert``'s summary: what JSBSim flies, that its trim is not datcomkit's,
    and the defaults taken."""
    prop = engine.propeller
    what = "a piston engine" if engine.kind == "piston" else "an electric motor"
    lines = [f"JSBSim flies {what} of {engine.power:.6g} W ({engine.power / HP:.4g} hp) turning a fixed-pitch "
             f"propeller ({prop.diameter:.4g} m, {prop.rpm:.5g} rpm at the design point): the thrust is the "
             "propeller's, not the model's thrust law, so JSBSim's trim is not comparable with datcomkit's"]
    if engine.defaulted:
        lines.append("JSBSim engine defaulted: " + "; ".join(engine.defaulted))
    return lines


def banner_notes(engine: Engine, width: int = 96) -> list[str]:
    """:func:`notes` wrapped as banner lines (the banner's width and indent)."""
    out = []
    for note in notes(engine):
        out += textwrap.wrap(comment_text("WARNING: " + note), width, subsequent_indent="    ")
    return out


def summary_lines(model: AeroModel) -> list[str]:
    """``convert``'s lines of the JSBSim engine ([] for the thrust law); a propeller that cannot be sized says so
    (the JSBSim target then fails with the same error)."""
    try:
        engine = plan(model)
    except EmitError as error:
        return [f"jsbsim engine: none can be sized ({error.message})"]
    return [f"jsbsim engine: {line}" for line in notes(engine)] if engine is not None else []


def context(engine: Engine) -> dict:
    """The templates' values (JSBSim's units, every number through ``number``) for the engine files and the
    aircraft file's ``<propulsion>``."""
    prop = engine.propeller
    speed = prop.J_design * prop.rpm / 60.0 * prop.diameter  # m/s, the design airspeed
    out = {
        "kind": engine.kind, "file": engine.file, "propeller_file": PROPELLER_FILE,
        "power_watts": number(engine.power), "power_hp": number(engine.power / HP),
        "diameter_in": number(prop.diameter / INCH), "numblades": BLADES,
        "ixx": number(prop.ixx / SLUG_FT2),
        "rows": [(number(J), number(CT), number(CP)) for J, CT, CP in prop.rows],
        "notes": [xml_comment(line) for line in notes(engine)],
        "design": xml_comment(
            f"design point: {engine.power:.6g} W at {prop.rpm:.5g} rpm, {speed:.4g} m/s in sea-level air "
            f"(1.225 kg/m^3): J_d = {prop.J_design:.4g}, C_P(J_d) = {prop.CP_design:.4g}, "
            f"C_T(J_d) = {prop.CT_design:.4g} (efficiency {prop.efficiency:.3f}); at rest C_P = {prop.CP_static:.4g}, "
            f"C_T = {prop.CT_static:.4g} (figure of merit {FIGURE_OF_MERIT}); zero thrust at J = {prop.J_zero:.4g}"),
        "inertia": xml_comment(f"ixx = m D^2 / 12, m = {PROPELLER_DENSITY:g} kg/m^3 x D^3 = "
                               f"{PROPELLER_DENSITY * prop.diameter ** 3:.4g} kg: {prop.ixx:.4g} kg m2"),
        "defaulted": [xml_comment(d) for d in engine.defaulted], "tank": None,
    }
    if engine.kind == "piston":
        hp = engine.power / HP
        displacement = DISPLACEMENT_PER_HP * hp
        scale = (displacement / O360_DISPLACEMENT) ** (1.0 / 3.0)
        out["piston"] = {"maxhp": number(hp), "maxrpm": number(prop.rpm), "idlerpm": number(IDLE_FRACTION * prop.rpm),
                         "displacement": number(displacement), "bore": number(O360_BORE * scale),
                         "stroke": number(O360_STROKE * scale),
                         "static_friction": number(STATIC_FRICTION_FRACTION * hp),
                         "minmp": number(MANIFOLD_PRESSURE[0]), "maxmp": number(MANIFOLD_PRESSURE[1]),
                         "minthrottle": number(THROTTLE_RANGE[0]), "maxthrottle": number(THROTTLE_RANGE[1])}
        out["tank"] = {"contents_lbs": number(engine.fuel / POUND_MASS),
                       "comment": xml_comment(f"fuel {engine.fuel:.6g} kg at the CG, part of mass_kg: the empty "
                                              "weight is the rest")}
    return out
