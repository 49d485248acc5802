"""The numbers of the JSBSim take-off and launch scripts: speeds, the climb attitude and a pitch hold's gains.

SI units and radians; the scripts convert.  At sea level in the standard atmosphere (rho0 = 1.225 kg/m^3),
from the model itself:

* the stall speed V_s = sqrt(2 W / (rho0 S CL_max)), CL_max the largest CL of the clean model over its alpha
  breakpoints at its lowest Mach number (DATCOM's CL(alpha) table: its last rows are past the stall when
  DATCOM computed them, else the table's largest value, which gives a higher V_s than the aircraft's);
* the rotation speed V_R = 1.15 V_s (a take-off run), the climb attitude theta_c = 8 deg;
* the pitch hold the scripts engage from rotation (or launch) on: elevator command =
  K_theta (theta - theta_c) + K_q q (nose up negative, as delta_e trailing edge down is nose down),
  sized on the elevator's pitch acceleration at V_R, M_de = qbar S c Cm_de / Iy (Cm_de the model's slope
  about the CG at alpha 0), for a natural frequency of :data:`OMEGA` and a damping ratio :data:`ZETA`, the
  attitude gain raised by the airframe's own pitch stiffness M_alpha (so that a stiff airframe does not leave
  the hold without authority: its steady attitude error is then at most half the open loop's);
* a wing leveller in the same scripts: aileron command = K_phi phi + K_p p, sized likewise on the
  aileron's roll acceleration qbar S b Cl_da / Ix for :data:`ROLL_OMEGA` (none without an aileron term).

The gains are per radian of the command's travel (the command is normalised: -1..1 is the surface's travel).
"""

from __future__ import annotations

import math

from ..aero.model import AeroModel, Controls, State
from ..derive.atmosphere import SEA_LEVEL_DENSITY
from ..errors import EmitError

ROTATION_FACTOR = 1.15
CLIMB_ATTITUDE = math.radians(8.0)
OMEGA = 2.0  # rad/s
ZETA = 0.8
STEP = math.radians(1.0)  # rad: the elevator step of Cm_de's central difference


NOMINAL_ALPHAS = tuple(math.radians(a) for a in range(-5, 16))  # rad: a model without alpha tables


def _alphas(model: AeroModel) -> tuple[float, ...]:
    """The alpha breakpoints [rad] of the model's lift (the trim's :func:`~datcomkit.derive.trim.lift_alphas`: CL is
    linear between them); -5..15 deg by 1 deg for a lift of constant slopes (no stall in it: its CL at 15 deg is
    then taken as CL_max)."""
    from ..derive.trim import SEARCH, lift_alphas

    found = lift_alphas(model)
    return NOMINAL_ALPHAS if found == list(SEARCH) else tuple(found)


def _lift(model: AeroModel, alpha: float, mach: float) -> float:
    return model.coefficients(State(alpha=alpha, V=30.0, mach=mach))["CL"]  # no rates: V does not enter


def level_alpha(model: AeroModel, speed: float, g: float) -> float:
    """The alpha [rad] of level flight at ``speed`` [m/s] at sea level (CL = W / (qbar S): the trim's
    :func:`~datcomkit.derive.trim.level_flight_alpha`); the one of largest CL when none lifts the weight."""
    from ..derive.trim import level_flight_alpha

    mach = min(model.machs) if model.machs else 0.1
    needed = model.mass.mass * g / (0.5 * SEA_LEVEL_DENSITY * speed ** 2 * model.S)
    found = level_flight_alpha(model, mach, speed, needed)
    if found is not None:
        return found
    alphas = _alphas(model)
    return max(alphas, key=lambda alpha: _lift(model, alpha, mach))


def plan(model: AeroModel, g: float) -> dict[str, float]:
    """V_s, V_R [m/s], theta_c [rad], K_theta [1/rad], K_q [s/rad] (of the normalised command) of ``model``."""
    mach = min(model.machs) if model.machs else 0.1
    cl_max = max(_lift(model, a, mach) for a in _alphas(model))
    if not cl_max > 0.0:
        raise EmitError("no take-off speeds: the model's CL is nowhere positive over its alpha breakpoints")
    weight = model.mass.mass * g
    v_stall = math.sqrt(2.0 * weight / (SEA_LEVEL_DENSITY * model.S * cl_max))
    v_rotate = ROTATION_FACTOR * v_stall
    state = State(V=v_rotate, mach=mach)
    qbar = 0.5 * SEA_LEVEL_DENSITY * v_rotate ** 2 * model.S
    cm_de = _slope(model, state, "Cm", "delta_e")
    cm_a = (_moment(model, state, "Cm", STEP) - _moment(model, state, "Cm", -STEP)) / (2.0 * STEP)
    travel = model.limit("delta_e")
    pitch = qbar * model.cbar * abs(cm_de) / model.mass.Iy  # 1/s^2 per rad of elevator
    stiffness = qbar * model.cbar * abs(cm_a) / model.mass.Iy  # 1/s^2 per rad of alpha: the airframe's own
    if not (pitch > 0.0 and travel > 0.0):
        raise EmitError("no pitch hold for the scripts: the model's elevator moves no pitching moment")
    out = {"v_stall": v_stall, "v_rotate": v_rotate, "theta_climb": CLIMB_ATTITUDE, "cl_max": cl_max,
           "k_theta": (OMEGA ** 2 + stiffness) / pitch / travel * math.copysign(1.0, -cm_de),
           "k_q": 2.0 * ZETA * OMEGA / pitch / travel * math.copysign(1.0, -cm_de)}
    cl_da = _slope(model, state, "Cl", "delta_a")
    aileron = model.limit("delta_a")
    roll = qbar * model.b * abs(cl_da) / model.mass.Ix  # 1/s^2 per rad of aileron
    if roll > 0.0 and aileron > 0.0:  # a wing leveller: aileron command = K_phi phi + K_p p
        out.update(k_phi=ROLL_OMEGA ** 2 / roll / aileron * math.copysign(1.0, -cl_da),
                   k_p=2.0 * ZETA * ROLL_OMEGA / roll / aileron * math.copysign(1.0, -cl_da))
    return out


ROLL_OMEGA = 3.0  # rad/s


def _slope(model: AeroModel, state: State, coefficient: str, control: str) -> float:
    """d coefficient / d control [per rad] at ``state``, a central difference of :data:`STEP`."""
    up = model.coefficients(state, Controls(**{control: STEP}))[coefficient]
    down = model.coefficients(state, Controls(**{control: -STEP}))[coefficient]
    return (up - down) / (2.0 * STEP)


def _moment(model: AeroModel, state: State, coefficient: str, alpha: float) -> float:
    return model.coefficients(state.model_copy(update={"alpha": alpha}))[coefficient]
