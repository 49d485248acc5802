"""Every control channel of the emitted JSBSim aircraft moves its surface and what depends on it, in the real engine.

For each channel (elevator, aileron, rudder, flap) a command of +0.5 is set at a flight condition: the surface's
``-pos-rad`` is half its travel (the model's, :meth:`AeroModel.travel`), ``-pos-deg`` the same in degrees and
``-pos-norm`` 0.5 (what FlightGear animates; the right aileron's is -0.5); the aerodynamic moment the
surface drives (pitch, roll, yaw) moves by what the reference model gives for that deflection (JSBSim's forces
equal the model's within 1e-6 elsewhere; here the difference of two states, so the same tolerance relative to the
moment).  A channel without a term (the transport has no rudder derivative: DATCOM computes none) still moves
its surface, the moment does not move, and the model lists the rudder terms as missing.
"""

from __future__ import annotations

import math

import pytest

import datcomkit
from datcomkit.aero.model import Controls, State
from tests.conftest import CORPUS, SAMPLES
from tests.test_emit_jsbsim import FT, LBF, run_jsbsim

pytest.importorskip("jsbsim", reason="the PyPI jsbsim package is not installed")

AIRCRAFT = {"navion": (CORPUS / "Navion" / "Navion.out", SAMPLES / "navion.toml"),
            "citation": (CORPUS / "Citation" / "Citation.out", SAMPLES.parent / "tests" / "data" / "citation.toml"),
            "transport": (SAMPLES / "own_transport_ft.out", SAMPLES / "own_transport.toml"),
            "trainer": (SAMPLES.parent / "tests" / "data" / "own_trainer_ft" / "own_trainer_ft.out",
                        SAMPLES.parent / "tests" / "data" / "own_trainer_ft" / "own_trainer.toml")}
CHANNELS = {  # command, the model's control, the surface properties' stem, the moment it drives
    "elevator": ("fcs/elevator-cmd-norm", "delta_e", "fcs/elevator", "moments/m-aero-lbsft", "M"),
    "aileron": ("fcs/aileron-cmd-norm", "delta_a", "fcs/left-aileron", "moments/l-aero-lbsft", "L"),
    "rudder": ("fcs/rudder-cmd-norm", "delta_r", "fcs/rudder", "moments/n-aero-lbsft", "N"),
    "flap": ("fcs/flap-cmd-norm", "delta_f", "fcs/flap", "moments/m-aero-lbsft", "M"),
}
IC = {"ic/h-sl-ft": 3000.0, "ic/vt-fps": 200.0, "ic/alpha-rad": 0.05, "ic/beta-rad": 0.0}


@pytest.mark.parametrize("name", sorted(AIRCRAFT))
def test_every_channel_moves_its_surface_and_its_moment(name, tmp_path):
    output, airframe = AIRCRAFT[name]
    if not output.exists():
        pytest.skip(f"{output} is not here: ../shared (public corpus, not shipped) is absent")
    model = datcomkit.compile(output, airframe)
    read = sorted({f"{stem}-pos-{unit}" for _, _, stem, _, _ in CHANNELS.values() for unit in ("rad", "deg", "norm")}
                  | {"fcs/right-aileron-pos-norm", "atmosphere/rho-slugs_ft3", "velocities/vt-fps", "velocities/mach",
                     "aero/alpha-rad", "aero/alphadot-rad_sec"}
                  | {moment for *_, moment, _ in CHANNELS.values()})
    zero = {command: 0.0 for command, *_ in CHANNELS.values()}
    probes = [{"ic": IC, "set": zero}] + [{"ic": IC, "set": {**zero, command: 0.5}}
                                          for command, *_ in CHANNELS.values()]
    answer = run_jsbsim(model, tmp_path, probes, read)
    rest, moved = answer["probes"][0], dict(zip(CHANNELS, answer["probes"][1:]))
    rho = rest["atmosphere/rho-slugs_ft3"] * LBF / FT ** 4  # kg/m^3 (slug/ft^3 = lbf s^2/ft^4)
    speed = rest["velocities/vt-fps"] * FT
    for channel, (command, control, stem, moment, axis) in CHANNELS.items():
        got = moved[channel]
        low, high = model.travel(control)
        travel = max(abs(low), abs(high)) if control != "delta_f" else high
        assert got[f"{stem}-pos-rad"] == pytest.approx(0.5 * travel, rel=1e-12), channel
        assert got[f"{stem}-pos-deg"] == pytest.approx(math.degrees(0.5 * travel), rel=1e-12), channel
        assert got[f"{stem}-pos-norm"] == pytest.approx(0.5, rel=1e-12), channel
        if channel == "aileron":
            assert got["fcs/right-aileron-pos-norm"] == pytest.approx(-0.5, rel=1e-12)
        # Each state at the alpha-dot JSBSim had (it takes it from its previous evaluation's accelerations).
        def reference_moment(value: float, probe: dict) -> float:
            state = State(alpha=rest["aero/alpha-rad"], V=speed, mach=rest["velocities/mach"],
                          alpha_dot=probe["aero/alphadot-rad_sec"])
            return model.forces_moments(state, Controls(**{control: value}), rho=rho)[axis]

        reference = {"rest": reference_moment(0.0, rest), "moved": reference_moment(0.5 * travel, got)}
        wanted = (reference["moved"] - reference["rest"]) / (LBF * FT)  # lbf ft
        change = got[moment] - rest[moment]
        scale = max(abs(rest[moment]), abs(got[moment]), 1.0)
        assert change == pytest.approx(wanted, abs=1e-5 * scale), (channel, change, wanted)
        if wanted == 0.0:  # no term of this control in the model: the surface moves, the model says what is missing
            assert control != "delta_r" or any(term.endswith("dr") for term in model.missing), model.missing
        else:
            assert abs(change) > 1e-6 * scale, f"{channel}: the {axis} moment did not move"
