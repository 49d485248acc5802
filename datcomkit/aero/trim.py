"""The flight condition a bare DATCOM output is linearised about, when no airframe file gives one.

The rule (every value it sets is reported as defaulted):

* airspeed, altitude and Mach number are those of the basic case's first page
  (DATCOM's first flight condition; the airspeed from the Mach number and the
  temperature when DATCOM printed none);
* the air density is the printed pressure over R times the printed temperature
  (ISA at the altitude when either is missing);
* the trim angle of attack is that of level flight, W = qbar S CL(alpha), found on
  the compiled CL table at that Mach number (the lowest alpha where the table
  crosses the required CL); with no crossing inside the table there is no trim
  and no linear model;
* mass and inertia are the compiled model's (FLTCON WT and radii of gyration);
  no propeller model (thrust derivatives 0).
"""

from __future__ import annotations

import itertools
import math

from pydantic import ValidationError

from ..derive.airframe import Airframe
from ..derive.atmosphere import GAS_CONSTANT, GRAVITY, isa, speed_of_sound
from ..errors import DatcomError
from ..output.model import Page
from .model import Lookup, MassProperties



def level_flight_alpha(cl: Lookup, mach: float, cl_required: float) -> float | None:
    """The lowest alpha [rad] of the table where CL(alpha, mach) = ``cl_required``, or None."""
    alphas = cl.breakpoints[0]
    values = [cl(a, mach) for a in alphas]
    for (a0, v0), (a1, v1) in itertools.pairwise(zip(alphas, values)):
        if (v0 - cl_required) * (v1 - cl_required) <= 0.0 and v0 != v1:
            return a0 + (cl_required - v0) * (a1 - a0) / (v1 - v0)
    return None


def default_airframe(name: str, page: Page, S: float, cbar: float, b: float, mass: MassProperties,
                     cl: Lookup | None) -> tuple[Airframe | None, str]:
    """The airframe of the rule above and a sentence saying how it was made (None: why not)."""
    si = page.condition.to_si()
    V, h, M = si["velocity"], si["altitude"], si["mach"]
    h = h if math.isfinite(h) else 0.0
    p, T = si["pressure"], si["temperature"]
    if not (math.isfinite(p) and math.isfinite(T) and p > 0.0 and T > 0.0):
        try:
            T, p, _ = isa(h)
        except DatcomError as error:
            return None, f"no airframe file, and no air density for a trim point: {error.message}"
    rho = p / (GAS_CONSTANT * T)
    if not (math.isfinite(V) and V > 0.0) and math.isfinite(M) and M > 0.0:
        V = M * speed_of_sound(T)  # DATCOM printed the Mach number only
    if not (math.isfinite(V) and V > 0.0):
        return None, "no airframe file, and DATCOM printed no airspeed or Mach number for a trim point"
    if cl is None:
        return None, "no airframe file, and no CL table to find a level-flight trim on"
    dynamic_force = 0.5 * rho * V * V * S  # N per unit CL
    if not (math.isfinite(dynamic_force) and dynamic_force > 0.0):
        return None, f"no airframe file, and DATCOM's first flight condition gives qbar S = {dynamic_force:g} N"
    cl_required = mass.mass * GRAVITY / dynamic_force
    alpha = level_flight_alpha(cl, M if math.isfinite(M) else 0.0, cl_required)
    if alpha is None:
        return None, (f"no airframe file, and level flight at {V:.4g} m/s needs CL {cl_required:.4g}, "
                      "which the CL table does not reach")
    try:
        airframe = _trim_airframe(name, mass, S, cbar, b, V, alpha, h, rho, M)
    except ValidationError as error:
        problems = "; ".join(f"{'.'.join(str(p) for p in e['loc'])}: {e['msg']}" for e in error.errors())
        return None, f"no airframe file, and DATCOM's first flight condition gives no usable trim point: {problems}"
    return airframe, (f"defaulted trim: DATCOM's first flight condition (V {V:.4g} m/s, h {h:.4g} m, "
                      f"rho {rho:.4g} kg/m^3), level flight CL {cl_required:.4g} at alpha "
                      f"{math.degrees(alpha):.3g} deg; mass and inertia as compiled")


def _trim_airframe(name: str, mass: MassProperties, S: float, cbar: float, b: float, V: float, alpha: float,
                   h: float, rho: float, M: float) -> Airframe:
    return Airframe.model_validate({
        "name": name,
        "mass": {"mass_kg": mass.mass, "Ix_kg_m2": mass.Ix, "Iy_kg_m2": mass.Iy, "Iz_kg_m2": mass.Iz,
                 "Ixz_kg_m2": mass.Ixz},
        "reference": {"S_m2": S, "cbar_m": cbar, "b_m": b},
        "flight": {"airspeed_m_s": V, "alpha0_rad": alpha, "altitude_m": h,
                   "density_kg_m3": rho, **({"mach": M} if math.isfinite(M) else {})},
    })
