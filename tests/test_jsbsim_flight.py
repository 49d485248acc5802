"""The emitted JSBSim aircraft flies like the model: JSBSim's own trim and linearisation against datcomkit's.

JSBSim (PyPI ``jsbsim``, in a child process: :func:`tests.test_emit_jsbsim.run_jsbsim`) trims the
emitted aircraft with ``do_trim(1)`` (tFull: alpha, throttle, pitch trim, and phi, aileron,
rudder) at the airframe file's airspeed and altitude, and linearises it there with
central differences through the FDM: each body state (u, v, w, p, q, r, phi, theta) set by
``ic/*`` and ``run_ic()``, the accelerations read back.  JSBSim computes alpha-dot from the
accelerations of its previous evaluation, so ``run_ic()`` is repeated until alpha-dot stops
changing: the fixed point is the consistent alpha-dot of the implicit equations.  (JSBSim's own
``FGLinearization`` does not do that: its alpha row lacks the factor 1/(1 - e) of the implicit
alpha-dot, e = (u0 Z_ad - w0 X_ad)/V^2, -0.026 for the Navion with DATCOM's CLad 3.77, which
moves the Navion's near-critical short-period roots by 3.6 %; its lateral block, which has no
alpha-dot, is compared below.)  The differences are about the state JSBSim trimmed, on its
round, rotating earth; datcomkit's model is flat-earth with the air density of the trim held (no
altitude state) and no heading or position, which touches only the slow modes.

Gravity: JSBSim's is WGS84's at the equator (``accelerations/gravity-ft_sec2``, read back) less
the centrifugal term of the earth's rotation; datcomkit's trim is run with that same g
(``[flight] g_m_s2``), so that the comparison is of the models, not of two gravities.
"""

from __future__ import annotations

import math
import random
from pathlib import Path

import numpy as np
import pytest

import datcomkit
from datcomkit.derive.airframe import loads_airframe
from tests.conftest import CORPUS, SAMPLES
from tests.test_emit_jsbsim import FT, LBF, run_jsbsim

pytest.importorskip("jsbsim", reason="the PyPI jsbsim package is not installed")

EARTH_RATE = 7.292115e-5  # rad/s, WGS84
EQUATORIAL_RADIUS = 6378137.0  # m
AIRCRAFT = {
    "freya": (SAMPLES / "freya.out", SAMPLES / "freya.toml"),
    "transport": (SAMPLES / "own_transport_ft.out", SAMPLES / "own_transport.toml"),
    "navion": (CORPUS / "Navion" / "Navion.out", SAMPLES / "navion.toml"),
}
READ = ["aero/alpha-rad", "attitude/theta-rad", "fcs/elevator-pos-rad", "fcs/throttle-cmd-norm[0]",
        "forces/fbx-prop-lbs", "accelerations/gravity-ft_sec2", "velocities/vt-fps", "position/h-sl-ft",
        "accelerations/udot-ft_sec2", "accelerations/wdot-ft_sec2", "accelerations/qdot-rad_sec2",
        "attitude/phi-rad", "fcs/left-aileron-pos-rad", "fcs/rudder-pos-rad", "simulation/trim-completed"]


def _airframe_with_g(path: Path, g: float):
    text = path.read_text()
    return loads_airframe(text.replace("[flight]\n", f"[flight]\ng_m_s2 = {g!r}\n", 1), source=str(path))


def _flown(name, tmp_path):
    output, airframe = AIRCRAFT[name]
    if not output.exists():
        pytest.skip(f"{output} is not here: ../shared (public corpus, not shipped) is absent")
    model = datcomkit.compile(output, airframe)
    flight = model.flight
    trim = {"ic": {"ic/h-sl-ft": flight.altitude / FT, "ic/vt-fps": flight.airspeed / FT, "ic/gamma-deg": 0.0,
                   "ic/alpha-deg": 3.0, "ic/beta-deg": 0.0},
            "mode": 1, "read": READ, "dt": 1 / 240, "steps": 240, "linearize": True,
            "differences": [1e-4 * flight.airspeed / FT] * 3 + [1e-4] * 5}   # ft/s; rad/s, rad
    result = run_jsbsim(model, tmp_path, [], READ, trim=trim)["trim"]
    assert result["trimmed"], result
    after = result["after"]
    h = after["position/h-sl-ft"] * FT
    g = after["accelerations/gravity-ft_sec2"] * FT - EARTH_RATE ** 2 * (EQUATORIAL_RADIUS + h)
    ours = datcomkit.compile(output, _airframe_with_g(airframe, g))
    return ours, result, g


@pytest.fixture(scope="module", params=sorted(AIRCRAFT))
def flown(request, tmp_path_factory):
    return request.param, *_flown(request.param, tmp_path_factory.mktemp(request.param))


def test_jsbsims_trim_of_the_emitted_aircraft_is_datcomkits(flown):
    name, model, result, g = flown
    after = result["after"]
    assert after["simulation/trim-completed"] == 1 and 9.75 < g < 9.79
    point = datcomkit.trim(model)
    assert math.degrees(after["aero/alpha-rad"]) == pytest.approx(math.degrees(point.alpha), abs=0.05), name
    assert math.degrees(after["fcs/elevator-pos-rad"]) == pytest.approx(math.degrees(point.delta_e), abs=0.1), name
    assert after["fcs/throttle-cmd-norm[0]"] == pytest.approx(point.delta_T, rel=0.01), name
    assert after["forces/fbx-prop-lbs"] * LBF == pytest.approx(point.thrust, rel=0.01), name
    # wings level: tFull found no bank, aileron or rudder to add
    assert abs(after["attitude/phi-rad"]) < 1e-6 and abs(after["fcs/left-aileron-pos-rad"]) < 1e-6
    # and it holds: one second later, the same airspeed
    assert result["held"]["velocities/vt-fps"] == pytest.approx(after["velocities/vt-fps"], rel=1e-3)


def _differenced_blocks(differences):
    """The (u, w, q, theta) and (v, p, r, phi) blocks of the FDM's central differences, in SI units (the
    blocks' eigenvalues do not depend on the units; converted for the record)."""
    A = np.array(differences["columns"]).T   # rows: u', v', w', p', q', r', phi', theta' (ft/s^2, rad/s^2)
    lon, lat = [0, 2, 4, 7], [1, 3, 5, 6]
    return A[np.ix_(lon, lon)], A[np.ix_(lat, lat)]


def _fgl_lateral(linear):
    names = linear["x_names"]
    lat = [names.index(n) for n in ("Beta", "Phi", "P", "R")]
    return np.array(linear["A"])[np.ix_(lat, lat)]


# Freya with seed 000's propeller law (S_p C_p 0.012 m^2, k 30 m/s: a static thrust of 6.6 N at sea level)
PROPELLER_FREYA = ((SAMPLES / "freya.toml").read_text()
                   + '\n[propulsion]\nlaw = "propeller"\nS_prop_C_prop_m2 = 0.012\nk_m_s = 30.0\n')
FAST = ("short period", "roll subsidence", "dutch roll")


def _assert_modes_match(name, linear, theirs):
    for mode in linear.modes():
        tolerance = 0.02 if mode.name in FAST else 0.10
        for re, im in mode.eigenvalues:
            ours = complex(re, im)
            nearest = theirs[np.argmin(np.abs(theirs - ours))]
            assert abs(nearest - ours) <= tolerance * abs(ours), (name, mode.name, ours, theirs)


def test_jsbsims_linearization_has_datcomkits_modes(flown):
    """Each eigenvalue of each of our modes has a JSBSim eigenvalue within 2 % (the fast modes) or 10 %
    (phugoid and spiral, which JSBSim's round, rotating earth and gravity gradient touch)."""
    name, model, result, _ = flown
    lin = datcomkit.linearize(model)
    lon, lat = _differenced_blocks(result["differences"])
    _assert_modes_match(name, lin.longitudinal, np.linalg.eigvals(lon))
    _assert_modes_match(name, lin.lateral, np.linalg.eigvals(lat))
    _assert_modes_match(name, lin.lateral, np.linalg.eigvals(_fgl_lateral(result["linear"])))


def test_the_propeller_law_flies_in_jsbsim_as_in_the_model(tmp_path):
    """Seed 000's T = 1/2 rho S_p C_p [(k dT)^2 - V^2] (the Throttle channel and the external force): JSBSim's
    thrust at random
    throttles, speeds and altitudes is the model's (to 1e-9: exact unit factors; JSBSim's density is its own
    atmosphere's, read back)."""
    model = datcomkit.compile(SAMPLES / "freya.out", loads_airframe(PROPELLER_FREYA))
    rng = random.Random(5)
    probes = [{"ic": {"ic/h-sl-ft": rng.uniform(0, 3000), "ic/vt-fps": rng.uniform(5, 25) / FT, "ic/alpha-deg": 2.0},
               "set": {"fcs/throttle-cmd-norm[0]": rng.uniform(0.0, 1.0)}} for _ in range(12)]
    read = ["forces/fbx-prop-lbs", "forces/fbx-external-lbs", "fcs/throttle-cmd-norm[0]", "velocities/vt-fps",
            "atmosphere/rho-slugs_ft3"]
    answer = run_jsbsim(model, tmp_path, probes, read)
    rho_si = LBF / FT ** 4  # kg/m^3 per slug/ft^3 (1 slug = 1 lbf s^2/ft)
    negative = 0
    for got in answer["probes"]:
        want = model.thrust.thrust(got["fcs/throttle-cmd-norm[0]"], got["velocities/vt-fps"] * FT,
                                   got["atmosphere/rho-slugs_ft3"] * rho_si)
        jsbsim_thrust = (got["forces/fbx-prop-lbs"] + got["forces/fbx-external-lbs"]) * LBF
        assert jsbsim_thrust == pytest.approx(want, rel=1e-9, abs=1e-12)
        negative += want < 0
    assert negative > 0   # the law's windmilling drag (V > k dT) is flown too, not clipped at 0


SCHEMA = CORPUS.parent / "jsbsim" / "JSBSim.xsd"


def test_the_emitted_files_pass_jsbsims_own_schema():
    """JSBSim is silent about elements it does not know, so the aircraft and aerodynamics files are checked
    against its JSBSim.xsd and the scripts against JSBSimScript.xsd (../shared/jsbsim, not shipped: LGPL).  Not
    checked: the engine and thruster files (the schema declares no electric_engine or direct root element), the
    initialization files (no schema) and FlightGear's files (its own PropertyList format)."""
    etree = pytest.importorskip("lxml.etree", reason="lxml (the test extra) is not installed")
    if not SCHEMA.is_file():
        pytest.skip(f"{SCHEMA} is not here: JSBSim's schema is shared project data, not shipped")
    aircraft = etree.XMLSchema(etree.parse(str(SCHEMA)))
    scripts = etree.XMLSchema(etree.parse(str(SCHEMA.with_name("JSBSimScript.xsd"))))
    models = [datcomkit.compile(output, airframe) for output, airframe in AIRCRAFT.values() if output.exists()]
    models.append(datcomkit.compile(SAMPLES / "freya.out", loads_airframe(PROPELLER_FREYA)))
    checked = {"aircraft": 0, "script": 0}
    for model in models:
        name = datcomkit.targets.base.identifier(model.name).lower()
        for path, text in datcomkit.emit(model, "jsbsim").items():
            if path.startswith("scripts/"):
                schema, kind = scripts, "script"
            elif path in (f"aircraft/{name}/{name}.xml", f"aircraft/{name}/aero.xml"):
                schema, kind = aircraft, "aircraft"
            else:
                continue
            assert schema.validate(etree.fromstring(text.encode())), (path, list(schema.error_log)[:3])
            checked[kind] += 1
    assert checked["aircraft"] == 2 * len(models) and checked["script"] == len(models)
