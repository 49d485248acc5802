"""The JSBSim target: an aircraft folder the real JSBSim loads, flies and trims.

:func:`emit_jsbsim` returns ``{relative path: text}`` for a data root::

    aircraft/<name>/<name>.xml                     metrics, mass_balance, ground_reactions,
                                                   propulsion, flight_control; includes:
    aircraft/<name>/aero.xml                       <aerodynamics> (the model, as JSBSim functions)
    aircraft/<name>/engine/datcomkit_motor.xml     an electric engine (thrust = its throttle x T_ref)
    aircraft/<name>/engine/datcomkit_direct.xml    its direct thruster

(with ``[propulsion] engine = "piston"`` or ``"electric"`` the two engine files are instead a JSBSim
piston engine or electric motor and a propeller: :mod:`datcomkit.targets.jsbsim_engines`), and beside them::

    aircraft/<name>/takeoff_init.xml | launch_init.xml   the script's initialization (:mod:`.scripts`)
    scripts/<name>_takeoff.xml | _launch.xml            a take-off run, or a launch (``[gear] type = "none"``)
    aircraft/<name>/<name>-set.xml                      FlightGear's aircraft file (:mod:`.flightgear`)
    aircraft/<name>/Models/<name>.xml, <name>.ac        its 3-D model (:mod:`.ac3d`) and animations

(the scripts need an elevator and contact points; the ``.ac`` model the card's geometry).

``name`` is ``identifier(model.name).lower()``; load with
``jsbsim.FGFDMExec(<root>).load_model("<name>")``.

**Units.**  Everything is written in JSBSim's own units (ft, ft^2, lbs, slug ft^2,
in) converted here with the exact definitions (1 ft = 0.3048 m, 1 lb = 0.45359237 kg,
1 slug = 1 lbf s^2/ft), each element with its ``unit`` attribute, so none of
JSBSim's rounded conversion factors (N->LBS is 0.22482, 5e-5 off) is applied.
Tables are over radians (``aero/alpha-rad``, ``fcs/*-pos-rad``) and plain Mach
(``velocities/mach``), as in the model; every value is written with ``repr``, so it
is read back as the same double.

**The build-up** is :mod:`datcomkit.aero.buildup`'s, term for term, as pre-functions
of ``<aerodynamics>`` (evaluated in file order before the axes):

* ``aero/term/<TERM>``: each :class:`Lookup` of the model at the current state (a ``table``
  over alpha and, when the term has more than one Mach number, Mach as the column;
  axes with one breakpoint are dropped, a term with none left is a ``value``); the terms
  outside the build-up (DATCOM's printed CLa beside its CL table, ...) are there too, for
  the user, and no sum reads them;
* ``aero/static/<C>`` (terms times 1, alpha, beta or a deflection) and ``aero/rate/<C>``
  (terms times ``velocities/{p,q,r}-aero-rad_sec`` or ``aero/alphadot-rad_sec`` times
  ``metrics/{bw,cbarw}-ft``, in ft rad/s), summed in build-up order;
* ``aero/coefficient/{CL,CD,Cm,CY,Cl,Cn}`` = static + rate / (2 ``velocities/vt-fps``)
  (the rate part 0 at rest), e.g. CL = CL(a, M) + CLq q c/2V + CLad ad c/2V + dCL(de); with a
  CG, Cl, Cm, Cn are moved to it from ``aero/coefficient-mrc/*`` (DATCOM's, about its moment
  reference) through ``aero/coefficient/{CX,CZ}``, as :meth:`AeroModel.coefficients` does;
* the forces without a division by V: qbar S static + 1/4 rho V S rate
  (``aero/qbar-psf``, ``metrics/Sw-sqft``, ``atmosphere/rho-slugs_ft3``, ``velocities/vt-fps``),
  finite at rest.  JSBSim's own ``aero/ci2vel`` / ``aero/bi2vel`` are not used: JSBSim updates
  them only after the pre-functions have run (FGAerodynamics::Run), so a pre-function would
  see the previous frame's c/2V.

The deflections are ``fcs/elevator-pos-rad`` (delta_e, DATCOM's symmetric device,
trailing edge down positive), ``fcs/left-aileron-pos-rad`` (delta_a =
(DELTAL - DELTAR)/2; ``fcs/right-aileron-pos-rad`` is its negative) and ``fcs/rudder-pos-rad``
(delta_r, in the sign convention of the given CYdr, Cldr, Cndr).  The FCS maps
``fcs/elevator-cmd-norm`` + ``fcs/pitch-trim-cmd-norm`` (clipped to +-1) linearly
onto +-(the largest |breakpoint| of the elevator tables, 20 deg without one) and the aileron
and rudder commands likewise; a command past +-1 is clipped, so a deflection never leaves
the tables' span.

**Axes.**  The forces are given in JSBSim's body axes ``X``, ``Y``, ``Z`` (x
forward, z down) exactly as :meth:`AeroModel.forces_moments` builds them:
X = qbar S (CL sin a - CD cos a), Y = qbar S CY, Z = -qbar S (CD sin a + CL cos a);
the moments in body axes ``ROLL``, ``PITCH``, ``YAW``: qbar S b Cl, qbar S c Cm,
qbar S b Cn.  (JSBSim's ``LIFT``/``DRAG``/``SIDE`` axes are wind axes, which would
rotate the side force and drag through beta; the model does not.)  So
``forces/fb{x,y,z}-aero-lbs`` and ``moments/{l,m,n}-aero-lbsft`` (about the CG) are the model's
X, Y, Z, L, M, N (in lbf, lbf ft); JSBSim's own ``forces/fw{x,z}-aero-lbs`` are
wind-axis drag and lift, equal to the model's only at beta = 0.

**Mass and places.**  JSBSim's structural frame is DATCOM's (x aft, z up, inches from the
card's origin): ``AERORP`` is DATCOM's moment reference, ``CG`` the model's CG (the moment
reference when the airframe file gives none), and JSBSim moves the aerodynamic moments from
the one to the other, as the reference model does; the thruster is on the thrust line (at the CG,
or ``thrust_z_m`` below it) and ``VRP`` at
the origin.  A model without a known moment reference (no DATCOM output, a DATCOM+ ``.csv``)
has all three at the origin.  Ixz is the product of inertia (integral of x z dm, body axes),
written with ``negated_crossproduct_inertia="false"``.

**Propulsion.**  The model's one thrust law (:mod:`datcomkit.aero.thrust`), flown by an
``electric_engine`` driving a ``direct`` thruster along +x: JSBSim's thrust is then
fcs/throttle-pos-norm[0] x T_ref exactly (power [ft lbf/s] = thrust [lbf]), with no engine
or propeller dynamics, and its trim adjusts ``fcs/throttle-cmd-norm[0]`` (delta_T, 0..1).  With
the ``constant`` law T_ref is T_max and the position is the command; with the ``propeller``
law (seed 000's T = 1/2 rho S_p C_p [(k delta_T)^2 - V^2]) the engine gives the first part:
T_ref is the sea-level static thrust 1/2 rho0 S_p C_p k^2 (rho0 = 1.225 kg/m^3) and a Throttle
channel sets the position to (rho / rho0) delta_T^2; the second, -1/2 rho S_p C_p V^2, is an
``external_reactions`` force on the thrust line along -x (JSBSim clips a throttle position
below 0, so the engine cannot carry the law's negative values).  JSBSim's own engine and
propeller models reproduce neither law and add an RPM state.  ``ground_reactions`` holds the landing gear
and the structural contact points of :mod:`datcomkit.aero.gear`.

That is the default, ``[propulsion] engine = "thrust_law"``; ``engine = "piston"`` or ``"electric"`` flies
JSBSim's own engine and a propeller instead (:mod:`datcomkit.targets.jsbsim_engines`: no law channel or force
then, a piston's fuel inside the mass), whose trim is then not datcomkit's (the aircraft file and the banner
say so).
"""

from __future__ import annotations

import itertools
import math
import re

import numpy as np

from ..aero import buildup
from ..aero.buildup import COEFFICIENTS
from ..aero.model import AeroModel, Lookup
from ..aero.thrust import ThrustModel
from ..derive.atmosphere import SEA_LEVEL_DENSITY  # the propeller law's reference thrust is its static thrust there
from ..units import FOOT, INCH, KNOT, POUND_MASS, STANDARD_GRAVITY
from ..errors import EmitError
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
ELEVATOR, AILERON, RUDDER = "fcs/elevator-pos-rad", "fcs/left-aileron-pos-rad", "fcs/rudder-pos-rad"
FLAP = "fcs/flap-pos-rad"
QBAR, AREA, SPAN, CHORD = "aero/qbar-psf", "metrics/Sw-sqft", "metrics/bw-ft", "metrics/cbarw-ft"
RHO, SPEED = "atmosphere/rho-slugs_ft3", "velocities/vt-fps"
# The properties of the build-up's states, controls and rates (and each rate's length).
FACTOR = {"alpha": ALPHA, "beta": BETA, "delta_e": ELEVATOR, "delta_a": AILERON, "delta_r": RUDDER,
          "delta_f": FLAP}
RATE = {"q": "velocities/q-aero-rad_sec", "p": "aero/stability/p-rad_sec", "r": "aero/stability/r-rad_sec",
        "alpha_dot": "aero/alphadot-rad_sec"}  # p, r: the stability-axis rates (functions of aero.xml)
LENGTH = {"cbar": CHORD, "b": SPAN}
_DESCRIPTION = {"CL": "lift coefficient (stability axes)", "CD": "drag coefficient (stability axes)",
                "Cm": "pitching-moment coefficient", "CY": "side-force coefficient",
                "Cl": "rolling-moment coefficient", "Cn": "yawing-moment coefficient"}
# The characters XML 1.0 excludes (the complement of its Char production: controls but tab, newline and
# carriage return; surrogates; U+FFFE, U+FFFF), listed directly: the same set as
# [^\t\n\r\x20-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff], whose compilation takes 10x as long.
_INVALID_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ud800-\udfff\ufffe\uffff]")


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
        control = buildup.delta_control(term)
        if control is None:
            raise EmitError(f"term {term}: no control deflection is known for its delta axis")
        return FACTOR[control]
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


def _sums(model: AeroModel) -> list[dict]:
    """Per coefficient its static and rate sums: lists of products (lists of properties)."""
    out = []
    for coefficient, (static, rate) in buildup.parts(model.build_up).items():
        products = {"static": [[f"aero/term/{t.name}"] + ([FACTOR[t.factor]] if t.factor else []) for t in static],
                    "rate": [[f"aero/term/{t.name}", RATE[t.rate], LENGTH[t.length]] for t in rate]}
        text = {"static": " + ".join(t.name + (f" {t.factor}" if t.factor else "") for t in static) or "0",
                "rate": " + ".join(f"{t.name} {t.rate} {t.length}" for t in rate) or "0"}
        out.append({"name": coefficient, "products": products, "text": text,
                    "description": xml_text(_DESCRIPTION[coefficient])})
    return out


def _alpha_limits(model: AeroModel) -> tuple[str, str] | None:
    xs = [x for lookup in model.terms.values() for axis, b in zip(lookup.axes, lookup.breakpoints)
          if axis == "alpha" for x in b]
    if not xs or min(xs) >= max(xs):
        return None
    return number(min(xs)), number(max(xs))


def _transfer(model: AeroModel) -> list[tuple[str, list[tuple[str, str, str | None]]]]:
    """The moment coefficients moved to the CG: (name, [(force coefficient, factor, cos|sin of alpha|None)]);
    [] without a CG (stability-axis arms for Cl, Cn: :mod:`datcomkit.aero.model`)."""
    dx, dz = model.cg_offset
    if dx == 0.0 and dz == 0.0:
        return []
    return [("Cl", [("CY", number(dx / model.b), "sin"), ("CY", number(-dz / model.b), "cos")]),
            ("Cm", [("CX", number(dz / model.cbar), None), ("CZ", number(-dx / model.cbar), None)]),
            ("Cn", [("CY", number(dx / model.b), "cos"), ("CY", number(dz / model.b), "sin")])]




def _propulsion(model: AeroModel) -> dict:
    """The engine's power [W] (thrust [lbf] = power [ft lbf/s] at throttle position 1), the thruster's place and,
    for the propeller law, the Throttle channel's constants (module docstring)."""
    thrust = model.thrust if model.thrust is not None else ThrustModel(T_max=model.mass.mass * G0,
                                                                        provenance="T_max the weight")
    cg = model.cg if model.cg is not None else model.moment_reference
    x, z = cg if cg is not None else (0.0, 0.0)
    line = _inches((x, z - thrust.z))  # DATCOM's z is up, the thrust line's offset down
    if thrust.law == "constant":
        reference, law = thrust.T_max, None
    else:
        reference = 0.5 * SEA_LEVEL_DENSITY * thrust.area * thrust.k ** 2
        if not reference > 0.0:
            raise EmitError("the propeller thrust law needs S_prop_C_prop_m2 > 0 and k_m_s > 0")
        law = {"density_ratio": number((SLUG / FT ** 3) / SEA_LEVEL_DENSITY),  # per slug/ft^3
               "half_area_ft2": number(0.5 * thrust.area / FT ** 2)}  # lbf per (slug/ft^3) (ft/s)^2
    if not (math.isfinite(reference) and reference > 0.0):
        raise EmitError(f"the thrust {reference!r} N cannot be an engine's: JSBSim needs a positive, finite value")
    return {"power_watts": number(reference / LBF / FT_LBF_S_PER_HP * HP), "thrust_line": line,
            "thrust_text": xml_comment(thrust.describe()), "propeller_law": law,
            "thrust_reference_lbf": number(reference / LBF)}


def _inches(point: tuple[float, float] | None, y: float = 0.0) -> dict[str, str]:
    """A point of DATCOM's axes [m] (x aft, z up; ``y`` to starboard) in JSBSim's structural frame [in]; the
    origin for None."""
    x, z = point if point is not None else (0.0, 0.0)
    return {"x": number(x / INCH), "y": number(y / INCH) if y else "0.0", "z": number(z / INCH)}


LBF_PER_FT = LBF / FT  # N/m in one lbf/ft (springs; dampers likewise in lbf s/ft)


def _contacts(model: AeroModel) -> list[dict]:
    """The ground reactions' contact points, in JSBSim's units (:mod:`datcomkit.aero.gear`)."""
    gear = model.gear
    if gear is None:
        return []
    out = []
    for c in gear.contacts:
        what = (f"static load {c.load:.6g} N, spring {c.spring:.6g} N/m, damper {c.damping:.6g} N s/m"
                if c.kind == "BOGEY" else "structure: a crash is a contact")
        out.append({"name": c.name, "kind": c.kind, **_inches((c.x, c.z), c.y),
                    "static_friction": number(c.static_friction), "dynamic_friction": number(c.dynamic_friction),
                    "rolling_friction": number(c.rolling_friction), "spring": number(c.spring / LBF_PER_FT),
                    "damping": number(c.damping / LBF_PER_FT), "brake": c.brake,
                    "steer": number(math.degrees(c.steer)) if c.steer else None,
                    "comment": xml_comment(f"{c.name}: x {c.x:.4g} m, y {c.y:.4g} m, z {c.z:.4g} m; {what}")})
    return out


def _gear_title(model: AeroModel) -> tuple[str, list[str]]:
    gear = model.gear
    if gear is None:
        return ("no geometry to place contact points on (no DATCOM card with a body or wing): the aircraft "
                "cannot stand on the ground"), []
    if gear.kind == "none":
        title = f"No landing gear: a {gear.launch}-launched aircraft (its script starts it in the air)"
    else:
        title = f"A {gear.kind} landing gear, ground line at z {gear.ground_z:.4g} m"
    return xml_comment(title), [xml_comment(note) for note in gear.notes]


def eye_point(model: AeroModel) -> tuple[tuple[float, float] | None, str]:
    """The pilot's eye point (x, z) [m, DATCOM's axes; None: the origin] (JSBSim's EYEPOINT, FlightGear's view)
    and where it came from."""
    body = model.geometry.body if model.geometry is not None else None
    if body is None or len(body.x) < 2:
        cg = model.cg if model.cg is not None else model.moment_reference
        return cg, "EYEPOINT at the CG: the card has no body to seat a pilot in"
    x = body.x[0] + EYE_FRACTION * (body.x[-1] - body.x[0])
    radius = float(np.interp(x, body.x, body.radius))
    z = float(np.interp(x, body.x, body.z_center)) + 0.5 * radius
    return (x, z), (f"EYEPOINT an estimate: {EYE_FRACTION:.0%} of the body's length aft of its nose, "
                    "half its radius above its axis")


EYE_FRACTION = 0.15


def _wing_incidence(model: AeroModel) -> str | None:
    """The wing's incidence (SYNTHS ALIW) [deg] for the metrics, None without a wing in the card's geometry."""
    wing = model.geometry.surface("wing") if model.geometry is not None else None
    return number(math.degrees(wing.incidence)) if wing is not None else None


def _pitch_hold(model: AeroModel) -> dict | None:
    """The scripts' pitch hold as the aircraft file writes it, with the take-off plan's numbers under ``plan``
    (:func:`.takeoff.plan`, SI); None when the model has no elevator to hold with."""
    from .takeoff import OMEGA, ZETA, plan

    g = model.flight.g if model.flight is not None else G0
    try:
        numbers = plan(model, g)
    except EmitError:
        return None
    leveller = {"k_phi": number(numbers["k_phi"]), "k_p": number(numbers["k_p"])} if "k_phi" in numbers else {}
    return {"plan": numbers, **leveller, "k_theta": number(numbers["k_theta"]), "k_q": number(numbers["k_q"]),
            "omega": OMEGA, "zeta": ZETA,
            "v_rotate_kts": f"{numbers['v_rotate'] / KNOT:.1f}", "theta_cmd": number(numbers["theta_climb"])}



def emit_jsbsim(model: AeroModel) -> dict[str, str]:
    """The aircraft folder of ``model`` for a JSBSim data root: ``{relative path: text}``."""
    name = identifier(model.name).lower()
    folder = f"aircraft/{name}"
    tables = [_table(term, lookup) for term, lookup in model.terms.items()]
    for value, what in ((model.S, "S"), (model.cbar, "cbar"), (model.b, "b"), (model.mass.mass, "mass"),
                        (model.mass.Ix, "Ix"), (model.mass.Iy, "Iy"), (model.mass.Iz, "Iz")):
        if not (math.isfinite(value) and value > 0.0):
            raise EmitError(f"{what} = {value!r}: JSBSim needs a positive, finite value")
    weight_lbf = model.mass.mass / LB  # lbs mass; JSBSim's weight in lbf at standard gravity
    pitch_hold = _pitch_hold(model)
    eye, eye_origin = eye_point(model)
    gear_title, gear_notes = _gear_title(model)
    aerorp = model.moment_reference
    cg = model.cg if model.cg is not None else aerorp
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
        "places_origin": xml_comment(model.cg_provenance or "no CG given: the moments are about DATCOM's moment "
                                     "reference") + (" (DATCOM's moment reference is not known: all at the origin)"
                                                     if aerorp is None else ""),
        "aerorp": _inches(aerorp), "cg": _inches(cg),
        "inertia": {key: number(getattr(model.mass, key) / SLUG_FT2) for key in ("Ix", "Iy", "Iz", "Ixz")},
        "elevator_limit": number(model.limit("delta_e")),
        "aileron_limit": number(model.limit("delta_a")),
        "rudder_limit": number(model.limit("delta_r")),
        "flap_limit": number(model.limit("delta_f")),
        "flap_norm_gain": number(1.0 / model.limit("delta_f")),
        "elevator_norm_gain": number(1.0 / model.limit("delta_e")),
        "aileron_norm_gain": number(1.0 / model.limit("delta_a")),
        "rudder_norm_gain": number(1.0 / model.limit("delta_r")),
        "wing_incidence_deg": _wing_incidence(model),
        "contacts": _contacts(model),
        "pitch_hold": pitch_hold,
        "alpha_limits": _alpha_limits(model),
        "eye": _inches(eye), "eye_origin": xml_comment(eye_origin), "gear_title": gear_title, "gear_notes": gear_notes,
        **_propulsion(model),
        "engine": None,  # the thrust law; a piston or electric engine: jsbsim_engines.context
        "tables": tables,
        "sums": _sums(model),
        "transfer": _transfer(model),
        "coefficients": COEFFICIENTS,
        "p": {"alpha": ALPHA, "beta": BETA, "qbar": QBAR, "area": AREA, "span": SPAN, "chord": CHORD,
              "rho": RHO, "speed": SPEED},
    }
    engine = None
    if model.propulsion.engine != "thrust_law":  # the engines' module only for an engine of JSBSim's own
        from . import jsbsim_engines

        engine = jsbsim_engines.plan(model)
    if engine is not None:  # the propeller's thrust, not the law's: no law channel or force, the fuel in the mass
        context.update(engine=jsbsim_engines.context(engine), propeller_law=None,
                       banner=context["banner"] + jsbsim_engines.banner_notes(engine))
        if engine.fuel is not None:
            context["emptywt_lbs"] = number((model.mass.mass - engine.fuel) / LB)
    env = environment()
    files = {
        f"{folder}/{name}.xml": env.get_template("jsbsim/aircraft.xml.j2").render(**context),
        f"{folder}/aero.xml": env.get_template("jsbsim/aero.xml.j2").render(**context),
    }
    if engine is None:
        files[f"{folder}/engine/datcomkit_motor.xml"] = env.get_template("jsbsim/motor.xml.j2").render(**context)
        files[f"{folder}/engine/datcomkit_direct.xml"] = env.get_template("jsbsim/direct.xml.j2").render(**context)
    else:
        template = "jsbsim/piston.xml.j2" if engine.kind == "piston" else "jsbsim/electric_motor.xml.j2"
        files[f"{folder}/engine/{engine.file}.xml"] = env.get_template(template).render(**context)
        files[f"{folder}/engine/{jsbsim_engines.PROPELLER_FILE}.xml"] = env.get_template(
            "jsbsim/propeller.xml.j2").render(**context)
    from .flightgear import flightgear_files
    from .scripts import script_files

    files.update(script_files(model, name, context))
    files.update(flightgear_files(model, name, context))
    return files
