"""The landing gear's layout (datcomkit.aero.gear), checked by statics computed here, not by the placement code.

For every aircraft: the wheels' static loads carry the weight and balance about the CG (a rigid aircraft at rest
on three points), the springs compress by the stated amount under those loads, the tip-back and turnover angles
are the rule's, the tail clears the ground at the rotation angle, and what the airframe file gives is kept.
"""

from __future__ import annotations

import math

import pytest

import datcomkit
from datcomkit.aero.cases import CompileError
from datcomkit.aero.gear import ROTATION, TIP_BACK, TURNOVER, gear_layout
from datcomkit.derive.airframe import AirframeError, Gear, loads_airframe
from tests.conftest import SAMPLES

G = 9.80665
TRAINER = SAMPLES.parent / "tests" / "data" / "own_trainer_ft"


def _model(output, airframe_text=None, airframe=None):
    frame = loads_airframe(airframe_text) if airframe_text is not None else airframe
    return datcomkit.compile(output, frame)


@pytest.fixture(scope="module")
def transport():
    return datcomkit.compile(SAMPLES / "own_transport_ft.out", SAMPLES / "own_transport.toml")


@pytest.fixture(scope="module")
def trainer():
    return datcomkit.compile(TRAINER / "own_trainer_ft.out", TRAINER / "own_trainer.toml")


def _statics(model):
    gear = model.gear
    wheels = {w.name: w for w in gear.wheels}
    xcg, zcg = model.cg or model.moment_reference
    return gear, wheels, xcg, zcg


@pytest.mark.parametrize("which", ["transport", "trainer"])
def test_the_wheels_carry_the_weight_and_balance_about_the_cg(which, request):
    model = request.getfixturevalue(which)
    gear, wheels, xcg, _ = _statics(model)
    weight = model.mass.mass * (model.flight.g if model.flight else G)
    assert sum(w.load for w in wheels.values()) == pytest.approx(weight, rel=1e-12)
    assert sum(w.load * (w.x - xcg) for w in wheels.values()) == pytest.approx(0.0, abs=1e-9 * weight)
    assert sum(w.load * w.y for w in wheels.values()) == pytest.approx(0.0, abs=1e-9 * weight)
    for w in wheels.values():  # each spring compresses by the gap between its free contact and the ground line
        assert w.load / w.spring == pytest.approx(gear.ground_z - w.z, rel=1e-12)
        # the damper is 0.6 of critical for the mass the wheel carries
        assert w.damping == pytest.approx(2 * 0.6 * math.sqrt(w.spring * w.load / G), rel=1e-12)
    assert {w.brake for w in wheels.values()} == {"LEFT", "RIGHT", "NONE"}
    assert wheels["NOSE"].steer > 0 and wheels["LEFT_MAIN"].steer == 0


@pytest.mark.parametrize("which", ["transport", "trainer"])
def test_the_tip_back_turnover_and_tail_clearance_angles(which, request):
    model = request.getfixturevalue(which)
    gear, wheels, xcg, zcg = _statics(model)
    height = zcg - gear.ground_z
    main, nose = wheels["RIGHT_MAIN"], wheels["NOSE"]
    assert math.atan2(main.x - xcg, height) == pytest.approx(TIP_BACK, abs=1e-12)
    # The turnover angle: the CG's height over its distance to the line through the nose and a main wheel.
    dx, dy = main.x - nose.x, main.y - nose.y
    distance = abs(dx * (0.0 - nose.y) - dy * (xcg - nose.x)) / math.hypot(dx, dy)
    assert math.atan2(height, distance) <= TURNOVER + 1e-9
    # Rotated nose up by 12 deg about the main wheels, no point of the body's underside is below the ground.
    body = model.geometry.body
    for x, r, zc in zip(body.x, body.radius, body.z_center):
        if x > main.x:
            below = (zc - r) - gear.ground_z - (x - main.x) * math.tan(ROTATION)
            assert below >= -1e-9, (x, below)


def test_the_airframe_files_places_are_kept(trainer):
    text = (TRAINER / "own_trainer.toml").read_text() + (
        '\n[gear]\nnose_x_m = 0.8\nmain_x_m = 2.6\nmain_y_m = 1.3\nground_z_m = -1.4\nstatic_compression_m = 0.08\n')
    model = _model(TRAINER / "own_trainer_ft.out", text)
    wheels = {w.name: w for w in model.gear.wheels}
    assert wheels["NOSE"].x == 0.8 and wheels["LEFT_MAIN"].x == 2.6 and wheels["RIGHT_MAIN"].y == 1.3
    assert model.gear.ground_z == -1.4 and all(w.z == pytest.approx(-1.48) for w in wheels.values())
    assert not any("main wheels at" in note for note in model.gear.notes)  # nothing placed by the rule


def test_a_taildragger_sits_on_three_wheels_nose_up(trainer):
    text = (TRAINER / "own_trainer.toml").read_text() + '\n[gear]\ntype = "taildragger"\n'
    model = _model(TRAINER / "own_trainer_ft.out", text)
    gear, wheels, xcg, zcg = _statics(model)
    main, tail = wheels["LEFT_MAIN"], wheels["TAIL"]
    assert main.x < xcg < tail.x and tail.brake == "NONE" and tail.steer > 0
    assert math.degrees(math.atan2(tail.z - main.z, tail.x - main.x)) == pytest.approx(11.0, abs=1e-9)
    rest = math.radians(11.0)  # the balance about the CG along the ground at the three-point attitude
    assert sum(w.load * ((w.x - xcg) * math.cos(rest) + (w.z + w.load / w.spring - zcg) * math.sin(rest))
               for w in wheels.values()) == pytest.approx(0.0, abs=1e-6 * model.mass.mass)


def test_a_launched_aircraft_has_only_structural_points():
    model = datcomkit.compile(SAMPLES / "freya.out", SAMPLES / "freya.toml")
    assert model.gear.kind == "none" and model.gear.launch == "hand"
    assert model.gear.wheels == () and {c.name for c in model.gear.contacts} >= {"LEFT_WING_TIP", "RIGHT_WING_TIP"}


def test_gear_errors_name_the_key():
    base = (SAMPLES / "freya.toml").read_text().split("\n[gear]")[0]
    with pytest.raises(AirframeError, match="tail_x_m is a taildragger's"):
        loads_airframe(base + '\n[gear]\ntail_x_m = 0.3\n')
    with pytest.raises(AirframeError, match="no wheels to place: main_x_m"):
        loads_airframe(base + '\n[gear]\ntype = "none"\nmain_x_m = 0.3\n')
    with pytest.raises(AirframeError, match="launch and launch_speed_m_s are for"):
        loads_airframe(base + '\n[gear]\nlaunch = "catapult"\n')
    with pytest.raises(CompileError, match="between the nose wheel"):
        _model(SAMPLES / "freya.out", base + '\n[gear]\nnose_x_m = 0.5\n')


def test_no_body_no_places_is_an_error_that_says_what_to_give():
    class Bare:
        body, surfaces = None, ()

    with pytest.raises(CompileError, match="give main_x_m, ground_z_m and nose_x_m"):
        gear_layout(Bare(), Gear(), 1.0, G, (0.0, 0.0))


def test_a_cg_below_the_body_is_refused_before_any_wheel_is_placed():
    """SenecaII's card puts its body 0.6 m above its ZCG = 0: no ground line can lie under the body and the CG."""
    class Body:
        x, radius, z_center = (0.0, 4.0, 8.0), (0.0, 0.6, 0.0), (1.2, 1.2, 1.2)

    class Geometry:
        body, surfaces = Body(), ()

    with pytest.raises(CompileError, match=r"the ground line \(z [0-9.]+ m\) must be below the CG \(z 0.000 m\)"):
        gear_layout(Geometry(), Gear(), 1000.0, G, (3.0, 0.0))
