"""The JSBSim target: the real JSBSim (PyPI ``jsbsim``) loads the folder, computes the reference, trims.

JSBSim runs in a child process, one ``FGFDMExec`` per model (a bad model can
segfault or abort the process that holds it; see /work/shared/notes/jsbsim.md
sections 9 and 10).  The child installs a collecting logger, loads the model,
checks that every property the files reference exists (creating a missing one
before it reports it, which keeps JSBSim from aborting in its destructor), sets
each initial condition, runs ``run_ic()`` (and a few ``run()`` steps for some
states, so that alpha-dot is not zero), and prints the properties it read back
as JSON.  This process compares them with :class:`~datcomkit.aero.model.AeroModel`
at the state JSBSim itself used (alpha, beta, rates, airspeed, Mach, alpha-dot,
density and surface deflections read back), so the comparison is of the
aerodynamics alone.

What is compared: the six coefficients ``aero/coefficient/*`` with
:meth:`AeroModel.coefficients`; each ``aero/term/*`` with :meth:`AeroModel.term`;
JSBSim's body-axis aero forces ``forces/fb{x,y,z}-aero-lbs`` and moments
``moments/{l,m,n}-aero-lbsft`` (converted to N and N m with the exact lbf and ft)
with X, Y, Z, L, M, N of :meth:`AeroModel.forces_moments`.
"""

from __future__ import annotations

import json
import math
import os
import random
import subprocess
import sys
import xml.etree.ElementTree as ET
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from datcomkit.aero.compiler import CompileError, compile_model
from datcomkit.aero.model import (
    COEFFICIENTS,
    AeroModel,
    Controls,
    Lookup,
    MassProperties,
    State,
)
from datcomkit.derive.airframe import load_airframe
from datcomkit.targets.base import banner_lines, identifier
from datcomkit.targets.jsbsim import FT, LBF, SLUG, emit_jsbsim, xml_text
from datcomkit.output import read_out
from tests.conftest import CORPUS, SAMPLES, needs_corpus

jsbsim = pytest.importorskip("jsbsim", reason="the PyPI jsbsim package is not installed")

RELATIVE = 1e-6
# The absolute floor, as a fraction of each quantity's natural scale (1 for a coefficient,
# qbar S for a force, qbar S max(b, cbar) for a moment).  JSBSim evaluates the same
# arithmetic in another order and in feet, so the only honest difference is rounding,
# ~1e-16 of the largest term summed; a value that cancels to nearly zero (CY at small
# beta, X where L sin(a) = D cos(a)) cannot meet a relative tolerance.  1e-9 of the scale
# is seven orders above rounding and seven below any units error (x57.3, a lost 1/2V, ...).
FLOOR = 1e-9
RHO_SI = SLUG / FT ** 3  # kg/m^3 per slug/ft^3
FORCE_AXES = {"X": "forces/fbx-aero-lbs", "Y": "forces/fby-aero-lbs", "Z": "forces/fbz-aero-lbs"}
MOMENT_AXES = {"L": "moments/l-aero-lbsft", "M": "moments/m-aero-lbsft", "N": "moments/n-aero-lbsft"}
STATE_PROPERTIES = ("aero/alpha-rad", "aero/beta-rad", "aero/alphadot-rad_sec", "velocities/p-aero-rad_sec",
                    "velocities/q-aero-rad_sec", "velocities/r-aero-rad_sec", "velocities/vt-fps",
                    "velocities/mach", "atmosphere/rho-slugs_ft3", "aero/qbar-psf",
                    "fcs/elevator-pos-rad", "fcs/left-aileron-pos-rad", "fcs/right-aileron-pos-rad",
                    "fcs/rudder-pos-rad", "fcs/flap-pos-rad")

# The child: one JSBSim, driven by a JSON request on stdin, answering one JSON line on stdout.
CHILD = r'''
import json, sys, xml.etree.ElementTree as ET
from pathlib import Path
import jsbsim

class Collect(jsbsim.FGLogger):
    def __init__(self):
        super().__init__()
        self.records, self.level, self.text = [], 0, ""
    def set_level(self, level):
        self.level, self.text = int(level), ""
    def file_location(self, filename, line):
        self.text += f"{filename}:{line}: "
    def message(self, message):
        self.text += message
    def format(self, format):
        pass
    def flush(self):
        if self.text.strip():
            self.records.append([self.level, self.text.strip()])
        self.text = ""

request = json.load(sys.stdin)
log = Collect()
jsbsim.set_logger(log)
answer = {"loaded": False, "missing": [], "probes": [], "trim": None}

def warnings():
    return [text for level, text in log.records if level >= int(jsbsim.LogLevel.WARN)]

def read(names):
    return {name: fdm[name] for name in names}

STATES = ["u-fps", "v-fps", "w-fps", "p-rad_sec", "q-rad_sec", "r-rad_sec", "phi-rad", "theta-rad"]
RATES = ["accelerations/udot-ft_sec2", "accelerations/vdot-ft_sec2", "accelerations/wdot-ft_sec2",
         "accelerations/pdot-rad_sec2", "accelerations/qdot-rad_sec2", "accelerations/rdot-rad_sec2",
         "velocities/phidot-rad_sec", "velocities/thetadot-rad_sec"]

def rates_at(x, psi, h):
    """x' of the FDM at body state x (ft/s, rad/s, rad), alpha-dot made consistent with it: JSBSim's
    alpha-dot is computed from the accelerations of its previous evaluation, so run_ic() is repeated
    until it no longer changes (a fixed point: alpha-dot = (u w' - w u')/(u^2 + w^2))."""
    fdm["ic/h-sl-ft"] = h
    fdm["ic/phi-rad"], fdm["ic/theta-rad"], fdm["ic/psi-true-rad"] = x[6], x[7], psi
    for name, value in zip(STATES[:6], x[:6]):
        fdm["ic/" + name] = value
    before = None
    for _ in range(30):
        fdm.run_ic()
        now = fdm["aero/alphadot-rad_sec"]
        if before is not None and abs(now - before) <= 1e-14 * max(1.0, abs(now)):
            break
        before = now
    return [fdm[name] for name in RATES]

def differences(steps):
    """Central differences of the FDM's x' about the trimmed state (u, v, w, p, q, r, phi, theta)."""
    x0 = [fdm["velocities/u-fps"], fdm["velocities/v-fps"], fdm["velocities/w-fps"], 0.0, 0.0, 0.0,
          fdm["attitude/phi-rad"], fdm["attitude/theta-rad"]]
    psi, h = fdm["attitude/psi-rad"], fdm["position/h-sl-ft"]
    columns = []
    for k, step in enumerate(steps):
        up, down = list(x0), list(x0)
        up[k] += step
        down[k] -= step
        plus, minus = rates_at(up, psi, h), rates_at(down, psi, h)
        columns.append([(a - b) / (2 * step) for a, b in zip(plus, minus)])
    return {"columns": columns, "x0": x0}

fdm = jsbsim.FGFDMExec(request["root"])
fdm.set_debug_level(0)
fdm.disable_output()
try:
    answer["loaded"] = bool(fdm.load_model(request["name"]))
except jsbsim.BaseError as error:
    answer["error"] = str(error)
answer["load_warnings"] = warnings()
if answer["loaded"]:
    manager = fdm.get_property_manager()
    for path in sorted(Path(request["root"], "aircraft", request["name"]).rglob("*.xml")):
        if path.parent.name == "Models" or path.name.endswith("-set.xml"):
            continue  # FlightGear's files: their properties are FlightGear's, not JSBSim's
        for element in ET.parse(path).iter():
            if element.tag in ("property", "independentVar", "input") and element.text:
                name = element.text.strip()
                if not manager.hasNode(name):
                    fdm[name] = 0.0  # so that JSBSim does not abort in its destructor
                    answer["missing"].append(name)
if answer["loaded"] and not answer["missing"]:
    try:
        for probe in request["probes"]:
            for name, value in probe["ic"].items():
                fdm[name] = value
            for name, value in probe.get("set", {}).items():
                fdm[name] = value
            fdm.run_ic()
            for _ in range(probe.get("steps", 0)):
                fdm.run()
            answer["probes"].append(read(request["read"]))
        trim = request.get("trim")
        if trim is not None:
            for name, value in trim["ic"].items():
                fdm[name] = value
            fdm.run_ic()
            result = {"trimmed": True}
            try:
                fdm.do_trim(trim["mode"])
            except jsbsim.TrimFailureError as error:
                result["trimmed"], result["error"] = False, str(error)
            result["after"] = read(trim["read"])
            if trim.get("linearize") and result["trimmed"]:
                linear = jsbsim.FGLinearization(fdm)  # about the trimmed state; it leaves dt at 0
                result["linear"] = {"A": [list(map(float, row)) for row in linear.system_matrix],
                                    "B": [list(map(float, row)) for row in linear.input_matrix],
                                    "x_names": list(linear.x_names), "u_names": list(linear.u_names)}
            if trim.get("differences") and result["trimmed"]:
                result["differences"] = differences(trim["differences"])
            fdm.set_dt(trim["dt"])
            for _ in range(trim["steps"]):
                fdm.run()
            result["held"] = read(trim["read"])
            answer["trim"] = result
    except jsbsim.BaseError as error:
        answer["error"] = str(error)
answer["warnings"] = warnings()
print("ANSWER " + json.dumps(answer))
'''


def _write(files: dict[str, str], root: Path) -> None:
    for relative, text in files.items():
        path = root / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")


def run_jsbsim(model: AeroModel, root: Path, probes: list[dict], read: list[str], trim: dict | None = None) -> dict:
    """Emit ``model`` under ``root`` and drive it in a child JSBSim; the child's answer."""
    _write(emit_jsbsim(model), root)
    name = identifier(model.name).lower()
    request = {"root": str(root), "name": name, "probes": probes, "read": read, "trim": trim}
    env = {**os.environ, "JSBSIM_DEBUG": "0"}
    run = subprocess.run([sys.executable, "-c", CHILD], input=json.dumps(request), capture_output=True, text=True,
                         timeout=120, env=env, check=False)
    assert run.returncode == 0, (f"JSBSim's process ended with {run.returncode} (-11 SIGSEGV, -6 SIGABRT: "
                                 f"JSBSim crashed)\n{run.stderr[-3000:]}")
    line = next((ln for ln in run.stdout.splitlines() if ln.startswith("ANSWER ")), None)
    assert line is not None, f"no answer from JSBSim's process:\n{run.stdout[-3000:]}\n{run.stderr[-3000:]}"
    answer = json.loads(line[len("ANSWER "):])
    assert answer["loaded"] is True, f"load_model failed: {answer.get('error')} {answer['load_warnings']}"
    assert answer["load_warnings"] == [], answer["load_warnings"]
    assert answer["missing"] == [], f"properties the files use but JSBSim does not have: {answer['missing']}"
    assert "error" not in answer, answer["error"]
    assert answer["warnings"] == [], answer["warnings"]
    return answer


def _axis_points(model: AeroModel, axis: str) -> list[float]:
    return sorted({x for lookup in model.terms.values() for a, xs in zip(lookup.axes, lookup.breakpoints)
                   if a == axis for x in xs})


def random_probes(model: AeroModel, count: int, seed: int) -> list[dict]:
    """``count`` initial conditions: alpha, Mach and deflections inside and outside the tables, all rates."""
    rng = random.Random(seed)
    alphas = _axis_points(model, "alpha") or [0.0]  # a model without alpha tables: around zero
    machs = _axis_points(model, "mach") or [0.04, 0.1]  # no Mach axis: any low speed
    low, high = max(0.02, 0.5 * machs[0]), 1.3 * machs[-1] + 0.1
    probes = []
    for k in range(count):
        alpha = rng.choice(alphas) if k % 7 == 3 else rng.uniform(alphas[0] - 0.35, alphas[-1] + 0.35)
        mach = rng.choice(machs) if k % 5 == 1 else rng.uniform(low, high)
        probes.append({
            "ic": {"ic/h-sl-ft": rng.uniform(0.0, 10000.0), "ic/mach": mach, "ic/alpha-rad": alpha,
                   "ic/beta-rad": rng.uniform(-0.35, 0.35), "ic/p-rad_sec": rng.uniform(-2.0, 2.0),
                   "ic/q-rad_sec": rng.uniform(-2.0, 2.0), "ic/r-rad_sec": rng.uniform(-2.0, 2.0)},
            "set": {"fcs/elevator-cmd-norm": rng.uniform(-1.3, 1.3), "fcs/aileron-cmd-norm": rng.uniform(-1.3, 1.3),
                    "fcs/rudder-cmd-norm": rng.uniform(-1.3, 1.3), "fcs/flap-cmd-norm": rng.uniform(-0.3, 1.3)},
            "steps": 2 if k % 4 == 0 else 0,  # alpha-dot is 0 straight after run_ic()
        })
    return probes


def reference_at(model: AeroModel, got: dict) -> tuple[State, Controls, float]:
    state = State(alpha=got["aero/alpha-rad"], beta=got["aero/beta-rad"], p=got["velocities/p-aero-rad_sec"],
                  q=got["velocities/q-aero-rad_sec"], r=got["velocities/r-aero-rad_sec"],
                  V=got["velocities/vt-fps"] * FT, mach=got["velocities/mach"],
                  alpha_dot=got["aero/alphadot-rad_sec"])
    controls = Controls(delta_e=got["fcs/elevator-pos-rad"], delta_a=got["fcs/left-aileron-pos-rad"],
                        delta_r=got["fcs/rudder-pos-rad"], delta_f=got["fcs/flap-pos-rad"])
    return state, controls, got["atmosphere/rho-slugs_ft3"] * RHO_SI


def _delta(term: str, controls: Controls) -> float:
    from datcomkit.aero.buildup import delta_control

    control = delta_control(term)
    return getattr(controls, control) if control else 0.0


def compare(model: AeroModel, answer: dict, probes: list[dict]) -> dict[str, float]:
    """Assert agreement at every probe; the largest difference of each quantity, relative to its scale."""
    worst: dict[str, float] = {}

    def check(what: str, got: float, want: float, scale: float, where: str) -> None:
        error = abs(got - want)
        assert error <= RELATIVE * abs(want) + FLOOR * scale, f"{what} at {where}: JSBSim {got!r}, reference {want!r}"
        bound = max(abs(want), FLOOR * scale)
        worst[what] = max(worst.get(what, 0.0), error / bound if bound > 0.0 else 0.0)

    assert len(answer["probes"]) == len(probes)
    for k, got in enumerate(answer["probes"]):
        state, controls, rho = reference_at(model, got)
        where = f"probe {k} ({state}, {controls}, rho {rho})"
        assert abs(got["fcs/right-aileron-pos-rad"] + controls.delta_a) <= 1e-15
        want_c = model.coefficients(state, controls)
        for c in COEFFICIENTS:
            check(c, got[f"aero/coefficient/{c}"], want_c[c], 1.0, where)
        for term in model.terms:
            want = model.term(term, state.alpha, state.mach, _delta(term, controls))
            check(f"term {term}", got[f"aero/term/{term}"], want, 1.0, where)
        want_f = model.forces_moments(state, controls, rho=rho)
        qs = 0.5 * rho * state.V ** 2 * model.S
        check("qbar", got["aero/qbar-psf"] * LBF / FT ** 2 * model.S, qs, qs, where)
        for axis, name in FORCE_AXES.items():
            check(axis, got[name] * LBF, want_f[axis], qs, where)
        for axis, name in MOMENT_AXES.items():
            check(axis, got[name] * LBF * FT, want_f[axis], qs * max(model.b, model.cbar), where)
    return worst


def reads(model: AeroModel) -> list[str]:
    return (list(STATE_PROPERTIES) + [f"aero/coefficient/{c}" for c in COEFFICIENTS]
            + [f"aero/term/{t}" for t in model.terms] + list(FORCE_AXES.values()) + list(MOMENT_AXES.values()))


@pytest.fixture(scope="module")
def freya() -> AeroModel:
    return compile_model(read_out(SAMPLES / "freya.out"), load_airframe(SAMPLES / "freya.toml"))


def _covers_the_outside(model: AeroModel, answer: dict) -> None:
    """The states reached past both ends of the alpha tables (and of Mach, with several), alpha-dot non-zero."""
    alphas, machs = _axis_points(model, "alpha"), _axis_points(model, "mach")
    got_alpha = [g["aero/alpha-rad"] for g in answer["probes"]]
    assert min(got_alpha) < alphas[0] - 0.1 and max(got_alpha) > alphas[-1] + 0.1
    if len(machs) > 1:
        got_mach = [g["velocities/mach"] for g in answer["probes"]]
        assert min(got_mach) < machs[0] and max(got_mach) > machs[-1]
    assert any(abs(g["aero/alphadot-rad_sec"]) > 1e-3 for g in answer["probes"])


def test_freya_loads_and_repeats_the_reference_at_120_states(freya, tmp_path):
    probes = random_probes(freya, 120, seed=1)
    answer = run_jsbsim(freya, tmp_path, probes, reads(freya))
    _covers_the_outside(freya, answer)
    deflections = [abs(g["fcs/elevator-pos-rad"]) for g in answer["probes"]]
    assert max(deflections) == pytest.approx(max(freya.terms["dCm_de"].breakpoints[0]))  # clipped at the table edge
    worst = compare(freya, answer, probes)
    assert max(worst.values()) < RELATIVE


CORPUS_MODELS = ["own_wing_alone_m", "own_fighter_supersonic_ft"]


@needs_corpus
@pytest.mark.parametrize("case", CORPUS_MODELS)
def test_corpus_models_repeat_the_reference_at_120_states(case, tmp_path):
    model = compile_model(read_out(CORPUS / case / f"{case}.out"))
    assert len(_axis_points(model, "mach")) == 4  # four Mach numbers: tables over alpha x Mach
    probes = random_probes(model, 120, seed=2)
    answer = run_jsbsim(model, tmp_path, probes, reads(model))
    _covers_the_outside(model, answer)
    worst = compare(model, answer, probes)
    assert max(worst.values()) < RELATIVE


def test_multi_mach_tables_have_mach_as_their_column(tmp_path):
    if not (CORPUS / "own_wing_alone_m").is_dir():
        pytest.skip(f"the DATCOM corpus ({CORPUS}) is not beside this clone")
    model = compile_model(read_out(CORPUS / "own_wing_alone_m" / "own_wing_alone_m.out"))
    aero = ET.fromstring(emit_jsbsim(model)["aircraft/own_wing_alone_m/aero.xml"])
    for function in aero.findall("function"):
        term = function.get("name").removeprefix("aero/term/")
        if term in model.terms:
            variables = [v.text for v in function.iter("independentVar")]
            assert variables == ["aero/alpha-rad", "velocities/mach"], term


def _rates_model() -> AeroModel:
    """Known damping derivatives, per radian (the values DATCOM prints per degree would be 57.3x smaller)."""
    def const(name: str, value: float) -> Lookup:
        return Lookup(name=name, axes=("alpha", "mach"), breakpoints=((-0.2, 0.4), (0.1,)),
                      values=(value, value), unit="1/rad")
    terms = {"CL": Lookup(name="CL", axes=("alpha", "mach"), breakpoints=((-0.2, 0.4), (0.1,)), values=(0.0, 0.0)),
             "CD": Lookup(name="CD", axes=("alpha", "mach"), breakpoints=((-0.2, 0.4), (0.1,)), values=(0.0, 0.0)),
             "Cm": Lookup(name="Cm", axes=("alpha", "mach"), breakpoints=((-0.2, 0.4), (0.1,)), values=(0.0, 0.0)),
             "CLq": const("CLq", 5.5), "Cmq": const("Cmq", -12.0), "Clp": const("Clp", -0.45),
             "Cnr": const("Cnr", -0.15), "CYp": const("CYp", 0.2), "Cnp": const("Cnp", -0.05),
             "Clr": const("Clr", 0.1)}
    return AeroModel(name="rates", source=None, cases={}, S=2.0, cbar=0.5, b=4.0,
                     mass=MassProperties(mass=20.0, Ix=3.0, Iy=2.0, Iz=4.5), terms=terms)


@pytest.mark.parametrize("rate", ["q", "p", "r"])
def test_a_rate_alone_gives_the_moment_per_radian_not_per_degree(rate, tmp_path):
    """The class of bug DATCOM+ has (Clp, Cmq, Cnp, Cnr, Clr off by 57.3): a rate alone, the moment by hand."""
    model = _rates_model()
    probe = {"ic": {"ic/h-sl-ft": 1000.0, "ic/vt-fps": 100.0, "ic/alpha-rad": 0.0, "ic/beta-rad": 0.0,
                    "ic/p-rad_sec": 0.0, "ic/q-rad_sec": 0.0, "ic/r-rad_sec": 0.0, f"ic/{rate}-rad_sec": 0.8}}
    answer = run_jsbsim(model, tmp_path, [probe], reads(model))
    got = answer["probes"][0]
    value = got[f"velocities/{rate}-aero-rad_sec"]
    assert value == pytest.approx(0.8, rel=1e-12)
    for other in {"p", "q", "r"} - {rate}:
        assert abs(got[f"velocities/{other}-aero-rad_sec"]) < 1e-12
    assert abs(got["aero/alpha-rad"]) < 1e-12 and abs(got["aero/beta-rad"]) < 1e-12
    rho = got["atmosphere/rho-slugs_ft3"] * RHO_SI
    V = got["velocities/vt-fps"] * FT
    qS = 0.5 * rho * V * V * model.S
    t = {name: lookup.values[0] for name, lookup in model.terms.items()}
    if rate == "q":
        hat = value * model.cbar / (2 * V)
        expected = {"M": qS * model.cbar * t["Cmq"] * hat, "Z": -qS * t["CLq"] * hat, "L": 0.0, "N": 0.0}
    else:
        hat = value * model.b / (2 * V)
        names = {"p": ("Clp", "Cnp", "CYp"), "r": ("Clr", "Cnr", None)}[rate]
        expected = {"L": qS * model.b * t[names[0]] * hat, "N": qS * model.b * t[names[1]] * hat, "M": 0.0,
                    "Y": qS * t[names[2]] * hat if names[2] else 0.0}
    for axis, want in expected.items():
        name = {**FORCE_AXES, **MOMENT_AXES}[axis]
        jsb = got[name] * LBF * (FT if axis in MOMENT_AXES else 1.0)
        assert jsb == pytest.approx(want, rel=1e-9, abs=1e-12 * qS * model.b), axis
        if want:
            assert abs(jsb / want - 1.0) < 1e-9  # a per-degree slip would make this 57.3 or 1/57.3
    compare(model, answer, [probe])


def test_freya_trims_in_level_flight_and_holds_it(freya, tmp_path):
    """tLongitudinal at the airframe's flight condition (13.59 m/s, 150 m): trim, small residuals, 2 s hold.

    The trim is checked against the reference model, which knows nothing of JSBSim's
    gravity: at JSBSim's trimmed alpha, elevator and thrust, AeroModel's pitching moment
    is zero, and the X and Z balances (level flight, theta = alpha) both give the same
    effective gravity, which is WGS84's at the equator less the centrifugal term, 9.780 m/s^2.
    """
    read = ["aero/alpha-rad", "attitude/theta-rad", "fcs/elevator-pos-rad", "fcs/pitch-trim-cmd-norm",
            "fcs/throttle-cmd-norm[0]", "forces/fbx-prop-lbs", "accelerations/udot-ft_sec2",
            "accelerations/wdot-ft_sec2", "accelerations/qdot-rad_sec2", "velocities/vt-fps",
            "position/h-sl-ft", "simulation/trim-completed", "atmosphere/rho-slugs_ft3", "velocities/mach"]
    trim = {"ic": {"ic/h-sl-ft": 150.0 / FT, "ic/vt-fps": 13.59 / FT, "ic/gamma-deg": 0.0, "ic/alpha-deg": 10.0,
                   "ic/beta-deg": 0.0},
            "mode": 0, "read": read, "dt": 1 / 240, "steps": 480}
    answer = run_jsbsim(freya, tmp_path, [], read, trim=trim)
    result = answer["trim"]
    assert result["trimmed"], result
    after = result["after"]
    assert after["simulation/trim-completed"] == 1
    assert abs(after["accelerations/udot-ft_sec2"]) < 1e-3
    assert abs(after["accelerations/wdot-ft_sec2"]) < 1e-3
    assert abs(after["accelerations/qdot-rad_sec2"]) < 1e-4
    alpha, theta = after["aero/alpha-rad"], after["attitude/theta-rad"]
    assert theta == pytest.approx(alpha, abs=1e-9)  # level flight
    assert 0.0 < alpha < max(freya.terms["CL"].breakpoints[0])
    assert 0.0 < after["fcs/throttle-cmd-norm[0]"] < 1.0 and abs(after["fcs/pitch-trim-cmd-norm"]) < 1.0
    state = State(alpha=alpha, V=after["velocities/vt-fps"] * FT, mach=after["velocities/mach"])
    controls = Controls(delta_e=after["fcs/elevator-pos-rad"])
    assert abs(freya.coefficients(state, controls)["Cm"]) < 1e-9
    f = freya.forces_moments(state, controls, rho=after["atmosphere/rho-slugs_ft3"] * RHO_SI)
    thrust = after["forces/fbx-prop-lbs"] * LBF
    g_z = -f["Z"] / (freya.mass.mass * math.cos(theta))
    g_x = (f["X"] + thrust) / (freya.mass.mass * math.sin(theta))
    assert g_z == pytest.approx(9.780, abs=2e-3) and g_x == pytest.approx(g_z, rel=1e-4)
    held = result["held"]
    assert held["velocities/vt-fps"] == pytest.approx(after["velocities/vt-fps"], rel=1e-3)
    assert held["position/h-sl-ft"] == pytest.approx(after["position/h-sl-ft"], abs=0.1)


def test_mass_and_inertia_reach_the_equations_of_motion(tmp_path):
    """A roll and a yaw moment at rest: JSBSim's pdot, rdot are those of J = [[Ix, -Ixz], [-Ixz, Iz]], Ixz > 0."""
    model = _rates_model()
    flat = {"axes": ("alpha",), "breakpoints": ((-0.2, 0.4),), "unit": "1/rad"}
    terms = {**model.terms, "Clb": Lookup(name="Clb", values=(-0.1, -0.1), **flat),
             "Cnb": Lookup(name="Cnb", values=(0.05, 0.05), **flat)}
    model = model.model_copy(update={"terms": terms,
                                     "mass": MassProperties(mass=20.0, Ix=3.0, Iy=2.0, Iz=4.5, Ixz=0.8)})
    probe = {"ic": {"ic/h-sl-ft": 1000.0, "ic/vt-fps": 100.0, "ic/alpha-rad": 0.0, "ic/beta-rad": 0.1}}
    extra = ["inertia/mass-slugs", "metrics/Sw-sqft", "metrics/bw-ft", "metrics/cbarw-ft",
             "accelerations/pdot-rad_sec2", "accelerations/qdot-rad_sec2", "accelerations/rdot-rad_sec2"]
    answer = run_jsbsim(model, tmp_path, [probe], reads(model) + extra)
    got = answer["probes"][0]
    compare(model, answer, [probe])
    assert got["inertia/mass-slugs"] * SLUG == pytest.approx(model.mass.mass, rel=1e-7)  # JSBSim's g0 is rounded
    assert got["metrics/Sw-sqft"] * FT ** 2 == pytest.approx(model.S, rel=1e-15)
    assert got["metrics/bw-ft"] * FT == pytest.approx(model.b, rel=1e-15)
    assert got["metrics/cbarw-ft"] * FT == pytest.approx(model.cbar, rel=1e-15)
    L = got["moments/l-aero-lbsft"] * LBF * FT
    N = got["moments/n-aero-lbsft"] * LBF * FT
    m = model.mass
    det = m.Ix * m.Iz - m.Ixz ** 2
    assert got["accelerations/pdot-rad_sec2"] == pytest.approx((m.Iz * L + m.Ixz * N) / det, rel=1e-6)
    assert got["accelerations/rdot-rad_sec2"] == pytest.approx((m.Ix * N + m.Ixz * L) / det, rel=1e-6)
    assert abs(got["accelerations/qdot-rad_sec2"]) < 1e-6


def test_the_output_is_deterministic(freya):
    assert emit_jsbsim(freya) == emit_jsbsim(freya)
    assert emit_jsbsim(freya) == emit_jsbsim(freya.model_copy(deep=True))


def test_the_folder_layout_and_every_file_starts_with_the_banner(freya):
    files = emit_jsbsim(freya)
    assert sorted(files) == ["aircraft/freya/Models/freya.ac", "aircraft/freya/Models/freya.xml",
                             "aircraft/freya/aero.xml", "aircraft/freya/engine/datcomkit_direct.xml",
                             "aircraft/freya/engine/datcomkit_motor.xml", "aircraft/freya/freya-set.xml",
                             "aircraft/freya/freya.xml", "aircraft/freya/launch_init.xml", "scripts/freya_launch.xml"]
    assert files["aircraft/freya/Models/freya.ac"].startswith("AC3Db\n")  # AC3D has no comments: no banner
    for path, text in files.items():
        if path.endswith(".ac"):
            continue
        assert text.startswith("<!--\n"), path
        head = text[:text.index("-->")]
        for line in banner_lines(freya, "jsbsim"):
            assert line in head, (path, line)
        ET.fromstring(text)  # well-formed
        assert text.isascii()


def test_a_hostile_name_gives_well_formed_xml_that_loads(freya, tmp_path):
    name = 'Fr*/eya <wing> & "quotes" \'single\' back\\slash\nnew line -- é'
    model = freya.model_copy(update={"name": name})
    files = emit_jsbsim(model)
    stem = identifier(name).lower()
    assert f"aircraft/{stem}/{stem}.xml" in files
    for path, text in files.items():
        if not path.endswith(".ac"):  # the AC3D model is not XML
            ET.fromstring(text)  # every other file is well-formed XML
        assert text.isascii(), path
    root = ET.fromstring(files[f"aircraft/{stem}/{stem}.xml"])
    assert root.get("name") == name  # the name survives, newline and all
    assert xml_text("a\x00b\x1fc") == "a?b?c"
    probes = random_probes(model, 3, seed=3)
    compare(model, run_jsbsim(model, tmp_path, probes, reads(model)), probes)


def _odd_shapes_model() -> AeroModel:
    """Axes with a single breakpoint (dropped), a term that is a constant, a 1-D table over Mach."""
    def lookup(name, axes, breakpoints, values, unit="-"):
        return Lookup(name=name, axes=axes, breakpoints=breakpoints, values=values, unit=unit)
    terms = {
        "CL": lookup("CL", ("alpha", "mach"), ((0.05,), (0.2, 0.5, 0.9)), (0.3, 0.35, 0.5)),  # over Mach only
        "CD": lookup("CD", ("alpha", "mach"), ((0.05,), (0.3,)), (0.04,)),  # a constant
        "Cm": lookup("Cm", ("alpha",), ((-0.1, 0.0, 0.3),), (0.05, 0.0, -0.2)),
        "Cmq": lookup("Cmq", ("alpha", "mach"), ((-0.1, 0.3), (0.3,)), (-8.0, -9.0), "1/rad"),
        "dCD_de": lookup("dCD_de", ("alpha", "delta"), ((0.1,), (-0.3, 0.0, 0.3)), (0.02, 0.0, 0.03)),
        "dCn_da": lookup("dCn_da", ("alpha", "delta"), ((-0.1, 0.3), (-0.2, 0.2)), (0.01, -0.01, 0.02, -0.02)),
        "CYda": lookup("CYda", ("alpha", "mach"), ((-0.1, 0.3), (0.3,)), (0.1, 0.2), "1/rad"),
    }
    return AeroModel(name="odd shapes", source=None, cases={}, S=10.0, cbar=1.5, b=7.0,
                     mass=MassProperties(mass=500.0, Ix=400.0, Iy=900.0, Iz=1200.0), terms=terms)


def test_single_breakpoint_axes_are_dropped_and_constants_are_values(tmp_path):
    model = _odd_shapes_model()
    aero = ET.fromstring(emit_jsbsim(model)["aircraft/odd_shapes/aero.xml"])
    functions = {f.get("name"): f for f in aero.findall("function")}
    assert [v.text for v in functions["aero/term/CL"].iter("independentVar")] == ["velocities/mach"]
    assert functions["aero/term/CD"].find("value").text == "0.04"
    assert [v.text for v in functions["aero/term/dCD_de"].iter("independentVar")] == ["fcs/elevator-pos-rad"]
    assert [v.text for v in functions["aero/term/dCn_da"].iter("independentVar")] == [
        "aero/alpha-rad", "fcs/left-aileron-pos-rad"]
    probes = random_probes(model, 40, seed=4)
    compare(model, run_jsbsim(model, tmp_path, probes, reads(model)), probes)


def test_what_jsbsim_cannot_take_is_refused_with_the_term_named():
    model = _odd_shapes_model()
    unsorted = model.terms["Cm"].model_copy(update={"breakpoints": ((0.0, -0.1, 0.3),)})
    with pytest.raises(ValueError, match="Cm: the alpha breakpoints"):
        emit_jsbsim(model.model_copy(update={"terms": {**model.terms, "Cm": unsorted}}))
    infinite = model.terms["Cm"].model_copy(update={"values": (0.05, math.inf, 0.0)})
    with pytest.raises(ValueError, match="finite"):
        emit_jsbsim(model.model_copy(update={"terms": {**model.terms, "Cm": infinite}}))


def _corpus_outputs() -> list[Path]:
    return sorted(CORPUS.rglob("*.out")) if CORPUS.is_dir() else []


@needs_corpus
def test_every_corpus_model_repeats_the_reference_at_100_states(tmp_path):
    """Each output with a static table, emitted, loaded and probed in its own JSBSim process."""
    models = []
    for path in _corpus_outputs():
        try:
            models.append((path, compile_model(read_out(path))))
        except CompileError as error:
            assert "no static table" in str(error), path
    assert len(models) >= 85

    def check(item):
        k, (path, model) = item
        probes = random_probes(model, 100, seed=k)
        answer = run_jsbsim(model, tmp_path / str(k), probes, reads(model))
        return path, max(compare(model, answer, probes).values())

    with ThreadPoolExecutor(max_workers=min(8, os.cpu_count() or 1)) as pool:
        worst = dict(pool.map(check, enumerate(models)))
    assert max(worst.values()) < RELATIVE, max(worst.items(), key=lambda kv: kv[1])


def test_freya_repeats_the_reference_at_rest_and_as_the_airspeed_vanishes(freya, tmp_path):
    """V = 0 and V -> 0 with every rate non-zero: JSBSim's forces equal the reference's (0 at rest).

    The rate terms carry no division by V (qbar S term q c/2V = rho V S term q c/4), so JSBSim,
    which takes alpha = beta = 0 below its smallest airspeed, computes what the reference does.
    """
    probes = [{"ic": {"ic/h-sl-ft": 500.0, "ic/vt-fps": V, "ic/alpha-rad": 0.1, "ic/beta-rad": 0.05,
                      "ic/p-rad_sec": 0.7, "ic/q-rad_sec": -0.4, "ic/r-rad_sec": 0.3},
               "set": {"fcs/elevator-cmd-norm": 0.3, "fcs/aileron-cmd-norm": -0.2, "fcs/rudder-cmd-norm": 0.1}}
              for V in (0.0, 1e-6, 1e-3, 0.5)]
    answer = run_jsbsim(freya, tmp_path, probes, reads(freya))
    at_rest = answer["probes"][0]
    assert at_rest["velocities/vt-fps"] == 0.0 and at_rest["velocities/q-aero-rad_sec"] == -0.4
    assert all(at_rest[name] == 0.0 for name in (*FORCE_AXES.values(), *MOMENT_AXES.values()))
    worst = compare(freya, answer, probes)
    assert max(worst.values()) < RELATIVE


def test_the_invalid_xml_characters_are_those_xml_excludes():
    """Every code point: replaced exactly when XML 1.0's Char production (its section 2.2) excludes it."""
    from datcomkit.targets.jsbsim import _INVALID_XML

    def allowed(c: int) -> bool:
        return c in (0x9, 0xA, 0xD) or 0x20 <= c <= 0xD7FF or 0xE000 <= c <= 0xFFFD or 0x10000 <= c <= 0x10FFFF

    everything = "".join(map(chr, range(0x110000)))
    assert [ord(c) for c in _INVALID_XML.findall(everything)] == [c for c in range(0x110000) if not allowed(c)]
