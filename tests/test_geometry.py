"""The card's geometry (datcomkit.aero.geometry) against planform.py and against what DATCOM printed."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

import datcomkit
from datcomkit.aero.geometry import card_geometry, geometry_of, naca_thickness
from datcomkit.aero.planform import mean_chord
from tests.conftest import SAMPLES

TRAINER = Path(__file__).parent / "data" / "own_trainer_ft" / "own_trainer_ft.dcm"
CARDS = {"freya": SAMPLES / "freya.dcm", "ux6": SAMPLES / "ux6.dcm",
         "own_transport_ft": SAMPLES / "own_transport_ft.dcm", "own_trainer_ft": TRAINER}
# the surfaces of the PART pages of each output, with the case whose effective card printed them first
PRINTED = {"freya": (1, {"WING": "wing"}),
           "own_transport_ft": (1, {"WING": "wing", "HORIZONTAL TAIL": "htail", "VERTICAL TAIL": "vtail"}),
           "own_trainer_ft": (1, {"WING": "wing"})}

NO_BODY_CARD = """ $FLTCON NMACH=1.0, MACH(1)=0.2, NALPHA=3.0, ALSCHD(1)=0.0,2.0,4.0$
 $SYNTHS XCG=4.0, XW=3.0, ZW=0.0, ALIW=2.0, XVF=5.0, ZVF=-0.5$
 $WGPLNF CHRDR=2.0, CHRDTP=1.0, SSPN=5.0, SSPNE=4.5, SAVSI=10.0,
   CHSTAT=0.25, TYPE=1.0$
 $VFPLNF CHRDR=1.0, CHRDTP=0.5, SSPN=1.0, SSPNE=1.0, SAVSI=20.0,
   CHSTAT=0.0, TYPE=1.0$
NEXT CASE
"""


def _cases(name):
    return datcomkit.read_card(CARDS[name]).effective()


@pytest.mark.parametrize("name", sorted(CARDS))
def test_wing_area_and_mac_equal_planform_py(name):
    case = _cases(name)[0]
    wing = geometry_of(case).surface("wing")
    expected = mean_chord(case)
    mac, x_le, station = wing.mean_chord()
    # planform.py sums closed-form per-panel values, the geometry integrates its own sections: the same
    # quantities by two routes, so they agree to rounding (1e-12 relative).
    assert wing.area() == pytest.approx(expected.area, rel=1e-12)
    assert mac == pytest.approx(expected.mac, rel=1e-12)
    assert x_le == pytest.approx(expected.x_le, rel=1e-12)
    assert station == pytest.approx(expected.y, rel=1e-12)


def _printed_planforms(out: Path) -> dict[str, list[str]]:
    """{surface title: [area, taper, AR, sweep, MAC, X(MAC), Y(MAC)] as printed} of the first BASIC PLANFORM
    PROPERTIES table, read from the raw text."""
    text = out.read_text(encoding="latin-1")
    table = text[text.index("BASIC PLANFORM PROPERTIES"):]
    rows = {}
    for title, numbers in re.findall(r"^0\s+([A-Z ]+?)\s*\n\s+TOTAL THEORITICAL\s*\n\+\s+(.+)$", table, re.M):
        rows.setdefault(title, numbers.split()[:7])
    return rows


def _tolerance(printed: str) -> float:
    """Half a unit of the last digit DATCOM printed (it rounds), and a little more for its 4-byte REALs."""
    mantissa, _, exponent = printed.partition("E")
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    return 0.5 * 10.0 ** (int(exponent or 0) - decimals) * 1.01 + 1e-6 * abs(float(printed))


@pytest.mark.parametrize("name", sorted(PRINTED))
def test_area_mac_and_its_position_equal_datcoms_part_page(name):
    case_number, surfaces = PRINTED[name]
    case = _cases(name)[case_number - 1]
    unit = case.dim.metres
    rows = _printed_planforms(CARDS[name].with_suffix(".out"))
    assert set(surfaces) <= set(rows)
    geometry = geometry_of(case)
    for title, surface_name in surfaces.items():
        area, _, _, _, mac, x_mac, y_mac = rows[title]
        surface = geometry.surface(surface_name)
        chord, x_le, station = surface.mean_chord()
        assert surface.area() / unit ** 2 == pytest.approx(float(area), abs=_tolerance(area)), title
        assert chord / unit == pytest.approx(float(mac), abs=_tolerance(mac)), title
        # X(MAC) is printed at the MAC's quarter chord, in the card's x (no shift of BODY X(1) shows)
        assert (x_le + chord / 4.0) / unit == pytest.approx(float(x_mac), abs=_tolerance(x_mac)), title
        # Y(MAC): the station along the panel; of the vertical tail DATCOM prints its height, ZV included
        height = surface.section_at(station).z if surface.vertical else station
        assert height / unit == pytest.approx(float(y_mac), abs=_tolerance(y_mac)), title


def test_transport_frame_mirroring_dihedral_incidence_and_tails():
    case = _cases("own_transport_ft")[0]
    ft = case.dim.metres
    geometry = geometry_of(case)
    wing, htail, vtail = (geometry.surface(n) for n in ("wing", "htail", "vtail"))
    # the cranked wing: a section at the root, at the break (SSPN - SSPNOP = 16 ft) and at the tip
    assert [s.chord / ft for s in wing.sections] == pytest.approx([19.0, 12.0, 5.2])
    assert wing.stations()[1] / ft == pytest.approx(16.0)
    assert wing.span_tip() / ft == pytest.approx(46.0)
    tip = wing.sections[-1]
    assert tip.z / ft == pytest.approx(-2.5 + 16.0 * math.sin(math.radians(4.0)) + 30.0 * math.sin(math.radians(6.0)))
    assert tip.twist == pytest.approx(math.radians(-2.0))
    assert wing.incidence == pytest.approx(math.radians(1.5))
    # incidence turns the root about its quarter chord, leading edge up
    root = wing.sections[0]
    le = wing.point(root, wing.normal_at(0.0), 0.0)
    assert le[2] == pytest.approx(root.z + math.sin(wing.incidence) * root.chord / 4.0, rel=1e-6)
    assert wing.mirrored and htail.mirrored and not vtail.mirrored
    (_, _), (y0, y1), _ = geometry.bounds()
    assert y0 == pytest.approx(-y1)
    assert vtail.vertical and vtail.sections[0].z / ft == pytest.approx(5.0)
    assert vtail.sections[-1].z / ft == pytest.approx(5.0 + 22.0)
    assert {s.y for s in vtail.sections} == {0.0}
    assert (wing.thickness, htail.thickness, vtail.thickness) == (0.15, 0.10, 0.12)
    assert geometry.cg == pytest.approx((48.0 * ft, 0.0))
    assert geometry.body.radius[5] / ft == pytest.approx(6.2)


def test_card_geometry_takes_the_controls_of_every_case():
    geometry = card_geometry(_cases("own_transport_ft"))
    controls = {c.name: c for c in geometry.controls}
    assert set(controls) == {"Elevator", "Flap", "LeftAileron", "RightAileron"}
    assert controls["Elevator"].surface == "htail"  # case 2: SYMFLP with the tail of case 1 carried by SAVE
    assert controls["Flap"].surface == "wing"  # case 3: a new wing-body case
    ft = 0.3048
    assert (controls["RightAileron"].span_in / ft, controls["RightAileron"].side) == (pytest.approx(30.5), "right")
    assert any("no rudder" in note for note in geometry.notes)


def test_freya_areas_from_a_body_of_areas_and_what_is_left_out():
    geometry = card_geometry(_cases("freya"))
    body = geometry.body
    assert body.radius[2] == pytest.approx(math.sqrt(0.001062 / math.pi))
    assert body.x[0] == pytest.approx(-0.03)
    assert [c.name for c in geometry.controls] == ["Flap"]  # the elevons: the ailerons of case 2 overlap it
    assert any("LeftAileron not drawn" in note for note in geometry.notes)
    assert any("CHSTAT" in note for note in geometry.notes)
    assert geometry.surface("htail") is None and any("no horizontal tail" in n for n in geometry.notes)


def test_ux6_body_contours_and_section_coordinates():
    geometry = geometry_of(_cases("ux6")[0])
    cm = 0.01
    body = geometry.body
    assert len(body.x) == 19  # NX: the 20th ZL value is not a station
    assert body.z_center[4] == pytest.approx((5.8 + 0.0) / 2 * cm)
    assert body.half_height[4] == pytest.approx(5.8 / 2 * cm)
    assert body.radius[4] == pytest.approx(6.5 * cm)
    wing = geometry.surface("wing")
    assert wing.thickness == pytest.approx(0.091176 + 0.035294)  # max YUPPER - YLOWER of the card
    assert wing.thickness_source == "$WGSCHR YUPPER - YLOWER"


def test_a_card_without_body_and_a_ventral_fin():
    card = datcomkit.reads_card(NO_BODY_CARD)
    geometry = geometry_of(card.effective()[0])
    ft = 0.3048
    assert geometry.body is None and "no body: the case has no $BODY" in geometry.notes
    fin = geometry.surface("vfin")
    assert fin.vertical and fin.sections[0].z == pytest.approx(-0.5 * ft)
    assert fin.sections[-1].z == pytest.approx(-1.5 * ft)  # down from ZVF
    assert any("no thickness on the card" in n for n in geometry.notes)
    assert geometry.surface("wing").thickness == 0.10


@pytest.mark.parametrize("family, designation, expected", [
    ("4", "0012", 0.12), ("5", "23014", 0.14), ("6", "65A010", 0.10), ("6", "652-415", 0.15),
    ("6", "64A204 A=0.8", 0.04), ("1", "16-212", 0.12), ("S", "1-50.0-2.5", None),
])
def test_naca_thickness(family, designation, expected):
    assert naca_thickness(family, designation) == (pytest.approx(expected) if expected is not None else None)
