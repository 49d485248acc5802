"""Golden values of the output reader, typed by hand from the raw corpus text.

Each assertion names the file and line it was read from.  Values compare exactly:
the reader parses the very digits DATCOM printed, so ``==`` with the printed
decimal is the right test (the float of "0.808" is the float of 0.808).
"""

from __future__ import annotations

import math

import pytest

from datcomkit.output import Missing, read_out
from tests.conftest import CORPUS, SAMPLES, needs_corpus


def nan(value: float) -> bool:
    return math.isnan(value)


@pytest.fixture(scope="module")
def freya():
    return read_out(SAMPLES / "freya.out")


def row(table, alpha):
    i = table.index.values.index(alpha)
    return {name: column.values[i] for name, column in table.columns.items()}


# ---- Freya (samples/freya.out = corpus freya/freya.out): DIM M, DERIV RAD, two cases ---------

def test_freya_table_9_values_the_run_reproduces(freya):
    """Seed 001 Table 9 (alpha = 14 deg) against the run.

    The run reproduces CLq 1.622, CMq -0.6148 (the paper rounds to -0.6147), Clp -0.2357,
    Cnp 0.01685, CLalpha 3.038 at alpha 14.  The paper's own run differs on: CLalpha 3.0180,
    CMalpha -0.4445 (run -0.4489), CYbeta -0.0075 (run -7.733E-03), Clbeta -0.2804 (run
    -0.2841), Cnbeta -0.00105 (run -1.274E-03), CYp 0.1985 (run 0.1927).
    """
    static = freya.cases[0].tables("static")[0][1]
    dynamic = freya.cases[0].tables("dynamic")[0][1]
    assert row(static, 14.0)["CLA"] == 3.038            # freya.out:197
    assert dynamic["CLQ"].values[0] == 1.622            # freya.out:215 (first row only)
    assert dynamic["CMQ"].values[0] == -0.6148          # freya.out:215
    at14 = row(dynamic, 14.0)                           # freya.out:224
    assert at14["CLP"] == -0.2357 and at14["CNP"] == 0.01685
    assert at14["CYP"] == 0.1927 and at14["CNR"] == -0.05176 and at14["CLR"] == 0.1698
    assert dynamic["CLQ"].first_row_only and dynamic["CMQ"].first_row_only


def test_freya_static_table_and_conditions(freya):
    page, static = freya.cases[0].tables("static")[0]
    c = page.condition                                  # freya.out:184
    assert (c.mach, c.altitude, c.velocity, c.pressure, c.temperature, c.reynolds) == (
        0.04, 150.0, 13.59, 9.9536e4, 287.175, 9.1516e5)
    assert (c.sref, c.cbar, c.blref, c.xmrc, c.zmrc) == (0.271, 0.393, 0.81, 0.175, 0.001)
    assert c.units["velocity"] == "M/SEC" and c.units["pressure"] == "N/ M**2"
    assert page.configuration == "WING-BODY CONFIGURATION" and page.deriv == "RAD"
    assert row(static, 14.0) == {                       # freya.out:197
        "CD": 0.170, "CL": 0.808, "CM": -0.0388, "CN": 0.825, "CA": -0.031, "XCP": -0.047,
        "CLA": 3.038, "CMA": -0.4489, "CYB": static["CYB"].values[9], "CNB": static["CNB"].values[9],
        "CLB": -0.2841}
    assert static["CYB"].values[0] == -7.733e-3 and static["CNB"].values[0] == -1.274e-3  # freya.out:188
    assert static["CYB"].missing[9] is Missing.BLANK
    assert static["CLA"].unit == "1/rad" and static["ALPHA"].unit == "deg" and static["CD"].unit == "-"
    assert static["CM"].values[4] == 0.0 and math.copysign(1, static["CM"].values[4]) == -1  # -0.0000, :192
    dynamic_page = freya.cases[0].tables("dynamic")[0][0]   # the footers close the dynamic page
    assert dynamic_page.values["VEHICLE WEIGHT"] == 5.57        # freya.out:229
    assert dynamic_page.values["LEVEL FLIGHT LIFT COEFFICIENT"] == 0.81952  # freya.out:230


def test_freya_symmetric_flap_and_induced_drag(freya):
    page = freya.cases[0].pages_titled("CHARACTERISTICS OF HIGH LIFT")[0]
    flap = page.table("symmetric")
    assert flap.index.values == (-12.0, -9.0, -6.0, -3.0, 0.0, 3.0, 6.0, 9.0, 12.0)
    assert row(flap, -12.0) | {"(CLA)D": "NDM"} == {    # freya.out:313
        "D(CL)": -0.156, "D(CM)": 0.0589, "D(CL MAX)": 0.165, "D(CD MIN)": 0.00309, "(CLA)D": "NDM",
        "(CH)A": -1.322e-3, "(CH)D": -1.028e-2}
    assert flap["(CLA)D"].missing[0] is Missing.NDM and flap["(CH)A"].first_row_only
    assert flap["(CH)D"].unit == "1/deg"                # DATCOM prints device derivatives per degree
    cdi = page.matrix("induced_drag")
    assert cdi.columns.values[0] == -12.0 and cdi.rows.values[0] == -0.2
    assert cdi.values[0][:3] == (4.03e-3, 2.47e-3, 1.25e-3)  # freya.out:328
    assert cdi.array().shape == (13, 9)


def test_freya_aileron_tables(freya):
    page = freya.cases[1].pages_titled("CHARACTERISTICS OF HIGH LIFT")[0]
    cn = page.matrix("yawing")
    assert cn.columns.values == (-24.0, -18.0, -12.0, -6.0, 0.0, 6.0, 12.0, 18.0, 24.0)
    assert cn.values[0][0] == -2.455e-4                 # freya.out:413
    roll = page.table("roll")
    assert (roll.index.values[0], roll["DELTAR"].values[0], roll["(CL)ROLL"].values[0]) == (
        -12.0, 12.0, -2.9715e-2)                        # freya.out:429


# ---- other corpus files ----------------------------------------------------------------

@needs_corpus
def test_own_transport_ft_na_after_stall_and_downwash():
    output = read_out(CORPUS / "own_transport_ft/own_transport_ft.out")
    page, static = output.cases[0].tables("static")[0]
    assert output.cases[0].dim == "FT" and page.condition.units["velocity"] == "FT/SEC"
    assert row(static, -4.0)["CM"] == 0.3711 and row(static, -4.0)["CLA"] == 5.512  # :410
    at19 = row(static, 19.0)                            # own_transport_ft.out:425
    assert nan(at19["CM"]) and nan(at19["XCP"]) and nan(at19["CMA"]) and at19["CL"] == 1.687
    assert static["CM"].missing[static.index.values.index(19.0)] is Missing.NA
    downwash = output.cases[0].tables("downwash")[0][1]
    assert row(downwash, -6.0) == {"Q/QINF": 1.0, "EPSLON": -0.842, "D(EPSLON)/D(ALPHA)": 0.371}  # :431
    assert downwash["EPSLON"].unit == "deg"


@needs_corpus
def test_ux6_nan_cells():
    output = read_out(CORPUS / "ux6/ux6.out")       # DIM CM
    dynamic = output.cases[0].tables("dynamic")[0][1]
    assert dynamic["CLQ"].values[0] == 5.062            # ux6.out:182
    assert nan(dynamic["CMQ"].values[0]) and dynamic["CMQ"].missing[0] is Missing.NAN
    assert dynamic["CLAD"].missing[0] is Missing.NDM and dynamic["CLP"].values[0] == -0.5487
    section = output.cases[0].tables("section")[0][1]
    assert section["UPPER ORDINATE"].missing[-2] is Missing.NAN  # ux6.out:125, the duplicated x point
    assert section["X-FRACTION CHORD"].values[-2] == 1.0


@needs_corpus
def test_ex1_overflow_and_per_degree():
    output = read_out(CORPUS / "ex1/ex1.out")
    page, static = output.cases[0].tables("static")[0]
    at0 = row(static, 0.0)                              # ex1.out:438
    assert nan(at0["XCP"]) and static["XCP"].missing[static.index.values.index(0.0)] is Missing.OVERFLOW
    assert at0["CLA"] == 3.433e-3 and at0["CYB"] == -3.433e-3 and static["CLA"].unit == "1/deg"
    assert page.deriv == "DEG"


@needs_corpus
def test_no_leading_zero_style():
    output = read_out(CORPUS / "published/pydatcom_B-737/B-737.out")
    static = output.cases[0].tables("static")[0][1]
    assert row(static, -16.0) | {"CYB": 0} == {         # B-737.out:406 (".091  -1.089  .7422 ...")
        "CD": 0.091, "CL": -1.089, "CM": 0.7422, "CN": -1.072, "CA": -0.212, "XCP": -0.693,
        "CLA": 3.303, "CMA": -2.541, "CYB": 0, "CNB": 0.1786, "CLB": -0.1296}


@needs_corpus
def test_exponent_without_e():
    output = read_out(CORPUS / "published/datcom-gui_DD2JSB_Tsr2WingBodyTailDD/Tsr2WingBodyTailDD.out")
    page, dynamic = output.cases[0].tables("dynamic")[0]
    assert page.condition.pressure == 2116.2 and page.condition.reynolds == 1.4136e6  # :634
    at40 = row(dynamic, 40.0)                           # Tsr2WingBodyTailDD.out:658
    assert (at40["CLAD"], at40["CMAD"], at40["CLP"], at40["CYP"], at40["CNP"], at40["CNR"],
            at40["CLR"]) == (-3.689e-3, 4.623e-3, 1.427e-3, 1.053, 0.1219, -5.262e-3, -7.701e-4)


@needs_corpus
def test_dim_in():
    output = read_out(CORPUS / "ark_for005/ark_for005.out")
    page, static = output.cases[0].tables("static")[0]
    assert output.cases[0].dim == "IN" and page.condition.units["pressure"] == "LB/IN**2"
    assert page.condition.sref == 43200.0 and page.condition.cbar == 135.84  # ark_for005.out:152
    assert row(static, -2.0)["CLA"] == 5.729e-2 and row(static, -2.0)["CLB"] == -8.022e-4  # :156


@needs_corpus
def test_several_mach_altitudes_and_build():
    output = read_out(CORPUS / "own_bizjet_deg_m/own_bizjet_deg_m.out")   # LOOP 3, BUILD
    case = output.cases[0]
    conditions = sorted({(p.condition.mach, p.condition.altitude) for p, _ in case.tables("static")})
    assert len(conditions) == 4
    assert len(case.configurations) == 10
    page, static = case.tables("static")[0]
    assert (page.condition.mach, page.condition.altitude) == (0.3, 1000.0)  # own_bizjet_deg_m.out:361
    assert row(static, -4.0)["XCP"] == 6.118 and row(static, -4.0)["CLA"] == 1.531e-3  # :363


@needs_corpus
def test_crlf_published_trim_table():
    output = read_out(CORPUS / "published/aircraft-datcom_sprob/sprob.out")
    trim = next(table for case in output.cases for _, table in case.tables("trim"))
    assert row(trim, -2.0)["CL"] == 0.081 and row(trim, -2.0)["DELTAT"] == 5.6  # sprob.out:3576
    assert row(trim, -2.0)["CH(A)"] == -1.722e-3 and trim["CH(A)"].first_row_only
    # names of two words are one column each (they were split into "D(CL" and "MAX)")
    assert trim.names[6:9] == ["D(CL MAX)", "D(CDI)", "D(CD MIN)"]
    assert (row(trim, -2.0)["D(CL MAX)"], row(trim, -2.0)["D(CD MIN)"]) == (0.016, 0.00024)  # sprob.out:3576


@needs_corpus
def test_all_movable_stabilizer_trim_tables():
    # ex8 prints the stabilizer untrimmed (ALPHA CD CL CM HM) and at trim incidence (ALIHT CD CL CM
    # HM) under one header, then the aircraft at trim incidence (ALPHA CD CL).  Both groups are kept
    # (the second named "... AT TRIM"); the last table was once not read at all.
    output = read_out(CORPUS / "ex8" / "ex8.out")
    stabilizer, aircraft = (table for case in output.cases for _, table in case.tables("trim"))
    first = row(stabilizer, -2.0)  # ex8.out:142
    assert (first["CD"], first["CL"], first["CM"], first["HM"]) == (0.002, -0.016, 0.0358, 3.195e-3)
    assert (first["ALIHT"], first["CD AT TRIM"], first["CL AT TRIM"]) == (1.1, 0.001, 0.001)
    assert (first["CM AT TRIM"], first["HM AT TRIM"]) == (-0.0034, -2.865e-4)
    assert stabilizer["ALIHT"].unit == "deg"
    assert aircraft.names == ["ALPHA", "CD", "CL"] and aircraft.line == 154
    assert row(aircraft, -2.0) == {"CD": 0.021, "CL": -0.124}  # ex8.out:156
    assert row(aircraft, 16.0) == {"CD": 0.237, "CL": 0.876}  # ex8.out:162


@needs_corpus
def test_spoiler_slot_deflector():
    output = read_out(CORPUS / "ex6/ex6.out")
    spoiler = output.cases[1].tables("spoiler")[0][1]
    assert spoiler.index.name == "XS/C" and spoiler.index.values[0] == 0.0357      # ex6.out:184
    assert {name: col.values[0] for name, col in spoiler.columns.items()} == {
        "HS/C": 0.0, "DD/C": 0.013, "DS/C": 0.013, "(CL)ROLL": 3.2568e-4, "CN": 8.395e-4}


@needs_corpus
def test_differential_tail_rolling_matrix_and_negative_zero():
    output = read_out(CORPUS / "SysID_wingbody_aileron/SysID_wingbody_aileron.out")
    rolling = output.cases[0].matrices("rolling")[0][1]
    assert rolling.name == "(CL)ROLL" and rolling.columns.values == (-10.0, -5.0, 0.0, 5.0, 10.0)
    assert rolling.values[0][0] == 0.0 and math.copysign(1, rolling.values[0][0]) == -1  # :237


@needs_corpus
def test_transonic_first_row_only_is_not_forward_filled():
    output = read_out(CORPUS / "own_fighter_supersonic_ft/own_fighter_supersonic_ft.out")
    transonic = [t for p, t in output.cases[0].tables("static") if p.condition.mach == 1.2][0]
    assert transonic["CD"].first_row_only and transonic["CD"].missing[1] is Missing.BLANK
    assert transonic["CL"].missing[0] is Missing.NDM


def test_si_views(freya):
    page, static = freya.cases[0].tables("static")[0]
    si = static.to_si()
    assert si["ALPHA"].unit == "rad" and si["ALPHA"].values[0] == pytest.approx(math.radians(-0.2), rel=1e-15)
    assert si["CLA"].unit == "1/rad" and si["CLA"].values == static["CLA"].values  # already per radian
    flap = freya.cases[0].pages_titled("CHARACTERISTICS OF HIGH LIFT")[0].table("symmetric").to_si()
    # (CH)D is printed per degree in every run: -1.028E-02 /deg (freya.out:313) in 1/rad
    assert flap["(CH)D"].unit == "1/rad" and flap["(CH)D"].values[0] == pytest.approx(-1.028e-2 * 180 / math.pi,
                                                                                       rel=1e-15)
    conditions = page.condition.to_si()
    assert conditions["pressure"] == 9.9536e4 and conditions["sref"] == 0.271  # DIM M: already SI


@needs_corpus
def test_si_view_of_a_foot_run():
    page, _ = read_out(CORPUS / "own_transport_ft/own_transport_ft.out").cases[0].tables("static")[0]
    si = page.condition.to_si()
    # own_transport_ft.out:405: 223.27 FT/SEC, 2.1162E+03 LB/FT**2, 518.670 DEG R, 1000 FT**2
    assert si["velocity"] == pytest.approx(223.27 * 0.3048, rel=1e-15)
    assert si["pressure"] == pytest.approx(2116.2 * 47.88025898033584, rel=1e-15)
    assert si["temperature"] == pytest.approx(518.67 * 5 / 9, rel=1e-15)
    assert si["sref"] == pytest.approx(1000.0 * 0.09290304, rel=1e-15)


@needs_corpus
def test_transverse_jet_rows():
    output = read_out(CORPUS / "ex10/ex10.out")
    page = output.cases[0].pages[0]
    jet = page.table("transverse_jet")
    assert jet.index.name == "TIME" and jet.index.unit == "SEC"
    assert jet.index.values == (1.0, 2.0, 3.0, 4.0, 5.0)                      # ex10.out TIME (SEC) row
    assert jet["CONTROL FORCE"].unit == "LB" and jet["CONTROL FORCE"].values[0] == 1000.0
    assert jet["PROPELLANT WEIGHT"].values == (0.0, 1.72, 3.44, 4.30, 4.63)
    assert "BOUNDARY LAYER: TURB TURB TURB TURB LAM" in page.notes


def test_auxiliary_and_partial_output(freya):
    """freya.out's two AUXILIARY pages of case 1 (values typed from the raw text)."""
    body_page, interference_page = freya.cases[0].pages_titled("CONFIGURATION AUXILIARY")
    v = body_page.values
    # BASIC BODY PROPERTIES row: 0.6615E-01  0.17  0.00  0.0500  0.3292E-01  0.2257E-01  0.1035E-01  NA
    assert (v["WETTED AREA"], v["XCG"], v["BASE AREA"], v["ZERO LIFT DRAG"], v["FRICTION DRAG"]) == (
        0.06615, 0.17, 0.05, 0.03292, 0.01035)
    assert nan(v["PRESSURE DRAG"])                       # NA
    assert v["XCG RELATIVE TO THEORETICAL LEADING EDGE MAC"] == 0.09
    # BASIC PLANFORM PROPERTIES, WING, TOTAL EXPOSED (+ overprinted row)
    assert v["WING TOTAL EXPOSED AREA"] == 0.2716 and v["WING TOTAL EXPOSED ASPECT RATIO"] == 1.856
    assert v["WING TOTAL EXPOSED FRICTION COEFFICIENT"] == 0.00541
    assert nan(v["WING TOTAL THEORITICAL ZERO LIFT DRAG"])  # not printed for the theoretical panel
    w = interference_page.values
    assert w["CLA-W(B)"] == 4.499e-2 and w["K-W(B)"] == 1.099
    assert w["CLP(GAMMA=CL=0)"] == -0.18983 and w["CYP/CL (CL=0)"] == 0.77855   # abutting "=-1.8983E-01"
    assert w["CLB/GAMMA"] == -9.883e-5 and nan(w["(CMO/THETA)H"])
    table = interference_page.table("auxiliary")
    assert table.names == ["ALPHA", "IV-B(W)", "IV-W(H)", "IV-B(H)", "GAMMA/2*PI*ALPHA*V*R",
                           "GAMMA/(2*PI*ALPHA*V*R)T"]
    assert table["IV-W(H)"].missing[0] is Missing.NA and table["GAMMA/2*PI*ALPHA*V*R"].missing[5] is Missing.NDM


@needs_corpus
def test_transonic_data_fairing_sections_per_surface():
    # own_fighter_supersonic_ft.out:415-466, the auxiliary page at Mach 1.2: each surface's
    # "*** ... DATA FAIRING ***" section prints the same names; they are kept apart by surface,
    # and its MACH tables are read whole (only their first row was kept, as two named values).
    output = read_out(CORPUS / "own_fighter_supersonic_ft" / "own_fighter_supersonic_ft.out")
    page = next(page for case in output.cases for page in case.pages
                if "WING DATA FAIRING CDL/CL**2" in page.values)
    assert page.values["WING DATA FAIRING CDL/CL**2"] == 0.7613e-01  # :416
    assert page.values["HORIZONTAL TAIL DATA FAIRING CDL/CL**2"] == 0.1057  # :437
    assert page.values["WING DATA FAIRING (CLB/CL)M=0.6"] == -0.5518e-02  # :419, not 0.6
    assert page.values["WING-BODY DATA FAIRING (CNA)M=1.4"] == 0.5918e-01  # :431
    assert page.values["BODY-WING-HORIZONTAL TAIL DATA FAIRING DRAG DIVERGENCE MACH NUMBER"] == 0.930  # :458
    wing, tail, drag = [table for table in page.tables if table.kind == "fairing"]
    assert wing.index.name == "MACH" and wing.index.values == (0.75, 1.0, 1.07, 1.14, 1.4)  # :423-427
    assert wing["WING DATA FAIRING CL-ALPHA"].values == (0.4727e-01, 0.5933e-01, 0.5851e-01, 0.5488e-01,
                                                          0.4200e-01)
    assert tail["HORIZONTAL TAIL DATA FAIRING CL-ALPHA"].values[0] == 0.1220e-01  # :444
    assert drag["BODY-WING-HORIZONTAL TAIL DATA FAIRING CDO"].values[0] == 0.01293 and drag.line == 459


@needs_corpus
def test_section_lift_curve_slope_per_mach():
    # own_bizjet_deg_m.out:178-179, one line per Mach number (the named values keep the first only)
    case = read_out(CORPUS / "own_bizjet_deg_m" / "own_bizjet_deg_m.out").cases[0]
    slopes = next(page for page in case.pages if page.title == "WING SECTION DEFINITION"
                  and page.table("section_slope")).table("section_slope")
    assert slopes.line == 178 and slopes.index.values == (0.3, 0.6)
    assert slopes["LIFT-CURVE-SLOPE"].values == (0.10539, 0.12337) and slopes["LIFT-CURVE-SLOPE"].unit == "1/deg"
    assert slopes["XAC"].values == (0.26209, 0.26392)


@needs_corpus
def test_planform_parts_of_a_cranked_vertical_tail():
    # ex3.out:667-678: a cranked vertical tail lists THEORITICAL INBOARD, EXPOSED INBOARD and
    # OUTBOARD before the totals; their rows were filed under the previous TOTAL label.
    case = read_out(CORPUS / "ex3" / "ex3.out").cases[0]
    values = next(page.values for page in case.pages if "VERTICAL TAIL OUTBOARD AREA" in page.values)
    assert values["VERTICAL TAIL THEORITICAL INBOARD AREA"] == 0.1223e+01  # :669
    assert values["VERTICAL TAIL EXPOSED INBOARD ASPECT RATIO"] == 0.9804  # :671
    assert values["VERTICAL TAIL OUTBOARD TAPER RATIO"] == 1.000  # :673
    assert values["VERTICAL TAIL TOTAL THEORITICAL AREA"] == 0.6113  # :675


@needs_corpus
def test_crest_critical_block_of_a_section_page():
    # OpenPost_rocket.out:146-152: past the crest-critical Mach DATCOM prints a LIFT-CURVE-SLOPE
    # again, which the per-Mach lines above had taken.
    case = read_out(CORPUS / "OpenPost_rocket" / "OpenPost_rocket.out").cases[0]
    values = next(page.values for page in case.pages if "CREST CRITICAL MACH" in page.values)
    assert values["CREST CRITICAL MACH"] == 0.73019 and values["CREST CRITICAL LOCATION"] == 0.26314
    assert values["CREST CRITICAL LIFT-CURVE-SLOPE"] == 0.10870 and values["LIFT-CURVE-SLOPE"] == 0.09580
