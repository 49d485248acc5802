"""From a DATCOM output (or none) and an airframe file to the linear longitudinal and lateral models."""

from __future__ import annotations

import math
from typing import Literal

from ..base import Frozen
from ..errors import DatcomError
from ..output.model import DatcomOutput
from .airframe import Airframe
from .coefficients import CoefficientSet, complete
from .derivatives import LateralPoint, LongitudinalPoint, lateral_derivatives, longitudinal_derivatives
from .statespace import LinearModel, lateral_model, longitudinal_model

LONGITUDINAL_NEEDS = ("CX0", "CXa", "CXq", "CXde", "CZ0", "CZa", "CZq", "CZde", "CM0", "CMa", "CMq", "CMde")
LATERAL_NEEDS = ("CYb", "CYp", "CYr", "CYda", "Clb", "Clp", "Clr", "Clda", "Cnb", "Cnp", "Cnr", "Cnda")
RUDDER_NEEDS = ("CYdr", "Cldr", "Cndr")
WHERE = {
    "CX": "CL and CD (DATCOM static table, or [coefficients])",
    "CZ": "CL and CD (DATCOM static table, or [coefficients])",
    "CM": "the static table's CM/CMA, or [coefficients]",
    "CMq": "DATCOM's dynamic table (DAMP card), or [coefficients]",
    "CXq": "CLq and CDq (DATCOM's dynamic table needs the DAMP card)",
    "CZq": "CLq and CDq (DATCOM's dynamic table needs the DAMP card)",
    "de": "a $SYMFLP case of the output (elevator), or [coefficients]",
    "da": "an $ASYFLP case of the output (aileron), or [coefficients]",
    "p": "DATCOM's dynamic table (DAMP card), or [coefficients]",
    "r": "DATCOM's dynamic table (DAMP card), or [coefficients]",
    "b": "DATCOM's static table, or [coefficients]",
}


class Linearization(Frozen):
    """The linear models at one trim point, with the coefficients and constants they came from."""

    longitudinal: LinearModel
    lateral: LinearModel
    coefficients: CoefficientSet
    longitudinal_point: LongitudinalPoint
    lateral_point: LateralPoint
    airframe: str


def _where(name: str) -> str:
    for key in (name, name[:3], name[-2:], name[-1:], name[:2]):
        if key in WHERE:
            return WHERE[key]
    return "[coefficients] of the airframe file"


def _require(coefficients: CoefficientSet, names: tuple[str, ...], motion: str) -> None:
    """DatcomError naming the missing coefficients, grouped by where each kind can come from."""
    missing = [name for name in names if name not in coefficients]
    if missing:
        by_source: dict[str, list[str]] = {}
        for name in missing:
            by_source.setdefault(_where(name), []).append(name)
        raise DatcomError(f"the {motion} model needs {', '.join(missing)}: "
                          + "; ".join(f"{', '.join(group)} from {where}" for where, group in by_source.items()))


def _reference(output: DatcomOutput | None, airframe: Airframe) -> tuple[float, float, float]:
    ref = airframe.reference
    printed = None
    if output is not None:
        for case in output.cases:
            for page, _ in case.tables("static"):
                if page.condition is not None:
                    printed = page.condition.to_si()
                    break
            if printed:
                break
    values = []
    for mine, theirs, what in ((ref.S, "sref", "S_m2"), (ref.cbar, "cbar", "cbar_m"), (ref.b, "blref", "b_m")):
        if mine is not None:
            values.append(mine)
        elif printed is not None and math.isfinite(printed[theirs]):
            values.append(printed[theirs])
        else:
            raise DatcomError(f"no reference {what}: give it in the airframe's [reference] section "
                              "(there is no DATCOM output to take it from)")
    return values[0], values[1], values[2]


def linearize(output: DatcomOutput | None, airframe: Airframe, *, lon_form: Literal["w", "alpha"] = "w",
              lat_form: Literal["v", "beta"] = "v", q_convention: Literal["datcom", "paper"] = "datcom",
              **completion) -> Linearization:
    """The longitudinal and lateral models of ``airframe`` at its trim, from ``output`` if given.

    The airframe's ``[coefficients]`` override DATCOM's values; without an output
    the models come from them alone.  ``completion`` is passed to
    :func:`~datcomkit.derive.coefficients.complete` (case numbers, fit ranges).
    ``q_convention`` "datcom" takes CXq, CZq, CMq per q c/(2V) (DATCOM's, and the
    compiled model's); "paper" divides as seed 000's Table 3 prints (its Eq. 15/16):
    see :mod:`datcomkit.derive.derivatives`.
    A coefficient that cannot be had raises :class:`DatcomError` naming it and
    where it could come from.
    """
    flight = airframe.flight
    coefficients = complete(output, alpha=flight.alpha, mach=flight.mach, user=airframe.coefficients,
                            **completion)
    _require(coefficients, LONGITUDINAL_NEEDS, "longitudinal")
    _require(coefficients, LATERAL_NEEDS, "lateral")
    rudder = all(name in coefficients for name in RUDDER_NEEDS)
    S, cbar, b = _reference(output, airframe)
    rho, Va = flight.density, flight.airspeed
    try:
        return _models(coefficients, airframe, S, cbar, b, rho, Va, lon_form, lat_form, q_convention, rudder)
    except ArithmeticError as error:  # finite but absurd inputs (an airspeed of 1e200 m/s) overflow
        raise DatcomError(f"the linear models overflow at this flight condition ({error}): check the airframe "
                          f"file's airspeed ({Va:g} m/s), mass and inertia", file=airframe.source) from None


def _models(coefficients: CoefficientSet, airframe: Airframe, S: float, cbar: float, b: float, rho: float,
            Va: float, lon_form: Literal["w", "alpha"], lat_form: Literal["v", "beta"],
            q_convention: Literal["datcom", "paper"], rudder: bool) -> Linearization:
    """Table 3/4 derivatives and the Eq. 13/14 models at the trim; OverflowError when they are not finite."""
    flight = airframe.flight
    lon = LongitudinalPoint(rho=rho, Va=Va, u0=Va * math.cos(flight.alpha), w0=Va * math.sin(flight.alpha),
                            S=S, cbar=cbar, m=airframe.mass.mass, Iy=airframe.mass.Iy, alpha=flight.alpha,
                            delta_e=flight.delta_e0, theta0=flight.theta, phi0=flight.phi0, g=flight.g,
                            prop_area=airframe.propulsion.area_coefficient,
                            k2_delta_T=airframe.propulsion.thrust_constant, q_convention=q_convention)
    lat = LateralPoint(QS=0.5 * rho * Va ** 2 * S, U=lon.u0, b=b, m=airframe.mass.mass, Ix=airframe.mass.Ix,
                       Iz=airframe.mass.Iz, Ixz=airframe.mass.Ixz, theta_gravity=flight.theta,
                       theta0=flight.theta, g=flight.g)
    c = coefficients.mapping()
    lon_derivatives = longitudinal_derivatives(c, lon)
    if airframe.propulsion.X_dT is not None:
        lon_derivatives["X_dT"] = airframe.propulsion.X_dT
    lat_derivatives = lateral_derivatives(c, lat, rudder=rudder)
    longitudinal = longitudinal_model(lon_derivatives, lon, lon_form)
    lateral = lateral_model(lat_derivatives, lat, lat_form)
    for model in (longitudinal, lateral):
        if not all(math.isfinite(x) for matrix in (model.A, model.B) for row in matrix for x in row):
            raise OverflowError(f"the {model.motion} matrices are not finite")
    return Linearization(longitudinal=longitudinal, lateral=lateral, coefficients=coefficients,
                         longitudinal_point=lon, lateral_point=lat, airframe=airframe.name)
