"""The emitted JSBSim aircraft on the ground and leaving it, in the real engine (PyPI ``jsbsim``, in a child process).

Each aircraft with wheels is run by its own emitted script (``scripts/<name>_takeoff.xml``): at rest with the
brakes set it settles on its gear (after the first 2 s, the CG's height changes by less than 0.05 ft over the
next 3 s of the settling and a 10 s hold, and the oscillation does not grow), then, released at full throttle, it
accelerates, rotates at V_R and climbs; after lift-off no contact point touches the ground again (the trainer also
on a tail wheel: it rests at its three-point attitude).  The aircraft
without gear (Freya, UX-6: hand-launched) fly their launch script: they climb from the launch and never touch.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import datcomkit
from datcomkit.targets.base import identifier
from tests.conftest import CORPUS, SAMPLES
from tests.test_emit_jsbsim import _write

pytest.importorskip("jsbsim", reason="the PyPI jsbsim package is not installed")

GEARED = {
    "transport": (SAMPLES / "own_transport_ft.out", SAMPLES / "own_transport.toml"),
    "navion": (CORPUS / "Navion" / "Navion.out", SAMPLES / "navion.toml"),
    "trainer": (Path(__file__).parent / "data" / "own_trainer_ft" / "own_trainer_ft.out",
                Path(__file__).parent / "data" / "own_trainer_ft" / "own_trainer.toml"),
    "citation": (CORPUS / "Citation" / "Citation.out", Path(__file__).parent / "data" / "citation.toml"),
    "navion_piston": (CORPUS / "Navion" / "Navion.out", Path(__file__).parent / "data" / "navion_piston.toml"),
    "trainer_taildragger": (Path(__file__).parent / "data" / "own_trainer_ft" / "own_trainer_ft.out",
                            Path(__file__).parent / "data" / "own_trainer_ft" / "own_trainer_taildragger.toml"),
}
LAUNCHED = {"freya": (SAMPLES / "freya.out", SAMPLES / "freya.toml"),
            "ux6": (SAMPLES / "ux6.out", SAMPLES / "ux6.toml")}

CHILD = r'''
import json, sys
import jsbsim
request = json.load(sys.stdin)
fdm = jsbsim.FGFDMExec(request["root"])
fdm.set_debug_level(0)
ok = fdm.load_script(request["script"])
samples = []
names = request["read"]
fdm.run_ic()
end = request["end"]
while fdm.get_sim_time() < end:
    if request.get("hold_settle"):  # the settling test: the script's first event (brakes set, throttle closed) held
        fdm["fcs/left-brake-cmd-norm"] = 1.0
        fdm["fcs/right-brake-cmd-norm"] = 1.0
        fdm["fcs/throttle-cmd-norm[0]"] = 0.0
        fdm["ap/pitch-hold-engage"] = 0.0
    if not fdm.run():
        break
    samples.append([fdm.get_sim_time()] + [fdm[name] for name in names])
print("ANSWER " + json.dumps({"loaded": ok, "samples": samples}))
'''

READ = ["aero/alpha-deg", "velocities/q-rad_sec", "aero/beta-deg", "velocities/r-rad_sec", "fcs/left-aileron-pos-deg",
        "position/h-agl-ft", "velocities/vc-kts", "attitude/theta-deg", "gear/wow", "forces/fbz-gear-lbs",
        "fcs/throttle-pos-norm[0]", "fcs/elevator-pos-deg", "attitude/phi-deg"]


def fly(name: str, table: dict, tmp_path: Path, *, hold_settle: bool = False, end: float | None = None) -> dict:
    output, airframe = table[name]
    if not output.exists():
        pytest.skip(f"{output} is not here: ../shared (public corpus, not shipped) is absent")
    model = datcomkit.compile(output, airframe)
    files = datcomkit.emit(model, "jsbsim")
    _write(files, tmp_path)
    aircraft = identifier(model.name).lower()
    (script,) = [path for path in files if path.startswith("scripts/")]
    request = {"root": str(tmp_path), "script": script, "read": READ, "hold_settle": hold_settle,
               "end": end if end is not None else (15.0 if hold_settle else 90.0)}
    run = subprocess.run([sys.executable, "-c", CHILD], input=json.dumps(request), capture_output=True, text=True,
                         timeout=300, env={**os.environ, "JSBSIM_DEBUG": "0"}, check=False)
    assert run.returncode == 0, run.stderr[-3000:]
    line = next(ln for ln in run.stdout.splitlines() if ln.startswith("ANSWER "))
    answer = json.loads(line[len("ANSWER "):])
    assert answer["loaded"], f"JSBSim did not load scripts/{aircraft}: {run.stdout[-2000:]}"
    answer["model"] = model
    answer["columns"] = {key: [s[i + 1] for s in answer["samples"]] for i, key in enumerate(READ)}
    answer["time"] = [s[0] for s in answer["samples"]]
    return answer


@pytest.mark.parametrize("name", sorted(GEARED))
def test_the_aircraft_settles_on_its_gear_with_the_brakes_set(name, tmp_path):
    run = fly(name, GEARED, tmp_path, hold_settle=True, end=15.0)
    t, h = run["time"], run["columns"]["position/h-agl-ft"]
    after = [(ti, hi) for ti, hi in zip(t, h) if ti >= 2.0]
    heights = [hi for _, hi in after]
    assert max(heights) - min(heights) < 0.05, (name, min(heights), max(heights))
    # No growing oscillation: the swing of the last 5 s is not larger than that of the 5 s before.
    first = [hi for ti, hi in after if ti < 10.0]
    last = [hi for ti, hi in after if ti >= 10.0]
    assert max(last) - min(last) <= max(first) - min(first) + 1e-6
    assert all(w == 1.0 for w in run["columns"]["gear/wow"][-100:]), "the wheels must carry it"
    # It stands on its wheels, not on its belly: the CG at the height the gear was placed for, at the attitude
    # it rests at (level on a tricycle, nose up on a taildragger), the main wheels' contact on the ground line.
    model = run["model"]
    main = next(w for w in model.gear.wheels if w.name == "LEFT_MAIN")
    x_cg, z_cg = model.cg or model.moment_reference
    theta = math.radians(run["columns"]["attitude/theta-deg"][-1])
    placed = -((model.gear.ground_z - z_cg) * math.cos(theta) - (main.x - x_cg) * math.sin(theta))
    assert abs(heights[-1] * 0.3048 - placed) < 0.02 * placed + 0.01
    if model.gear.kind == "taildragger":
        assert math.degrees(theta) == pytest.approx(11.0, abs=0.5)


@pytest.mark.parametrize("name", sorted(GEARED))
def test_the_takeoff_script_accelerates_rotates_and_climbs(name, tmp_path):
    run = fly(name, GEARED, tmp_path)
    c = run["columns"]
    t = run["time"]
    h, wow, ground_force = c["position/h-agl-ft"], c["gear/wow"], c["forces/fbz-gear-lbs"]
    airborne = [i for i in range(len(t)) if wow[i] == 0.0 and h[i] > h[0] + 5.0]
    assert airborne, f"{name} never left the ground (top speed {max(c['velocities/vc-kts']):.1f} kt)"
    lift_off = airborne[0]
    after = range(lift_off, len(t))
    assert all(wow[i] == 0.0 and ground_force[i] == 0.0 for i in after), "a contact point touched after lift-off"
    assert h[-1] > h[lift_off] + 100.0, f"{name} did not climb: {h[lift_off]:.1f} ft -> {h[-1]:.1f} ft"
    assert max(abs(phi) for phi in c["attitude/phi-deg"]) < 5.0  # wings level: a symmetric take-off


@pytest.mark.parametrize("name", sorted(LAUNCHED))
def test_an_aircraft_without_gear_flies_its_launch_script(name, tmp_path):
    """Launched, it climbs and never touches the ground.  Freya's model (a flying wing without fin or rudder:
    DATCOM's Cnb -0.0013) has an unstable Dutch roll in datcomkit's own linear model, which no aileron-only
    script holds: it is flown while the divergence is small (its e-folding time from the root), and the root
    is asserted, so that the test says why it stops there."""
    output, airframe = LAUNCHED[name]
    lateral = np.linalg.eigvals(np.array(datcomkit.linearize(datcomkit.compile(output, airframe)).lateral.A))
    growth = max(root.real for root in lateral)
    end = 30.0 if growth <= 0.0 else min(30.0, 3.0 / growth)  # three e-foldings of the divergence at most
    if name == "freya":
        assert growth > 0.5, "Freya's Dutch roll is unstable in the compiled model (a flying wing without a fin)"
    run = fly(name, LAUNCHED, tmp_path, end=end)
    c = run["columns"]
    h = c["position/h-agl-ft"]
    assert run["model"].gear.kind == "none"
    assert min(h) > 0.0 and all(f == 0.0 for f in c["forces/fbz-gear-lbs"]), "it touched the ground"
    climbed = 30.0 if end >= 30.0 else 5.0  # ft
    assert h[-1] > h[0] + climbed, f"{name} did not climb from its launch: {h[0]:.1f} ft -> {h[-1]:.1f} ft"
