"""The FlightGear files beside the JSBSim aircraft: ``<name>-set.xml`` and the 3-D model with its animations.

``fgfs --fg-aircraft=<root>/aircraft --aircraft=<name>`` finds ``aircraft/<name>/<name>-set.xml``, which names
the JSBSim aircraft (``<flight-model>jsb</flight-model>``, ``<aero>``), the model file
``Models/<name>.xml`` and the pilot's view.  The model file loads ``Models/<name>.ac`` (the card's geometry,
:mod:`datcomkit.targets.ac3d`, written in the structural frame with the VRP at the card's origin, so no offset)
and turns each control surface object about its hinge by ``surface-positions/*-pos-norm`` (what FlightGear's
JSBSim interface copies from ``fcs/*-pos-norm``) times the surface's travel in degrees.

FlightGear's view offsets are in its own view axes: x to the right, y up, z aft, metres from the model's origin
(here the card's origin).
"""

from __future__ import annotations

import math

from ..aero.model import AeroModel
from .base import environment
from .jsbsim import eye_point

# The model's control-surface objects: (the FlightGear property, the control whose travel scales it).
SURFACES = {"Elevator": ("surface-positions/elevator-pos-norm", "delta_e"),
            "LeftAileron": ("surface-positions/left-aileron-pos-norm", "delta_a"),
            "RightAileron": ("surface-positions/right-aileron-pos-norm", "delta_a"),
            "Rudder": ("surface-positions/rudder-pos-norm", "delta_r"),
            "Flap": ("surface-positions/flap-pos-norm", "delta_f")}


def flightgear_files(model: AeroModel, name: str, context: dict) -> dict[str, str]:
    """``{relative path: text}`` of the -set.xml and, when the model has the card's geometry, the 3-D model."""
    env = environment()
    folder = f"aircraft/{name}"
    eye, _ = eye_point(model)
    x, z = eye if eye is not None else (0.0, 0.0)
    view = {"x": 0.0, "y": z, "z": x}  # the eye in the plane of symmetry
    animations = []
    files = {}
    if model.geometry is not None:
        from .ac3d import emit_ac3d

        for obj, (x0, y0, z0), (x1, y1, z1) in hinges(model.geometry):
            prop, control = SURFACES[obj]
            travel = math.degrees(model.limit(control))
            animations.append({"object": obj, "property": prop, "factor": context["n"](travel),
                               "x1": x0, "y1": y0, "z1": z0, "x2": x1, "y2": y1, "z2": z1})
        files[f"{folder}/Models/{name}.ac"] = emit_ac3d(model.geometry, model.name, context["banner"])
    files[f"{folder}/Models/{name}.xml"] = env.get_template("flightgear/model.xml.j2").render(
        name=name, banner=context["banner"], animations=animations, has_model=model.geometry is not None)
    files[f"{folder}/{name}-set.xml"] = env.get_template("flightgear/set.xml.j2").render(
        name=name, title=context["title"], banner=context["banner"], view={k: f"{v:.4f}" for k, v in view.items()},
        gear=model.gear.kind if model.gear is not None else "none")
    return files


Point = tuple[float, float, float]


def hinges(geometry) -> list[tuple[str, Point, Point]]:
    """Each control object's hinge line [m, the model's frame] as (object, first point, second point), ordered so
    that FlightGear's positive (right-handed) rotation puts the trailing edge down: from port to starboard.

    The hinge is the control's leading edge, at chord fraction 1 - (control chord / section chord) of the
    sections at its inner and outer span stations (:class:`datcomkit.aero.geometry.Control`).  A control on
    both sides (a flap, an elevator) is one object turned about the line through its two outer hinge ends:
    exact for an unswept hinge without dihedral, an approximation otherwise."""
    out = []
    for control in geometry.controls:
        surface = geometry.surface(control.surface)
        if surface is None:
            continue
        inner, outer = (surface.point(surface.section_at(station), surface.normal_at(station),
                                      control.hinge_at(surface, station))
                        for station in (control.span_in, control.span_out))
        if control.side == "both":
            out.append((control.name, _port(outer), outer))
        elif control.side == "left":
            out.append((control.name, _port(outer), _port(inner)))
        else:
            out.append((control.name, inner, outer))
    return out


def _port(point: Point) -> Point:
    return (point[0], -point[1], point[2])
