"""The JSBSim target: an aircraft folder the real JSBSim loads, flies and trims.

:func:`emit_jsbsim` returns ``{relative path: text}`` for a data root::

    aircraft/<name>/<name>.xml                     metrics, mass_balance, ground_reactions,
                                                   propulsion, flight_control; includes:
    aircraft/<name>/aero.xml                       <aerodynamics> (the model, as JSBSim functions)
    aircraft/<name>/engine/datcomkit_motor.xml     an electric engine (thrust = throttle x max)
    aircraft/<name>/engine/datcomkit_direct.xml    its direct thruster

``name`` is ``identifier(model.name).lower()``; load with
``jsbsim.FGFDMExec(<root>).load_model("<name>")``.

**Units.**  Everything is written in JSBSim's own units (ft, ft^2, lbs, slug ft^2,
in) converted here with the exact definitions (1 ft = 0.3048 m, 1 lb = 0.45359237 kg,
1 slug = 1 lbf s^2/ft), each element with its ``unit`` attribute, so none of
JSBSim's rounded conversion factors (N->LBS is 0.22482, 5e-5 off) is applied.
Tables are over radians (``aero/alpha-rad``, ``fcs/*-pos-rad``) and plain Mach
(``velocities/mach``), as in the model; every value is written with ``repr``, so it
is read back as the same double.

**The build-up** is :meth:`AeroModel.coefficients`, term for term, as pre-functions
of ``<aerodynamics>`` (evaluated in file order before the axes):

* ``aero/term/<TERM>``: each :class:`Lookup` at the current state (a ``table`` over
  alpha and, when the term has more than one Mach number, Mach as the column;
  axes with one breakpoint are dropped, a term with none left is a ``value``);
* ``aero/hat/q`` = q c/2V, ``aero/hat/p`` = p b/2V, ``aero/hat/r`` = r b/2V,
  ``aero/hat/alphadot`` = alpha-dot c/2V, from ``velocities/{p,q,r}-aero-rad_sec``,
  ``aero/alphadot-rad_sec``, ``metrics/{cbarw,bw}-ft`` and ``velocities/vt-fps``.
  They are computed here rather than taken from ``aero/ci2vel`` / ``aero/bi2vel``
  because JSBSim updates those two only after the pre-functions have run
  (FGAerodynamics::Run), so a pre-function would see the previous frame's c/2V;
* ``aero/coefficient/{CL,CD,Cm,CY,Cl,Cn}``: the six totals, e.g.
  CL = CL(a, M) + CLq q^ + CLad ad^ + dCL(de).

The deflections are ``fcs/elevator-pos-rad`` (delta_e, DATCOM's symmetric device,
trailing edge down positive) and ``fcs/left-aileron-pos-rad`` (delta_a =
(DELTAL - DELTAR)/2; ``fcs/right-aileron-pos-rad`` is its negative).  The FCS maps
``fcs/elevator-cmd-norm`` + ``fcs/pitch-trim-cmd-norm`` (clipped to +-1) linearly
onto +-(the largest |breakpoint| of the elevator tables) and the aileron
commands likewise; a command past +-1 is clipped, so a deflection never leaves
the tables' span.

**Axes.**  The forces are given in JSBSim's body axes ``X``, ``Y``, ``Z`` (x
forward, z down) exactly as :meth:`AeroModel.forces_moments` builds them:
X = qbar S (CL sin a - CD cos a), Y = qbar S CY, Z = -qbar S (CD sin a + CL cos a);
the moments in body axes ``ROLL``, ``PITCH``, ``YAW``: qbar S b Cl, qbar S c Cm,
qbar S b Cn.  (JSBSim's ``LIFT``/``DRAG``/``SIDE`` axes are wind axes, which would
rotate the side force and drag through beta; the model does not.)  So
``forces/fb{x,y,z}-aero-lbs`` and ``moments/{l,m,n}-aero-lbsft`` are the model's
X, Y, Z, L, M, N (in lbf, lbf ft); JSBSim's own ``forces/fw{x,z}-aero-lbs`` are
wind-axis drag and lift, equal to the model's only at beta = 0.

**Mass.**  The CG, the aerodynamic reference point (DATCOM's moment reference)
and the thruster are all at the structural origin, so JSBSim transfers no
moment.  Ixz is the product of inertia (integral of x z dm, body axes),
written with ``negated_crossproduct_inertia="false"``.

**Propulsion.**  An ``electric_engine`` driving a ``direct`` thruster along +x
through the CG: thrust = throttle x the weight (thrust-to-weight 1), with no
dynamics, which JSBSim's trim can adjust.  ``ground_reactions`` is empty.
"""

from __future__ import annotations

import itertools
import math
import re

from ..aero.model import TERMS, AeroModel, Lookup
from ..units import FOOT, POUND_MASS, STANDARD_GRAVITY
from . import EmitError
from .base import banner_lines, comment_text, environment, identifier

FT = FOOT  # m
LB = POUND_MASS  # kg
G0 = STANDARD_GRAVITY  # m/s^2 (defines lbf and the slug)
SLUG = LB * G0 / FT  # kg
SLUG_FT2 = SLUG * FT * FT  # kg m^2
LBF = LB * G0  # N
HP = 745.7  # W, JSBSim's hptowatts
FT_LBF_S_PER_HP = 550.0  # JSBSim's hptoftlbssec

ALPHA, MACH, BETA = "aero/alpha-rad", "velocities/mach", "aero/beta-rad"
ELEVATOR, AILERON = "fcs/elevator-pos-rad", "fcs/left-aileron-pos-rad"
QBAR, AREA, SPAN, CHORD = "aero/qbar-psf", "metrics/Sw-sqft", "metrics/bw-ft", "metrics/cbarw-ft"
HAT = {"q": "aero/hat/q", "p": "aero/hat/p", "r": "aero/hat/r", "alphadot": "aero/hat/alphadot"}
NOMINAL_LIMIT = math.radians(20.0)  # surface travel when the model has no table of that device

# Which control deflection is the "delta" axis (or the factor) of a term.
_DEVICE = {"dCL_de": ELEVATOR, "dCm_de": ELEVATOR, "dCD_de": ELEVATOR,
           "dCl_da": AILERON, "dCn_da": AILERON, "CYda": AILERON}
# The build-up of AeroModel.coefficients: each coefficient a sum of term x factor (None: 1).
BUILD_UP = {
    "CL": (("CL", None), ("CLq", HAT["q"]), ("CLad", HAT["alphadot"]), ("dCL_de", None)),
    "CD": (("CD", None), ("dCD_de", None)),
    "Cm": (("Cm", None), ("Cmq", HAT["q"]), ("Cmad", HAT["alphadot"]), ("dCm_de", None)),
    "CY": (("CYb", BETA), ("CYp", HAT["p"]), ("CYr", HAT["r"]), ("CYda", AILERON)),
    "Cl": (("Clb", BETA), ("Clp", HAT["p"]), ("Clr", HAT["r"]), ("dCl_da", None)),
    "Cn": (("Cnb", BETA), ("Cnp", HAT["p"]), ("Cnr", HAT["r"]), ("dCn_da", None)),
}
_DESCRIPTION = {"CL": "lift coefficient (stability axes)", "CD": "drag coefficient (stability axes)",
                "Cm": "pitching-moment coefficient", "CY": "side-force coefficient",
                "Cl": "rolling-moment coefficient", "Cn": "yawing-moment coefficient"}
_INVALID_XML = re.compile("[^\t\n\r\x20-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")


def xml_text(text: str) -> str:
    """``text`` as XML character data or an attribute value: escaped, ASCII, newlines kept.

    Characters XML 1.0 cannot carry at all (controls other than tab, newline and
    carriage return; lone surrogates) become ``?``.
    """
    text = _INVALID_XML.sub("?", str(text))
    text = text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    text = text.replace('"', "&quot;").replace("'", "&apos;")
    return "".join(c if " " <= c <= "~" else f"&#{ord(c)};" for c in text)


def xml_comment(text: str) -> str:
    """``text`` safe inside an XML comment: :func:`comment_text` (no ``--``), and no trailing ``-``."""
    text = comment_text(text)
    return text + " " if text.endswith("-") else text


def number(value: float) -> str:
    """``value`` as a number JSBSim reads back to the same double (finite values only)."""
    x = float(value)
    if not math.isfinite(x):
        raise EmitError(f"{value!r} cannot be written for JSBSim: the model must be finite")
    return repr(x)


def _increasing(term: str, axis: str, xs: tuple[float, ...]) -> None:
    if any(not b > a for a, b in itertools.pairwise(xs)):
        raise EmitError(f"term {term}: the {axis} breakpoints {list(xs)} are not strictly increasing, "
                         "which a JSBSim table requires")


def _variable(term: str, axis: str) -> str:
    if axis == "alpha":
        return ALPHA
    if axis == "mach":
        return MACH
    if axis == "delta":
        if term not in _DEVICE:
            raise EmitError(f"term {term}: no control deflection is known for its delta axis")
        return _DEVICE[term]
    raise EmitError(f"term {term}: unknown axis {axis!r}")


def _table(term: str, lookup: Lookup) -> dict:
    """The JSBSim form of ``lookup``: a value, a 1-D or a 2-D table (axes of one breakpoint dropped)."""
    axes = tuple(lookup.axes)
    sizes = [len(b) for b in lookup.breakpoints]
    if len(axes) not in (1, 2) or len(lookup.breakpoints) != len(axes):
        raise EmitError(f"term {term}: the JSBSim target supports lookups over one or two axes, not {axes}")
    if min(sizes) < 1 or len(lookup.values) != math.prod(sizes):
        raise EmitError(f"term {term}: {len(lookup.values)} values do not fill breakpoints of sizes {sizes}")
    for axis, xs in zip(axes, lookup.breakpoints):
        _increasing(term, axis, xs)
    values = [number(v) for v in lookup.values]
    kept = [k for k, n in enumerate(sizes) if n > 1]
    entry = {"name": term, "property": f"aero/term/{term}",
             "description": xml_text(f"{term} ({lookup.unit}) over {', '.join(axes)}"
                                        + (f"; {lookup.provenance}" if lookup.provenance else "")),
             "variables": [_variable(term, axes[k]) for k in kept]}
    if not kept:
        entry.update(kind="value", value=values[0])
    elif len(kept) == 1:
        k = kept[0]
        stride = sizes[1] if (len(axes) == 2 and k == 0) else 1
        entry.update(kind="table1", rows=[(number(x), values[i * stride])
                                          for i, x in enumerate(lookup.breakpoints[k])])
    else:
        m = sizes[1]
        entry.update(kind="table2", columns=[number(y) for y in lookup.breakpoints[1]],
                     rows=[(number(x), values[i * m:(i + 1) * m]) for i, x in enumerate(lookup.breakpoints[0])])
    return entry


def _limit(model: AeroModel, device: str) -> float:
    """The surface travel [rad]: the largest |breakpoint| of the device's tables, else a nominal 20 deg."""
    spans = [abs(x) for term, lookup in model.terms.items() if _DEVICE.get(term) == device
             for axis, xs in zip(lookup.axes, lookup.breakpoints) if axis == "delta" for x in xs]
    limit = max(spans, default=0.0)
    return limit if limit > 0.0 else NOMINAL_LIMIT


def _alpha_limits(model: AeroModel) -> tuple[str, str] | None:
    xs = [x for lookup in model.terms.values() for axis, b in zip(lookup.axes, lookup.breakpoints)
          if axis == "alpha" for x in b]
    if not xs or min(xs) >= max(xs):
        return None
    return number(min(xs)), number(max(xs))


def emit_jsbsim(model: AeroModel) -> dict[str, str]:
    """The aircraft folder of ``model`` for a JSBSim data root: ``{relative path: text}``."""
    name = identifier(model.name).lower()
    folder = f"aircraft/{name}"
    tables = [_table(term, model.terms[term]) for term in TERMS if term in model.terms]
    present = {t["name"] for t in tables}
    coefficients = []
    for coefficient, parts in BUILD_UP.items():
        products = [[f"aero/term/{term}"] + ([factor] if factor else []) for term, factor in parts
                    if term in present]
        coefficients.append({"name": coefficient, "property": f"aero/coefficient/{coefficient}",
                             "description": _DESCRIPTION[coefficient] + ": "
                             + " + ".join(term + (f" * {factor}" if factor else "") for term, factor in parts
                                          if term in present),
                             "products": products})
    for value, what in ((model.S, "S"), (model.cbar, "cbar"), (model.b, "b"), (model.mass.mass, "mass"),
                        (model.mass.Ix, "Ix"), (model.mass.Iy, "Iy"), (model.mass.Iz, "Iz")):
        if not (math.isfinite(value) and value > 0.0):
            raise EmitError(f"{what} = {value!r}: JSBSim needs a positive, finite value")
    weight_lbf = model.mass.mass / LB  # lbs mass; JSBSim's weight in lbf at standard gravity
    context = {
        "banner": banner_lines(model, "jsbsim"),
        "title": xml_text(model.name),
        "comment_title": xml_comment(model.name),
        "name": name,
        "model": model,
        "n": number,
        "S_ft2": number(model.S / (FT * FT)), "b_ft": number(model.b / FT), "cbar_ft": number(model.cbar / FT),
        "emptywt_lbs": number(weight_lbf),
        "mass_origin": [xml_comment(f"{key}: {model.mass.provenance[key]}") for key in ("mass", "Ix", "Iy", "Iz", "Ixz")
                        if key in model.mass.provenance],
        "reference_origin": [xml_comment(f"{key}: {why}") for key, why in model.reference_provenance.items()],
        "inertia": {key: number(getattr(model.mass, key) / SLUG_FT2) for key in ("Ix", "Iy", "Iz", "Ixz")},
        "elevator_limit": number(_limit(model, ELEVATOR)),
        "aileron_limit": number(_limit(model, AILERON)),
        "alpha_limits": _alpha_limits(model),
        # thrust_lbf = throttle * power_hp * 550 (direct thruster): full throttle gives the weight.
        "power_watts": number(weight_lbf / FT_LBF_S_PER_HP * HP),
        "tables": tables,
        "coefficients": coefficients,
        "hat": HAT,
        "p": {"alpha": ALPHA, "beta": BETA, "qbar": QBAR, "area": AREA, "span": SPAN, "chord": CHORD,
              "elevator": ELEVATOR, "aileron": AILERON},
    }
    env = environment()
    return {
        f"{folder}/{name}.xml": env.get_template("jsbsim/aircraft.xml.j2").render(**context),
        f"{folder}/aero.xml": env.get_template("jsbsim/aero.xml.j2").render(**context),
        f"{folder}/engine/datcomkit_motor.xml": env.get_template("jsbsim/motor.xml.j2").render(**context),
        f"{folder}/engine/datcomkit_direct.xml": env.get_template("jsbsim/direct.xml.j2").render(**context),
    }
