"""The JSBSim aircraft's optional engine ([propulsion] engine = "piston" | "electric"): its files pass JSBSim's
schema, the real JSBSim runs it, and its thrust is that of a propeller of its power.

In JSBSim (a child process: :func:`tests.test_emit_jsbsim.run_jsbsim`) ``forces/hold-down`` holds the aircraft
still (its accelerations zero) at rest or at the airframe's airspeed while the engine runs at full throttle and
the propeller's rpm settles (30 s).  The estimates the thrust is held to are momentum theory's, independent of
the tables (datcomkit.targets.jsbsim_engines builds them from other rules):

* at rest, T = (2 rho A)^(1/3) (FM P)^(2/3) (actuator disc of area A, shaft power P, figure of merit FM):
  JSBSim's thrust must lie between FM 0.6 and 0.85 (measured propellers: 0.6-0.8) with P the shaft power
  JSBSim reports; for the piston also with P its rated power, a static shaft power of 75-100 % of it
  (a fixed-pitch propeller holds the engine below its rated rpm at rest);
* at the airframe's airspeed V in level flight the thrust is positive and below P / V (an efficiency T V / P
  below 1: 0.6-0.9 asked, a fixed-pitch propeller at its design point).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

import datcomkit
from datcomkit.convert import summary
from datcomkit.derive.airframe import AirframeError, loads_airframe
from datcomkit.errors import EmitError
from datcomkit.targets.jsbsim import emit_jsbsim
from datcomkit.targets.jsbsim_engines import HP
from tests.conftest import CORPUS, SAMPLES

NAVION = (CORPUS / "Navion" / "Navion.out", SAMPLES / "navion.toml")
FREYA = (SAMPLES / "freya.out", SAMPLES / "freya.toml")
NAVION_POWER = 152870.0  # W: the Navion's 205 hp Continental E-185
FREYA_POWER = 80.0  # W: a 0.568 kg flying wing's motor, 140 W/kg (a typical electric park flyer's)
SCHEMA = CORPUS.parent / "jsbsim" / "JSBSim.xsd"
FT, LBF = 0.3048, 0.45359237 * 9.80665
SLUG_FT3 = 0.45359237 * 9.80665 / 0.3048 / 0.3048 ** 3  # kg/m^3 per slug/ft^3


def _with_propulsion(path: Path, keys: str) -> str:
    """The airframe file at ``path`` with ``keys`` at the top of its [propulsion] (a new section without one)."""
    text = path.read_text(encoding="utf-8")
    if "[propulsion]\n" in text:
        return text.replace("[propulsion]\n", f"[propulsion]\n{keys}\n", 1)
    return text + f"\n[propulsion]\n{keys}\n"


def _model(aircraft, keys: str):
    output, airframe = aircraft
    if not output.exists():
        pytest.skip(f"{output} is not here: ../shared (public corpus, not shipped) is absent")
    return datcomkit.compile(output, loads_airframe(_with_propulsion(airframe, keys), source=str(airframe)))


def navion_piston():
    return _model(NAVION, f'engine = "piston"\npower_W = {NAVION_POWER!r}')


def freya_electric():
    return _model(FREYA, f'engine = "electric"\npower_W = {FREYA_POWER!r}')


def _aircraft_file(model) -> str:
    name = datcomkit.targets.base.identifier(model.name).lower()
    return emit_jsbsim(model)[f"aircraft/{name}/{name}.xml"]


def _diameter_m(files: dict[str, str]) -> float:
    path = next(p for p in files if p.endswith("engine/datcomkit_propeller.xml"))
    element = ET.fromstring(files[path]).find("diameter")
    assert element.get("unit") == "IN"
    return float(element.text) * 0.0254


# --- the default is today's output ----------------------------------------------------------------------------

@pytest.mark.parametrize("aircraft", [FREYA, (SAMPLES / "own_transport_ft.out", SAMPLES / "own_transport.toml")],
                         ids=["freya", "transport"])
def test_the_thrust_law_default_writes_what_an_explicit_thrust_law_writes(aircraft):
    output, airframe = aircraft
    default = datcomkit.compile(output, airframe)
    explicit = _model(aircraft, 'engine = "thrust_law"')
    assert default.propulsion.engine == "thrust_law"
    default_files, explicit_files = emit_jsbsim(default), emit_jsbsim(explicit)
    assert _aircraft_file(default) == _aircraft_file(explicit)
    assert default_files == explicit_files
    assert not any(p.endswith(("datcomkit_propeller.xml", "datcomkit_piston.xml")) for p in default_files)
    assert "not comparable" not in _aircraft_file(default)
    assert not [line for line in summary(default) if "jsbsim engine" in line]


# --- the airframe keys ----------------------------------------------------------------------------------------

@pytest.mark.parametrize(("keys", "named"), [
    ('engine = "piston"', "power_W"),
    ('engine = "electric"\npower_W = -5.0', "power_W"),
    ('engine = "electric"\npower_W = 80.0\npropeller_diameter_m = 0.0', "propeller_diameter_m"),
    ('engine = "electric"\npower_W = 80.0\npropeller_rpm = nan', "propeller_rpm"),
    ('engine = "electric"\npower_W = 80.0\nfuel_kg = 0.1', "fuel_kg"),
    ('engine = "piston"\npower_W = 80.0\nfuel_kg = 0.6', "fuel_kg"),   # more than Freya's 0.568 kg
    ("power_W = 80.0", "power_W"),   # the thrust law has no engine to give a power to
    ('engine = "turbofan"\npower_W = 80.0', "engine"),
])
def test_engine_keys_are_validated_with_the_key_named(keys, named):
    with pytest.raises(AirframeError, match=named):
        loads_airframe(_with_propulsion(FREYA[1], keys))


def test_a_propeller_that_cannot_be_sized_is_refused_with_the_keys_to_change():
    model = _model(FREYA, f'engine = "electric"\npower_W = {FREYA_POWER!r}\npropeller_rpm = 30000.0\n'
                   'propeller_diameter_m = 0.3')   # a tip at 471 m/s
    with pytest.raises(EmitError, match="propeller_rpm"):
        emit_jsbsim(model)


# --- what the files and the summary say -----------------------------------------------------------------------

def test_the_files_say_that_jsbsims_trim_is_no_longer_datcomkits():
    model = freya_electric()
    files = emit_jsbsim(model)
    aircraft = _aircraft_file(model)
    assert "JSBSim's trim is not comparable with datcomkit's" in aircraft
    assert "<engine file=\"datcomkit_electric\">" in aircraft and "<thruster file=\"datcomkit_propeller\">" in aircraft
    assert "propeller-law" not in aircraft and "<tank" not in aircraft
    assert set(p.rsplit("/", 1)[1] for p in files if "/engine/" in p) == {"datcomkit_electric.xml",
                                                                          "datcomkit_propeller.xml"}
    assert all("not comparable" in text for path, text in files.items() if path.endswith(".xml")
               and "/Models/" not in path and not path.endswith("-set.xml"))   # every JSBSim file's banner
    lines = [line for line in summary(model) if "jsbsim engine" in line]
    assert any("not comparable" in line for line in lines) and any("defaulted" in line for line in lines)
    # Raymer's two-blade diameter, 22 in x (power/hp)^(1/4): the stated default
    assert _diameter_m(files) == pytest.approx(22 * 0.0254 * (FREYA_POWER / HP) ** 0.25, rel=1e-12)


def test_the_piston_has_a_full_tank_inside_the_airframes_mass():
    model = _model(FREYA, f'engine = "piston"\npower_W = {FREYA_POWER!r}')
    root = ET.fromstring(_aircraft_file(model).encode())
    tank = root.find("propulsion/tank")
    assert tank.get("type") == "FUEL" and root.find("propulsion/engine/feed").text.strip() == "0"
    fuel_lbs = float(tank.find("contents").text)
    assert fuel_lbs == float(tank.find("capacity").text)
    assert fuel_lbs * 0.45359237 == pytest.approx(0.1 * model.mass.mass, rel=1e-12)   # 10 % of mass_kg
    empty_lbs = float(root.find("mass_balance/emptywt").text)
    assert (empty_lbs + fuel_lbs) * 0.45359237 == pytest.approx(model.mass.mass, rel=1e-12)


def test_the_aircraft_file_passes_jsbsims_schema_with_each_engine():
    """The aircraft file with each engine kind against JSBSim.xsd (the engine and propeller files have no
    schema: JSBSim.xsd declares no piston_engine, electric_engine or propeller root; JSBSim loads them below)."""
    etree = pytest.importorskip("lxml.etree", reason="lxml (the test extra) is not installed")
    if not SCHEMA.is_file():
        pytest.skip(f"{SCHEMA} is not here: JSBSim's schema is shared project data, not shipped")
    schema = etree.XMLSchema(etree.parse(str(SCHEMA)))
    models = [freya_electric(), _model(FREYA, f'engine = "piston"\npower_W = {FREYA_POWER!r}')]
    if NAVION[0].exists():
        models.append(navion_piston())
    for model in models:
        text = _aircraft_file(model)
        assert schema.validate(etree.fromstring(text.encode())), (model.propulsion.engine,
                                                                 list(schema.error_log)[:3])


# --- in the real JSBSim ---------------------------------------------------------------------------------------

READ = ["propulsion/engine[0]/thrust-lbs", "forces/fbx-prop-lbs", "propulsion/engine[0]/propeller-rpm",
        "propulsion/engine[0]/power-hp", "propulsion/engine[0]/set-running", "velocities/vt-fps",
        "atmosphere/rho-slugs_ft3", "propulsion/engine[0]/propeller-power-ftlbps"]
STEPS = 3600  # 30 s at JSBSim's 1/120 s: the rpm settles in a few seconds


def _fly(model, tmp_path, start: dict) -> tuple[dict, dict]:
    """JSBSim's full-throttle engine held at rest at sea level and at the airframe's airspeed and altitude."""
    pytest.importorskip("jsbsim", reason="the PyPI jsbsim package is not installed")
    from tests.test_emit_jsbsim import run_jsbsim

    held = {"forces/hold-down": 1.0, "fcs/throttle-cmd-norm[0]": 1.0, **start}
    flight = model.flight
    probes = [{"ic": {"ic/h-sl-ft": 0.0, "ic/vt-fps": 0.0, "ic/alpha-deg": 0.0, "ic/theta-deg": 0.0},
               "set": held, "steps": STEPS},
              {"ic": {"ic/h-sl-ft": flight.altitude / FT, "ic/vt-fps": flight.airspeed / FT, "ic/gamma-deg": 0.0,
                      "ic/alpha-deg": 3.0}, "set": held, "steps": STEPS}]
    rest, cruise = run_jsbsim(model, tmp_path, probes, READ)["probes"]
    return rest, cruise


def _momentum(rho: float, diameter: float, power: float, merit: float) -> float:
    """Momentum theory's static thrust [N] of a disc of ``diameter`` [m] absorbing ``power`` [W]."""
    return (2.0 * rho * math.pi * diameter ** 2 / 4.0) ** (1.0 / 3.0) * (merit * power) ** (2.0 / 3.0)


def _check(model, rest, cruise, rated: float) -> None:
    diameter = _diameter_m(emit_jsbsim(model))
    for state in (rest, cruise):
        assert state["propulsion/engine[0]/thrust-lbs"] == pytest.approx(state["forces/fbx-prop-lbs"], rel=1e-12)
    # at rest: the shaft power JSBSim turns the propeller with, and momentum theory's thrust for it
    shaft = rest["propulsion/engine[0]/propeller-power-ftlbps"] * FT * LBF  # W
    rho = rest["atmosphere/rho-slugs_ft3"] * SLUG_FT3
    thrust = rest["propulsion/engine[0]/thrust-lbs"] * LBF
    assert rest["velocities/vt-fps"] == pytest.approx(0.0, abs=1e-9)
    assert _momentum(rho, diameter, shaft, 0.6) < thrust < _momentum(rho, diameter, shaft, 0.85), (thrust, shaft)
    assert _momentum(rho, diameter, 0.75 * rated, 0.6) < thrust < _momentum(rho, diameter, rated, 0.85)
    # at the airframe's airspeed: a positive thrust below P / V
    speed = cruise["velocities/vt-fps"] * FT
    assert speed == pytest.approx(model.flight.airspeed, rel=1e-6)
    thrust = cruise["propulsion/engine[0]/thrust-lbs"] * LBF
    shaft = cruise["propulsion/engine[0]/propeller-power-ftlbps"] * FT * LBF
    assert 0.0 < thrust < shaft / speed and shaft <= rated * (1 + 1e-9)
    assert 0.6 < thrust * speed / shaft < 0.9, thrust * speed / shaft


@pytest.mark.parametrize("start", [
    {"propulsion/set-running": -1.0},  # JSBSim's InitRunning: magnetos both, mixture 1, running
    {"fcs/mixture-cmd-norm[0]": 1.0, "propulsion/magneto_cmd": 3.0, "propulsion/starter_cmd": 1.0},  # by hand
], ids=["set-running", "mixture-magnetos-starter"])
def test_the_navions_piston_engine_runs_and_pulls_as_a_205_hp_propeller(start, tmp_path):
    model = navion_piston()
    rest, cruise = _fly(model, tmp_path, start)
    assert rest["propulsion/engine[0]/set-running"] == 1.0 and cruise["propulsion/engine[0]/set-running"] == 1.0
    static_power = rest["propulsion/engine[0]/power-hp"] * HP
    assert 0.75 * NAVION_POWER < static_power <= NAVION_POWER   # held below its 2700 rpm by the fixed pitch
    assert rest["propulsion/engine[0]/propeller-rpm"] < 2700.0
    _check(model, rest, cruise, NAVION_POWER)


def test_freyas_electric_motor_turns_its_propeller_from_rest(tmp_path):
    model = freya_electric()
    rest, cruise = _fly(model, tmp_path, {})
    for state in (rest, cruise):   # the motor's power x the throttle, absorbed by the settled propeller
        assert state["propulsion/engine[0]/power-hp"] * HP == pytest.approx(FREYA_POWER, rel=1e-9)
        assert state["propulsion/engine[0]/propeller-power-ftlbps"] * FT * LBF == pytest.approx(FREYA_POWER,
                                                                                              rel=1e-6)
    _check(model, rest, cruise, FREYA_POWER)
