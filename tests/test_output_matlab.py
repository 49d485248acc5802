"""MATLAB-style ``datcomimport`` dicts (datcomkit.output.matlab) against the printed outputs.

Golden values are typed from the raw ``.out`` text; each assertion's comment
names the file and line it was read from.  The corpus (``../shared/corpus``) is
shared project data, not part of the repository: without it these tests skip.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from datcomkit.output import OutputError, read_out
from datcomkit.output.matlab import datcomimport, datcomimport_file
from tests.conftest import CORPUS, needs_corpus

pytestmark = needs_corpus

SETUP_FIELDS = ("case mach alt alpha nmach nalt nalpha rnnub hypers loop sref cbar blref dim deriv "
                "stmach tsmach save stype trim damp build part highsym highasy ndelta delta deltal "
                "deltar config version").split()
STATIC = "cd cl cm cn ca xcp cla cma cyb cnb clb".split()
DOWNWASH = "qqinf eps depsdalp".split()
DYNAMIC = "clq cmq clad cmad clp cyp cnp cnr clr".split()
SYMMETRIC = "dcl_sym dcm_sym dclmax_sym dcdmin_sym clad_sym cha_sym chd_sym".split()


def load(name: str) -> list[dict]:
    return datcomimport_file(CORPUS / name / f"{name}.out")


@pytest.fixture(scope="module")
def freya() -> list[dict]:
    return load("freya")


@pytest.fixture(scope="module")
def transport() -> list[dict]:
    return load("own_transport_ft")


@pytest.fixture(scope="module")
def bizjet() -> list[dict]:
    return load("own_bizjet_deg_m")


@pytest.fixture(scope="module")
def ex6() -> list[dict]:
    return load("ex6")


def assert_nan(value) -> None:
    assert np.all(np.isnan(value)), value


# ---- freya: SYMFLP case then ASYFLP STYPE 4, carried by SAVE -----------------------------


def test_freya_setup(freya):
    elevator, aileron = freya
    assert len(freya) == 2
    assert elevator["case"] == "ELEVATOR ANALYSIS, CASE 1"
    assert elevator["version"] == 1976
    assert elevator["dim"] == "m" and elevator["deriv"] == "rad"
    np.testing.assert_allclose(elevator["mach"], [0.04])
    np.testing.assert_allclose(elevator["alt"], [150.0])
    assert (elevator["nmach"], elevator["nalt"], elevator["nalpha"], elevator["loop"]) == (1, 1, 13, 1)
    np.testing.assert_allclose(elevator["alpha"], [-0.2, 0, 1, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20])
    assert elevator["save"] and elevator["damp"] and elevator["part"] and not elevator["trim"]
    assert elevator["highsym"] and not elevator["highasy"] and elevator["stype"] is None
    assert elevator["build"] == 1
    assert elevator["ndelta"] == 9
    np.testing.assert_allclose(elevator["delta"], [-12, -9, -6, -3, 0, 3, 6, 9, 12])
    assert elevator["config"] == {"downwash": False, "body": True, "wing": True, "htail": False,
                                  "vtail": False, "vfin": False}
    assert not any(field in elevator for field in DOWNWASH)
    # the aileron case echoes only $ASYFLP: FLTCON and OPTINS come from the SAVE of case 1
    assert aileron["case"] == "AILERON ANALYSIS, CASE 1"
    np.testing.assert_allclose(aileron["mach"], [0.04])
    assert aileron["nalpha"] == 13 and aileron["sref"] == pytest.approx(0.2712)
    assert aileron["highasy"] and not aileron["highsym"] and aileron["stype"] == 4
    np.testing.assert_allclose(aileron["deltal"], [-12, -9, -6, -3, 0, 3, 6, 9, 12])
    np.testing.assert_allclose(aileron["deltar"], [12, 9, 6, 3, 0, -3, -6, -9, -12])
    assert aileron["delta"].size == 0
    assert not aileron["damp"] and "clq" not in aileron


def test_freya_static(freya):
    elevator = freya[0]
    for field in STATIC:
        assert elevator[field].shape == (13, 1, 1, 1)
    alpha14 = list(elevator["alpha"]).index(14.0)
    assert elevator["cd"][alpha14, 0, 0, 0] == pytest.approx(0.170)  # freya.out line 197
    assert elevator["cla"][alpha14, 0, 0, 0] == pytest.approx(3.038)  # freya.out line 197 (3.038E+00)
    assert elevator["cl"][0, 0, 0, 0] == pytest.approx(-0.032)  # freya.out line 188


def test_freya_first_row_only(freya):
    elevator = freya[0]
    assert elevator["cyb"][0, 0, 0, 0] == pytest.approx(-7.733e-03)  # freya.out line 188
    assert elevator["cnb"][0, 0, 0, 0] == pytest.approx(-1.274e-03)  # freya.out line 188
    assert_nan(elevator["cyb"][1, 0, 0, 0])  # freya.out line 189: blank under CYB
    assert_nan(elevator["cyb"][1:, 0, 0, 0])  # freya.out lines 189-200: printed on row 1 only
    assert elevator["clb"][1, 0, 0, 0] == pytest.approx(4.143e-03)  # freya.out line 189: CLB on every row
    assert elevator["clq"][0, 0, 0, 0] == pytest.approx(1.622)  # freya.out line 215 (1.622E+00)
    assert elevator["cmq"][0, 0, 0, 0] == pytest.approx(-0.6148)  # freya.out line 215 (-6.148E-01)
    assert_nan(elevator["clq"][1:, 0, 0, 0])  # freya.out lines 216-227: blank under CLQ
    assert_nan(elevator["cmq"][1:, 0, 0, 0])
    assert elevator["clp"][1, 0, 0, 0] == pytest.approx(-0.2242)  # freya.out line 216


def test_freya_ndm_is_nan(freya):
    elevator = freya[0]
    assert_nan(elevator["clad"])  # freya.out lines 215-227: CLAD is NDM, then blank
    assert_nan(elevator["cmad"])  # freya.out line 215: CMAD is NDM
    assert_nan(elevator["clad_sym"])  # freya.out lines 313-321: (CLA)D is NDM on every row
    for field in ("clad", "cmad", "clad_sym"):
        assert not np.any(elevator[field] == 0) and not np.any(elevator[field] == 99999)


def test_freya_symmetric(freya):
    elevator = freya[0]
    for field in SYMMETRIC:
        assert elevator[field].shape == (9, 1, 1)
    assert elevator["dcdi_sym"].shape == (13, 9, 1, 1)
    assert elevator["dcl_sym"][0, 0, 0] == pytest.approx(-0.156)  # freya.out line 313 (DELTA=-12)
    assert elevator["dcm_sym"][0, 0, 0] == pytest.approx(0.0589)  # freya.out line 313
    assert elevator["chd_sym"][0, 0, 0] == pytest.approx(-1.028e-02)  # freya.out line 313
    assert elevator["cha_sym"][0, 0, 0] == pytest.approx(-1.322e-03)  # freya.out line 313
    assert_nan(elevator["cha_sym"][1:, 0, 0])  # freya.out lines 314-321: (CH)A blank
    alpha14 = list(elevator["alpha"]).index(14.0)
    assert elevator["dcdi_sym"][alpha14, 0, 0, 0] == pytest.approx(-2.07e-02)  # freya.out line 337
    assert elevator["dcdi_sym"][0, 8, 0, 0] == pytest.approx(2.20e-03)  # freya.out line 328 (DELTA=12)


def test_freya_asymmetric(freya):
    aileron = freya[1]
    assert aileron["clroll"].shape == (9, 1, 1)
    assert aileron["cn_asy"].shape == (13, 9, 1, 1)
    alpha14 = list(aileron["alpha"]).index(14.0)
    # freya.out line 422: ALPHA 14.0, (DELTAL-DELTAR) = -24.0
    assert aileron["cn_asy"][alpha14, 0, 0, 0] == pytest.approx(6.217e-03)
    # freya.out lines 429-437: (CL)ROLL per (DELTAL, DELTAR)
    np.testing.assert_allclose(aileron["clroll"][:, 0, 0],
                               [-2.9715e-02, -2.2421e-02, -1.4947e-02, -7.4735e-03, 0.0,
                                7.4735e-03, 1.4947e-02, 2.2421e-02, 2.9715e-02])


# ---- own_transport_ft: LOOP 1, three Mach/altitude pairs on the diagonal ------------------


def test_transport_loop1_diagonal(transport):
    total = transport[0]
    np.testing.assert_allclose(total["mach"], [0.2, 0.45, 0.7])
    np.testing.assert_allclose(total["alt"], [0.0, 10000.0, 25000.0])
    assert (total["nmach"], total["nalt"], total["nalpha"], total["loop"]) == (3, 3, 20, 1)
    assert total["dim"] == "ft" and total["deriv"] == "rad"
    assert total["config"]["downwash"] and total["config"]["htail"] and total["config"]["vtail"]
    for field in STATIC + DOWNWASH + DYNAMIC:
        assert total[field].shape == (20, 3, 3, 1), field
    assert total["cd"][0, 0, 0, 0] == pytest.approx(0.026)  # own_transport_ft.out line 409 (M 0.2)
    assert total["cl"][0, 0, 0, 0] == pytest.approx(-0.347)  # own_transport_ft.out line 409
    assert total["cyb"][0, 0, 0, 0] == pytest.approx(-1.057)  # own_transport_ft.out line 409
    assert total["cl"][0, 1, 1, 0] == pytest.approx(-0.357)  # own_transport_ft.out line 591 (M 0.45)
    assert total["cd"][0, 2, 2, 0] == pytest.approx(0.018)  # own_transport_ft.out line 827 (M 0.7)
    assert_nan(total["cl"][0, 2, 2, 0])  # own_transport_ft.out line 827: CL is NDM
    assert total["clq"][0, 0, 0, 0] == pytest.approx(16.52)  # own_transport_ft.out line 466
    assert total["clq"][0, 1, 1, 0] == pytest.approx(17.29)  # own_transport_ft.out line 648
    assert total["cmq"][0, 2, 2, 0] == pytest.approx(-51.54)  # own_transport_ft.out line 884
    # off the diagonal: no such Mach/altitude pair was run
    off = ~np.eye(3, dtype=bool)
    for field in STATIC + DYNAMIC:
        assert_nan(total[field][:, off, 0])


def test_transport_symmetric_on_diagonal(transport):
    elevator = transport[1]
    assert elevator["nmach"] == elevator["nalt"] == 3  # FLTCON carried by SAVE
    assert elevator["dcl_sym"].shape == (9, 3, 3)
    assert elevator["dcdi_sym"].shape == (20, 9, 3, 3)
    assert elevator["dcl_sym"][0, 0, 0] == pytest.approx(-0.180)  # own_transport_ft.out line 1171
    assert elevator["dcl_sym"][0, 1, 1] == pytest.approx(-0.174)  # own_transport_ft.out line 1278
    assert elevator["dcl_sym"][0, 2, 2] == pytest.approx(-0.173)  # own_transport_ft.out line 1551
    assert_nan(elevator["dcm_sym"][0, 2, 2])  # own_transport_ft.out line 1551: D(CM) is NDM
    assert_nan(elevator["dcl_sym"][:, ~np.eye(3, dtype=bool)])


# ---- own_bizjet_deg_m: LOOP 3 over 2 Mach x 2 altitudes, BUILD -----------------------------


def test_bizjet_loop3_grid_and_build(bizjet):
    (case,) = bizjet
    np.testing.assert_allclose(case["mach"], [0.3, 0.6])
    np.testing.assert_allclose(case["alt"], [1000.0, 9000.0])
    assert case["loop"] == 3 and case["dim"] == "m" and case["deriv"] == "deg"
    assert case["build"] == 10
    for field in STATIC + DOWNWASH + DYNAMIC:
        assert case[field].shape == (15, 2, 2, 10), field
    # every Mach/altitude point of the grid is filled for the complete configuration
    assert not np.isnan(case["cd"][0, :, :, 9]).any()
    # own_bizjet_deg_m.out line 3023: WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL, M 0.6, 9000 m
    assert case["cd"][0, 1, 1, 9] == pytest.approx(0.020)
    assert case["cl"][0, 1, 1, 9] == pytest.approx(-0.231)
    assert case["cyb"][0, 1, 1, 9] == pytest.approx(-1.338e-02)
    assert_nan(case["cyb"][1, 1, 1, 9])  # own_bizjet_deg_m.out line 3024: CYB blank
    assert case["cl"][2, 1, 1, 9] == pytest.approx(0.201)  # own_bizjet_deg_m.out line 3025
    assert case["clq"][0, 1, 1, 9] == pytest.approx(0.2069)  # own_bizjet_deg_m.out line 3070
    # build axis: configurations in printed order, the body alone first
    assert case["cd"][0, 1, 1, 0] == pytest.approx(0.008)  # own_bizjet_deg_m.out line 2480
    assert case["cyb"][1, 1, 1, 0] == pytest.approx(-1.611e-03)  # own_bizjet_deg_m.out line 2481
    assert_nan(case["xcp"][2, 1, 1, 0])  # own_bizjet_deg_m.out line 2482: XCP is ******


# ---- ex6: plain-flap aileron then spoiler-slot-deflector (STYPE 3) -------------------------


def test_ex6_spoiler(ex6):
    aileron, spoiler = ex6
    assert aileron["stype"] == 4 and spoiler["stype"] == 3
    assert spoiler["highasy"] and spoiler["ndelta"] == 5  # NDELTA carried from case 1 by SAVE
    assert spoiler["deltal"].size == 0 and spoiler["deltar"].size == 0
    assert spoiler["nalt"] == 1 and np.isnan(spoiler["alt"]).all()  # RNNUB, no ALT
    np.testing.assert_allclose(spoiler["rnnub"], [4.26e6])
    for field in ("xsc", "hsc", "ddc", "dsc", "clroll", "cn_asy"):
        assert spoiler[field].shape == (5, 1, 1), field
    # ex6.out lines 184-188: XS/C HS/C DD/C DS/C (CL)ROLL CN
    np.testing.assert_allclose(spoiler["xsc"][:, 0, 0], [0.0357, 0.0710, 0.0956, 0.1182, 0.1365])
    np.testing.assert_allclose(spoiler["hsc"][:, 0, 0], [0, 0, 0, 0, 0])
    np.testing.assert_allclose(spoiler["ddc"][:, 0, 0], [0.0130, 0.0261, 0.0380, 0.0513, 0.0630])
    np.testing.assert_allclose(spoiler["dsc"][:, 0, 0], [0.0130, 0.0261, 0.0380, 0.0513, 0.0630])
    np.testing.assert_allclose(spoiler["clroll"][:, 0, 0], [3.2568e-04] * 5)
    np.testing.assert_allclose(spoiler["cn_asy"][:, 0, 0],
                               [8.395e-04, 1.685e-03, 2.454e-03, 3.313e-03, 4.068e-03])
    assert_nan(spoiler["xcp"][1, 0, 0, 0])  # ex6.out line 165: XCP is ******
    assert_nan(spoiler["cd"][7, 0, 0, 0])  # ex6.out line 171: CD blank at ALPHA 20
    assert spoiler["cl"][7, 0, 0, 0] == pytest.approx(0.992)  # ex6.out line 171


# ---- SysID_wingbody_aileron: differentially deflected tail (STYPE 5) -----------------------


def test_sysid_stype5_clroll():
    tail, elevator = load("SysID_wingbody_aileron")
    assert tail["stype"] == 5 and tail["ndelta"] == 5 and tail["nalpha"] == 1
    assert tail["clroll"].shape == (1, 5, 1, 1)  # [nalpha, ndelta, nmach, nalt]
    # SysID_wingbody_aileron.out line 235: -0.000E+00 -0.000E+00 0.000E+00 0.000E+00 0.000E+00
    np.testing.assert_allclose(tail["clroll"][0, :, 0, 0], [0.0] * 5)
    assert "cn_asy" not in tail
    assert elevator["highsym"] and elevator["dcl_sym"].shape == (5, 1, 1)


# ---- every corpus output ------------------------------------------------------------------


def corpus_outputs() -> list[Path]:
    if not CORPUS.is_dir():
        return []
    return sorted(p for p in CORPUS.rglob("*")
                  if p.is_file() and (p.suffix == ".out" or p.name == "for006.dat"))


@pytest.mark.parametrize("path", corpus_outputs(), ids=lambda p: str(p.relative_to(CORPUS)))
def test_every_corpus_output(path: Path):
    try:
        output = read_out(path)
    except OutputError as error:  # a reader problem, not this converter's
        pytest.skip(f"the output reader rejects the file: {error}")
    cases = datcomimport(output)
    assert len(cases) == len(output.cases)
    for case in cases:
        for field in SETUP_FIELDS:
            assert field in case, field
        assert case["version"] == 1976
        assert case["dim"] in ("ft", "m", "cm", "in") and case["deriv"] in ("deg", "rad")
        assert len(case["mach"]) == case["nmach"] and len(case["alt"]) == case["nalt"]
        assert len(case["alpha"]) == case["nalpha"]
        shape = (case["nalpha"], case["nmach"], case["nalt"], case["build"])
        for field in STATIC:
            assert case[field].shape == shape and case[field].dtype == float
        for field in DOWNWASH:
            assert (field in case) == case["config"]["downwash"]
        for field in DYNAMIC:
            assert (field in case) == case["damp"]
            if field in case:
                assert case[field].shape == shape
        if case["highsym"]:
            assert case["dcl_sym"].shape == (case["ndelta"], case["nmach"], case["nalt"])
            assert case["dcdi_sym"].shape == (case["nalpha"], case["ndelta"], case["nmach"], case["nalt"])
        for value in case.values():
            if isinstance(value, np.ndarray) and value.size:
                assert not np.any(value == 99999.0)
        assert isinstance(case["sref"], float) and not math.isinf(case["sref"])


def test_free_air_pages_of_a_ground_effect_run_are_kept():
    # Citation.out runs $GRNDEF: every static page says "GROUND EFFECTS INCLUDED ...", the first
    # with "GROUND HEIGHT= FREE AIR" (free-air results), the others at a ground height (Mach
    # printed as ******, MATLAB's ground-height dimension, left out).  The free-air page is data.
    cases = datcomimport_file(CORPUS / "published" / "CessnaCitationIIModel550" / "Citation.out")
    total = cases[2]
    assert total["case"] == "TOTAL: TOTAL: Citation II Model 550 Aircraft"
    # Citation.out:3924-3926, the free-air page of case 3: ALPHA -16, -8, -6; CL -1.311, -.637, -.435
    assert list(total["alpha"][:3]) == [-16.0, -8.0, -6.0]
    assert list(total["cl"][:3, 0, 0, 0]) == [-1.311, -0.637, -0.435]
    assert total["cm"][0, 0, 0, 0] == 0.3526  # Citation.out:3924
    assert all(np.isfinite(case["cl"]).sum() == 20 for case in cases)


def test_trim_fields_of_both_trim_layouts():
    # ex7: a control device on the tail (ex7.out:192, alpha -2: CL .081, DELTAT 5.6, D(CL MAX) .016)
    (ex7,) = load("ex7")
    assert ex7["trim"] and ex7["cl_utrim"].shape == (9, 1, 1)
    assert (ex7["cl_utrim"][0, 0, 0], ex7["delt_trim"][0, 0, 0], ex7["dclmax_trim"][0, 0, 0]) == (0.081, 5.6, 0.016)
    assert ex7["dcdmin_trim"][0, 0, 0] == 0.00024 and "cl_tailutrim" not in ex7
    # ex8: an all-movable stabilizer (ex8.out:142 and :156)
    (ex8,) = load("ex8")
    assert (ex8["cd_tailutrim"][0, 0, 0], ex8["cd_tailtrim"][0, 0, 0], ex8["aliht_tailtrim"][0, 0, 0]) == (
        0.002, 0.001, 1.1)
    assert (ex8["cl_trimi"][0, 0, 0], ex8["cd_trimi"][0, 0, 0]) == (-0.124, 0.021)
    assert "cl_utrim" not in ex8


def test_hypersonic_flap_fields():
    # ex11_pdasbuild.out:66-73, Mach 10: normal-force increment per spanwise foot, alpha x DELTA
    (case,) = load("ex11_pdasbuild")
    assert case["hypers"] and case["df_normal"].shape == (5, 10, 1)
    assert list(case["df_normal"][0, :3, 0]) == [0.0, 2.40e-2, 5.16e-2]  # :69
    assert case["df_normal"][4, 9, 0] == 5.65  # :73
    assert all(case[field].shape == (5, 10, 1) for field in ("df_axial", "cm_normal", "cm_axial", "cp_normal",
                                                             "cp_axial"))
    assert np.isnan(case["cp_normal"]).any() and not np.isnan(case["df_normal"]).any()  # 3.40E+38 cells


def test_transverse_jet_fields():
    (case,) = load("ex10")
    assert list(case["time"]) == [1.0, 2.0, 3.0, 4.0, 5.0]  # ex10.out:119
    assert list(case["ctrlfrc"]) == [1000.0, 2000.0, 1000.0, 500.0, 200.0]  # ex10.out:120, LB
    assert list(case["propelwt"]) == [0.0, 1.72, 3.44, 4.30, 4.63]  # ex10.out:135
    assert case["blayer"] == ["TURB", "TURB", "TURB", "TURB", "LAM"]
    assert all(len(case[field]) == 5 for field in ("locmach", "reynum", "jetpres", "massflow", "vacthr"))


# ---- auxiliary and partial output (PART) -----------------------------------------------------

AUXILIARY_SHAPES = {"wetarea_b": "run", "area_w_tt": "run", "friccoeff_vf_o": "run", "cla_b_ht": "run",
                    "lemac": "condition", "sidewash": "condition", "cmothetah": "condition",
                    "clbm14_bht": "condition", "dragdiv": "condition", "hiv_b_w": "alpha",
                    "despdalpeff": "alpha", "clalp_w": 5, "cd0mach": 4}


def test_freya_auxiliary_fields(freya):
    case = freya[0]
    shapes = {"run": (1, 1, 1), "condition": (1, 1), "alpha": (13, 1, 1), 5: (5, 1, 1), 4: (4, 1, 1)}
    for field, shape in AUXILIARY_SHAPES.items():
        assert case[field].shape == shapes[shape], field
    # freya.out:245, under WETTED AREA XCG ZCG BASE AREA ZERO LIFT DRAG BASE DRAG FRICTION DRAG PRESSURE DRAG
    assert [case[f][0, 0, 0] for f in ("wetarea_b", "xcg_b", "zcg_b", "basearea_b", "cd0_b", "basedrag_b",
                                       "fricdrag_b")] == [0.06615, 0.17, 0.0, 0.05, 0.03292, 0.02257, 0.01035]
    assert_nan(case["presdrag_b"])  # NA
    assert case["lemac"][0, 0] == 0.09  # freya.out:248 XCG RELATIVE TO THEORETICAL LEADING EDGE MAC
    # freya.out:259, the wing's TOTAL EXPOSED row
    assert [case[f"{p}_w_te"][0, 0, 0] for p in ("area", "taperratio", "aspectratio", "qcsweep", "mac", "qcmac",
                                                 "ymac", "cd0", "friccoeff")] == [
        0.2716, 0.758, 1.856, 23.965, 0.385, 0.195, 0.219, 0.0128, 0.00541]
    assert_nan(case["area_ht_tt"])  # freya has no horizontal tail
    # freya.out:270
    assert [case[f][0, 0, 0] for f in ("cla_b_w", "cla_w_b", "k_b_w", "k_w_b", "xacc_b_w")] == [
        0.00686, 0.04499, 0.1675, 1.099, 0.3277]
    assert case["clpgammacl0"][0, 0] == -0.18983 and case["cnptheta"][0, 0] == -0.00091741  # freya.out:292
    assert case["clbgamma"][0, 0] == -0.9883e-04 and math.isnan(case["cmothetah"][0, 0])  # freya.out:296, NA
    assert np.all(case["hiv_b_w"] == 0.0)  # freya.out:276-288
    assert case["gamma"][4, 0, 0] == 0.0 and math.isnan(case["gamma"][5, 0, 0])  # freya.out:281: NDM at 6 deg
    assert_nan(case["hiv_w_h"])  # NA


def test_transport_interference_and_sidewash(transport):
    case = transport[0]  # LOOP 1: Mach 0.2 at 0 ft is the pair (0, 0)
    # own_transport_ft.out:538-539
    assert [case[f][0, 0, 0] for f in ("cla_b_ht", "cla_ht_b", "k_b_ht", "k_ht_b")] == [
        0.00272, 0.01856, 0.1605, 1.095]
    assert case["sidewash"][0, 0] == 1.2478795  # own_transport_ft.out:539
    assert_nan(case["sidewash"][0, 1])  # off the LOOP 1 diagonal


def test_transonic_data_fairing_fields():
    case = load("ex2")[0]  # LOOP 1: Mach 0.9 at 2000 ft is the pair (1, 1)
    # ex2.out:251-264, *** WING DATA FAIRING ***
    assert case["cdlcl2_w"][1, 1] == 0.3584 and case["clbcl_w"][1, 1] == -0.003941
    assert case["fmach0_w"][1, 1] == 0.9474 and case["macha_w"][1, 1] == 1.032
    assert case["clab_w"][1, 1] == 0.02162 and case["clbm06_w"][1, 1] == -0.004594
    assert list(case["clalpmach_w"][:, 1, 1]) == [0.75, 0.962, 1.032, 1.102, 1.4]
    assert list(case["clalp_w"][:, 1, 1]) == [0.0266, 0.02544, 0.02266, 0.02162, 0.02414]
    assert_nan(case["clalp_w"][:, 0, 0])  # Mach 0.6 is subsonic: no fairing printed
    case = load("ex3")[0]
    # ex3.out:743-749, *** BODY-WING-HORIZONTAL TAIL DATA FAIRING *** at Mach 0.8
    assert case["dragdiv"][1, 0] == 0.931
    assert list(case["cd0mach"][:, 1, 0]) == [0.6, 0.7, 1.1, 1.4]
    assert list(case["cd0"][:, 1, 0]) == [0.01702, 0.01701, 0.02324, 0.02262]
