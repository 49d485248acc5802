"""The JSBSim script of each aircraft and its initialization file: a take-off run, or a launch.

``scripts/<name>_takeoff.xml`` (an aircraft with wheels): the aircraft starts at rest on a runway at sea level,
standing on its uncompressed wheels, brakes on and throttle closed; it settles for :data:`SETTLE` s; then the
brakes are released at full throttle, and from the rotation speed V_R on the pitch hold holds the climb attitude
(:mod:`datcomkit.targets.takeoff`); the run ends at :data:`TAKEOFF_END` s.  ``scripts/<name>_launch.xml`` (an
aircraft without gear, ``[gear] type = "none"``): it starts in the air, :data:`LAUNCH_HEIGHT` above the ground
for a hand launch (a catapult's :data:`CATAPULT_HEIGHT`), on a level path at the launch speed (the airframe file's,
else the trim airspeed) and the alpha that lifts its weight there (at most 12 deg), at full throttle with the pitch
hold on.  The initialization files are
``aircraft/<name>/takeoff_init.xml`` and ``launch_init.xml`` (JSBSim looks for them beside the aircraft);
run with ``JSBSim --root=<folder> --script=scripts/<name>_takeoff.xml``.
"""

from __future__ import annotations

import math

from ..aero.model import AeroModel
from ..units import FOOT, KNOT, STANDARD_GRAVITY
from .base import environment
from .takeoff import level_alpha

SETTLE = 5.0  # s
TAKEOFF_END = 90.0  # s
LAUNCH_END = 30.0  # s
LAUNCH_HEIGHT = 2.0  # m
CATAPULT_HEIGHT = 3.0  # m
MAX_LAUNCH_ATTITUDE = math.radians(12.0)
CLIMBED = 10.0  # m above the launch height: the launch script's "Climbing" notice
DT = 1.0 / 120.0  # s: JSBSim's default rate


def ground_start(model: AeroModel) -> tuple[float, float]:
    """(the CG's height above the ground [m], the pitch attitude [rad]) of the aircraft standing on its uncompressed
    wheels: level on a tricycle, nose up on a taildragger's three wheels."""
    wheels = model.gear.wheels
    xcg, zcg = model.cg if model.cg is not None else model.moment_reference
    if model.gear.kind == "taildragger":
        main = next(w for w in wheels if w.name == "LEFT_MAIN")
        tail = next(w for w in wheels if w.name == "TAIL")
        theta = math.atan2(tail.z - main.z, tail.x - main.x)  # the line through the wheels made level
    else:
        theta = 0.0
    # Height of each wheel below the CG when pitched nose up by theta (x aft, z up: aft points go down).
    heights = [-((w.z - zcg) * math.cos(theta) - (w.x - xcg) * math.sin(theta)) for w in wheels]
    return max(heights), theta


def launch_climb(model: AeroModel, speed: float, g: float) -> tuple[float, float, str]:
    """(throttle, pitch attitude [rad], how) of a steady climb at :data:`LAUNCH_CLIMB` from a launch at ``speed``
    [m/s] at sea level: datcomkit's own trim of that climb; full throttle and 8 deg when it has none."""
    from ..derive.airframe import Flight
    from ..derive.trim import trim
    from ..errors import DatcomError

    flight = Flight(airspeed_m_s=speed, altitude_m=0.0, g_m_s2=g, gamma_rad=LAUNCH_CLIMB)
    try:
        point = trim(model.model_copy(update={"flight": flight}))
    except DatcomError as error:
        return 1.0, math.radians(8.0), f"full throttle, 8 deg: no trimmed climb ({error.message})"
    return point.delta_T, point.theta, (f"the trimmed {math.degrees(LAUNCH_CLIMB):g} deg climb at the launch speed: "
                                        f"throttle {point.delta_T:.3f}, pitch {math.degrees(point.theta):.2f} deg")


LAUNCH_CLIMB = math.radians(5.0)


def script_files(model: AeroModel, name: str, context: dict) -> dict[str, str]:
    """The script and initialization files of ``model`` (``{relative path: text}``); none without a pitch hold
    (no elevator) or without contact points."""
    hold = context.get("pitch_hold")
    if hold is None or model.gear is None:
        return {}
    env = environment()
    number = context["n"]
    g = model.flight.g if model.flight is not None else STANDARD_GRAVITY
    common = {"name": name, "title": context["title"], "banner": context["banner"], "hold": hold, "n": number,
              "running": model.propulsion.engine == "piston",
              "dt": number(DT), "theta_climb_rad": number(hold["plan"]["theta_climb"])}
    if model.gear.kind == "none":
        height = CATAPULT_HEIGHT if model.gear.launch == "catapult" else LAUNCH_HEIGHT
        trim_speed = model.flight.airspeed if model.flight is not None else hold["plan"]["v_rotate"]
        speed = model.gear.launch_speed or trim_speed
        throttle, theta, how = launch_climb(model, speed, g)
        common.update(theta_climb_rad=number(theta))
        values = {**common, "kind": "launch", "end": number(LAUNCH_END), "launch": model.gear.launch,
                  "throttle": number(throttle), "climb_how": how,
                  "height_ft": number(height / FOOT), "height_m": height, "speed_kts": number(speed / KNOT),
                  "speed_m_s": speed, "climb_ft": number((height + CLIMBED) / FOOT),
                  "theta_deg": number(math.degrees(min(level_alpha(model, speed, g), MAX_LAUNCH_ATTITUDE)))}
    else:
        height, theta = ground_start(model)
        values = {**common, "kind": "takeoff", "end": number(TAKEOFF_END), "settle": number(SETTLE),
                  "height_ft": number(height / FOOT), "theta_deg": number(math.degrees(theta)),
                  "v_rotate_kts": number(hold["plan"]["v_rotate"] / KNOT),
                  "v_stall_kts": number(hold["plan"]["v_stall"] / KNOT)}
    kind = values["kind"]
    return {f"aircraft/{name}/{kind}_init.xml": env.get_template("jsbsim/init.xml.j2").render(**values),
            f"scripts/{name}_{kind}.xml": env.get_template("jsbsim/script.xml.j2").render(**values)}
