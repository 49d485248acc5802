"""The DATCOM+ ``.csv`` reader: the same model as the ``.out`` reader, agreement with it, errors.

Corpus files (``/work/shared/corpus/published/``, copied unchanged from arktools/pydatcom):

* ``pydatcom_old_SenecaII_csv_lfi/SenecaII.csv`` and ``SenecaII.out``: one DATCOM+ run.
* ``pydatcom_old_Citation_csv_lfi/Citation.csv``: golden values typed from the raw text
  (file and line in each comment); ``pydatcom_Citation/Citation.out`` is the ``.out`` of
  the identical card (same git blob of Citation.dcm) and agrees with it value for value.
"""

from __future__ import annotations

import math

import pytest

from datcomkit.errors import DatcomError
from datcomkit.output import Missing, read_out
from datcomkit.output.csv import (
    DEVICE_TITLE,
    DYNAMIC_TITLE,
    STATIC_TITLE,
    read_csv,
    read_lfi,
    reads_csv,
    reads_lfi,
)
from datcomkit.output.reader import OutputError
from tests.conftest import CORPUS, needs_corpus
from tests.damage import damage

SENECA = CORPUS / "published" / "pydatcom_old_SenecaII_csv_lfi"
CITATION = CORPUS / "published" / "pydatcom_old_Citation_csv_lfi"
CITATION_OUT = CORPUS / "published" / "pydatcom_Citation" / "Citation.out"


# ---- tolerance: both files are roundings of the same single-precision numbers -----------------
#
# The csv prints 4 significant digits (".2278E-01", "1.068", "-1.056"); the .out prints
# fixed decimals (CD, CL: ".023", 3 decimals; CM: ".2586", 4; Q/QINF, EPSLON,
# D(EPSLON)/D(ALPHA): 3) or E-format with 4 significant digits for derivatives
# ("9.420E-02"; SenecaII.out lines 230-273).  Each printed value is within half a unit of
# its last printed digit of the true value, so two printings of one value differ by at most
# the sum of the two half units.  That sum is the tolerance of each cell (plus 1e-12 for the
# binary representation), not a fixed epsilon: a 4th-digit difference of a derivative is a
# real disagreement, a 4th-digit difference of CD (printed with 3) is not.

OUT_DECIMALS = {"CD": 3, "CL": 3, "CM": 4, "Q/QINF": 3, "EPSLON": 3, "D(EPSLON)/D(ALPHA)": 3,
                "ALPHA": 1, "DELTA": 1, "D(CL)": 3, "D(CM)": 4}  # others: 4 significant digits


def half_unit_significant(value: float, digits: int = 4) -> float:
    if value == 0.0:
        return 0.5 * 10.0 ** (-digits)  # printed ".000" / "0.000E+00"
    return 0.5 * 10.0 ** (math.floor(math.log10(abs(value))) - digits + 1)


def out_half_unit(name: str, value: float) -> float:
    if name in OUT_DECIMALS:
        return 0.5 * 10.0 ** -OUT_DECIMALS[name]
    return half_unit_significant(value)


def agree(name: str, csv_value: float, out_value: float) -> bool:
    if math.isnan(csv_value) or math.isnan(out_value):
        return math.isnan(csv_value) and math.isnan(out_value)
    tolerance = half_unit_significant(csv_value) + out_half_unit(name, out_value) + 1e-12
    return abs(csv_value - out_value) <= tolerance


# ---- SenecaII: read_csv(SenecaII.csv) against read_out(SenecaII.out) -----------------------------

# SenecaII is a $PROPWR case: the .out page says "PROPELLER POWER EFFECTS INCLUDED IN THE
# LONGITUDINAL STABILITY RESULTS" (SenecaII.out line 221), while DATCOM+ writes CL and CM
# before the power increments are added (e.g. CL at ALPHA 0: csv .4373, line 31; .out .442,
# line 236).  CD and the lateral derivatives carry no power effect and must agree.
POWER_AFFECTED = {"CL", "CM"}
TITLES = (STATIC_TITLE, DYNAMIC_TITLE, DEVICE_TITLE)


@pytest.fixture(scope="module")
def seneca():
    return read_csv(SENECA / "SenecaII.csv"), read_out(SENECA / "SenecaII.out")


@needs_corpus
def test_seneca_same_cases_and_pages(seneca):
    csv, out = seneca
    assert len(csv.cases) == len(out.cases) == 1
    csv_titles = [page.title for page in csv.cases[0].pages]
    out_titles = [page.title for page in out.cases[0].pages if page.title in TITLES]
    # No DAMP card and no SYMFLP: the .out has no dynamic or device page, and the csv's
    # all-0.000 dynamic and elevator frames (SenecaII.csv lines 202-443) give none either.
    assert csv_titles == out_titles == [STATIC_TITLE]
    assert csv.cases[0].deriv == out.cases[0].deriv == "DEG"


@needs_corpus
def test_seneca_tables_agree_to_printed_precision(seneca):
    csv, out = seneca
    csv_page = csv.cases[0].pages_titled(STATIC_TITLE)[0]
    out_page = out.cases[0].pages_titled(STATIC_TITLE)[0]
    assert [t.kind for t in csv_page.tables] == [t.kind for t in out_page.tables] == ["static", "downwash"]
    compared = 0
    for table in csv_page.tables:
        other = out_page.table(table.kind)
        assert table.index.name == other.index.name == "ALPHA"
        assert table.index.values == other.index.values
        assert table.index.unit == other.index.unit == "deg"
        for name, column in table.columns.items():
            printed = other[name].broadcast()  # the .out prints CYB, CNB on the first row only
            assert column.unit == printed.unit, name
            assert (column.first_row_only, column.provenance) == (printed.first_row_only, printed.provenance)
            if name in POWER_AFFECTED:
                continue
            assert column.missing == printed.missing, name
            for alpha, a, b in zip(table.index.values, column.values, printed.values):
                assert agree(name, a, b), f"{table.kind} {name} at ALPHA {alpha}: csv {a}, out {b}"
                compared += 1
    assert compared == 20 * 7  # CD CYB CNB CLB, Q/QINF EPSLON D(EPSLON)/D(ALPHA) over 20 angles


@needs_corpus
def test_seneca_csv_lacks_only_what_datcom_plus_does_not_write(seneca):
    csv, out = seneca
    static = csv.cases[0].pages[0].table("static")
    printed = out.cases[0].pages_titled(STATIC_TITLE)[0].table("static")
    assert set(printed.columns) - set(static.columns) == {"CN", "CA", "XCP", "CLA", "CMA"}
    assert set(static.columns) <= set(printed.columns)


@needs_corpus
def test_seneca_power_effects_are_the_known_difference(seneca):
    csv, out = seneca
    out_page = out.cases[0].pages_titled(STATIC_TITLE)[0]
    assert any("POWER EFFECTS INCLUDED" in line for line in out_page.heading)
    static, printed = csv.cases[0].pages[0].table("static"), out_page.table("static")
    assert static.at("CL", 0.0) == 0.4373  # SenecaII.csv line 31
    assert printed.at("CL", 0.0) == 0.442  # SenecaII.out line 236
    # Beyond 12 deg the unpowered CM is NA in DATCOM; DATCOM+ writes 0.000 (SenecaII.csv lines
    # 65-68) and the .out prints the power increment alone (.0212 at 14 deg, line 248).
    assert static["CM"].missing[-4:] == (Missing.BLANK,) * 4
    assert printed["CM"].values[-4:] == (0.0212, 0.0286, 0.0468, 0.0624)
    differing = sum(not agree(name, a, b) for name in POWER_AFFECTED
                    for a, b in zip(static[name].values, printed[name].values) if not math.isnan(a))
    assert differing >= 30  # of 36 comparable cells: a systematic difference, not rounding


@needs_corpus
def test_seneca_diagnostics_name_the_placeholder_lines(seneca):
    csv, _ = seneca
    messages = [(d.line, d.message) for d in csv.diagnostics]
    assert any(line == 65 and "CM is 0.000 in 4 of 20 rows" in message for line, message in messages)
    assert any(line == 202 and "no dynamic table" in message for line, message in messages)
    assert any("DATCOM computed no induced drag table" in message for _, message in messages)
    assert all(d.file == str(SENECA / "SenecaII.csv") for d in csv.diagnostics)


# ---- Citation: golden values typed from Citation.csv ------------------------------------------


@pytest.fixture(scope="module")
def citation():
    return read_csv(CITATION / "Citation.csv")


@needs_corpus
def test_citation_pages(citation):
    case = citation.cases[0]
    assert (case.number, case.caseid, case.dim, case.deriv) == (1, None, "FT", "DEG")
    assert [(p.title, p.configuration, p.line) for p in case.pages] == [
        (STATIC_TITLE, None, 4),                        # "Alpha, Cd", Citation.csv line 4
        (DYNAMIC_TITLE, None, 202),                     # "Alpha, CLq", line 202
        (DEVICE_TITLE, "Plain flaps", 403),             # line 403
        (DEVICE_TITLE, "Single slotted flaps", 451),    # line 451
        (DEVICE_TITLE, "Plain flap aileron", 502),      # "CN_Ail for Plain flap aileron", line 502
        (DEVICE_TITLE, "Elevator terms", 541),          # "Cd_Elev", line 541
    ]
    assert all(page.condition is None for page in case.pages)


@needs_corpus
def test_citation_static_and_downwash(citation):
    page = citation.cases[0].pages[0]
    static, downwash = page.table("static"), page.table("downwash")
    assert (static.line, downwash.line) == (4, 136)
    assert list(static.columns) == ["CD", "CL", "CM", "CYB", "CNB", "CLB"]
    assert static.index.values[0] == -16.0 and static.index.values[-1] == 24.0  # lines 5, 24
    assert static["CD"].values[0] == 0.09697      # line 5:   -16.00    ,    .9697E-01
    assert static["CL"].values[-1] == 1.062       # line 46:   24.00    ,    1.062
    assert static["CM"].values[11] == -0.1281     # line 60:   12.00    ,   -.1281
    # lines 61-68: "14.00 , .000" ... "24.00 , .000": DATCOM's NA written as 0 -> missing
    assert static["CM"].missing[12:] == (Missing.BLANK,) * 8
    assert all(math.isnan(v) for v in static["CM"].values[12:])
    cyb = static["CYB"]                           # lines 71-90: -.1233E-01 on every row
    assert cyb.values == (-0.01233,) * 20 and cyb.first_row_only and cyb.provenance == "first row"
    assert cyb.unit == "1/deg"
    assert static["CNB"].values[0] == 0.0009162   # line 93:  -16.00    ,    .9162E-03
    assert static["CLB"].values[-1] == -0.001361  # line 134:  24.00    ,   -.1361E-02
    assert not static["CLB"].first_row_only
    assert downwash["Q/QINF"].values[-1] == 0.9191            # line 156:  24.00 ,  .9191
    assert downwash["EPSLON"].values[0] == -5.186             # line 159: -16.00 , -5.186
    assert downwash["EPSLON"].unit == "deg"
    assert downwash["D(EPSLON)/D(ALPHA)"].values[-1] == 0.05553  # line 200:  24.00 , .5553E-01


@needs_corpus
def test_citation_dynamic(citation):
    dynamic = citation.cases[0].pages[1].table("dynamic")
    assert dynamic.line == 202
    assert list(dynamic.columns) == ["CLQ", "CMQ", "CLAD", "CMAD", "CLP", "CYP", "CNP", "CNR", "CLR"]
    assert dynamic["CLQ"].values == (0.1275,) * 20 and dynamic["CLQ"].first_row_only  # lines 203-222
    assert dynamic["CMQ"].values[0] == -0.2629    # line 225:  -16.00    ,   -.2629
    assert dynamic["CLAD"].values[0] == 0.03114   # line 247:  -16.00    ,    .3114E-01
    assert dynamic["CYP"].values[13] == 0.01317   # line 326:   16.00    ,    .1317E-01
    assert dynamic["CLR"].values[-1] == 0.001853  # line 398:   24.00    ,    .1853E-02
    assert all(column.unit == "1/deg" for column in dynamic.columns.values())


@needs_corpus
def test_citation_flaps(citation):
    plain, slotted = citation.cases[0].pages[2:4]
    table, matrix = plain.table("symmetric"), plain.matrix("induced_drag")
    assert (table.line, matrix.line) == (404, 428)
    assert table.index.name == "DELTA" and table.index.unit == "deg"
    assert table.index.values == (-20.0, -15.0, -10.0, -5.0, 0.0, 5.0, 10.0, 13.0, 16.0)  # 405-413
    assert table["D(CL)"].values[0] == -0.1583    # line 405:  -20.00    ,   -.1583
    assert table["D(CM)"].values[-1] == -0.4445   # line 425:   16.00    ,   -.4445
    assert table["D(CL)"].values[4] == 0.0 and table["D(CL)"].missing[4] is None  # line 409: kept
    assert (matrix.name, matrix.rows.name, matrix.columns.name) == ("D(CDI)", "ALPHA", "DELTA")
    assert matrix.columns.values == table.index.values                            # line 429
    assert matrix.values[0][0] == 0.02388         # line 430:  -16.00 , .2388E-01, ...
    assert matrix.values[-1][-1] == 0.03284       # line 449:  ..., .3284E-01
    assert matrix.array().shape == (20, 9)
    assert slotted.table("symmetric")["D(CL)"].values[-1] == 0.5045  # line 461:  40.00 , .5045
    assert slotted.matrix("induced_drag").values[-1][-1] == 0.1090   # line 497:  ..., .1090


@needs_corpus
def test_citation_aileron(citation):
    page = citation.cases[0].pages[4]
    yawing, roll = page.matrix("yawing"), page.table("roll")
    assert (yawing.line, roll.line) == (503, 527)
    assert (yawing.name, yawing.columns.name) == ("CN", "DELTAL-DELTAR")
    assert yawing.columns.values == (-64.0, -40.0, -20.0, -10.0, 0.0, 10.0, 20.0, 40.0, 64.0)  # line 504
    assert yawing.values[0][0] == -0.006748       # line 505:  -16.00 , -.6748E-02
    assert yawing.values[-1][-1] == -0.003809     # line 524:  ..., -.3809E-02
    assert roll.index.name == "DELTAL-DELTAR"
    assert roll["(CL)ROLL"].values[0] == -0.06873  # line 528:  -64.00 , -.6873E-01
    assert roll["(CL)ROLL"].unit == "-"


@needs_corpus
def test_citation_elevator(citation):
    page = citation.cases[0].pages[5]
    table, matrix = page.table("symmetric"), page.matrix("induced_drag")
    assert (table.line, matrix.line) == (565, 542)
    assert list(table.columns) == ["D(CL)", "D(CM)", "(CLA)D", "(CH)A", "(CH)D"]
    assert table["D(CL)"].values[4] == 0.0001059   # line 570:    .000 ,  .1059E-03
    assert table["D(CM)"].values[4] == -0.0003011  # line 581:    .000 , -.3011E-03
    # lines 588-596: CLa_Elev is .000 on every row (DATCOM printed NDM) -> missing throughout
    assert table["(CLA)D"].missing == (Missing.BLANK,) * 9
    ch_alpha = table["(CH)A"]                      # lines 599-607: .1509E-02 on every row
    assert ch_alpha.values == (0.001509,) * 9 and ch_alpha.first_row_only
    assert table["(CH)D"].values[0] == 0.01034     # line 610:  -20.00 , .1034E-01
    assert table["(CH)D"].values[-1] == 0.01040    # line 618:   16.00 , .1040E-01
    assert {name: table[name].unit for name in table.columns} == {
        "D(CL)": "-", "D(CM)": "-", "(CLA)D": "1/deg", "(CH)A": "1/deg", "(CH)D": "1/deg"}
    assert matrix.values[0][4] == -0.00001089      # line 544: 5th value -.1089E-04


@needs_corpus
def test_deriv_rad_is_the_callers_declaration():
    case = read_csv(CITATION / "Citation.csv", deriv="RAD").cases[0]
    assert case.deriv == "RAD"
    assert case.pages[0].table("static")["CYB"].unit == "1/rad"
    assert case.pages[1].table("dynamic")["CLQ"].unit == "1/rad"
    assert case.pages[5].table("symmetric")["(CH)D"].unit == "1/deg"  # DATCOM prints these per degree


@needs_corpus
def test_citation_agrees_with_the_out_of_the_same_card(citation):
    """Citation.out of the identical Citation.dcm: TOTAL, FLAPS and AILERONS cases."""
    out = read_out(CITATION_OUT)
    flaps, ailerons, total = out.cases
    pages = citation.cases[0].pages

    def check(table, printed, names):
        assert table.index.values == printed.index.values
        for name in names:
            column, other = table[name], printed[name].broadcast()
            for a, b in zip(column.values, other.values):
                assert agree(name, a, b), (name, a, b)

    total_static = total.pages_titled(STATIC_TITLE)[0]
    check(pages[0].table("static"), total_static.table("static"), ["CD", "CYB", "CNB", "CLB"])
    check(pages[0].table("downwash"), total_static.table("downwash"), ["Q/QINF", "EPSLON", "D(EPSLON)/D(ALPHA)"])
    check(pages[1].table("dynamic"), total.pages_titled(DYNAMIC_TITLE)[0].table("dynamic"),
          ["CLQ", "CMQ", "CLAD", "CMAD", "CLP", "CYP", "CNP", "CNR", "CLR"])
    elevator = total.pages_titled(DEVICE_TITLE)[0]
    check(pages[5].table("symmetric"), elevator.table("symmetric"), ["D(CL)", "D(CM)", "(CH)A", "(CH)D"])
    assert elevator.table("symmetric")["(CLA)D"].missing == (Missing.NDM,) * 9  # the csv's 0.000
    check(pages[3].table("symmetric"), flaps.pages_titled(DEVICE_TITLE)[0].table("symmetric"),
          ["D(CL)", "D(CM)"])
    # D(CDI) and CN are printed with 3 and 4 significant digits in the .out
    for mine, theirs, digits in ((pages[5].matrix("induced_drag"), elevator.matrix("induced_drag"), 3),
                                 (pages[4].matrix("yawing"),
                                  ailerons.pages_titled(DEVICE_TITLE)[0].matrix("yawing"), 4)):
        assert mine.columns.values == theirs.columns.values and mine.rows.values == theirs.rows.values
        for row_a, row_b in zip(mine.values, theirs.values):
            for a, b in zip(row_a, row_b):
                assert abs(a - b) <= half_unit_significant(a) + half_unit_significant(b, digits) + 1e-12
    roll = ailerons.pages_titled(DEVICE_TITLE)[0].table("roll")
    differences = tuple(left - right for left, right in zip(roll.index.values, roll["DELTAR"].values))
    assert differences == pages[4].table("roll").index.values
    for a, b in zip(pages[4].table("roll")["(CL)ROLL"].values, roll["(CL)ROLL"].values):
        assert agree("(CL)ROLL", a, b)


# ---- errors ---------------------------------------------------------------------------------

SMALL = """\
*****************************
Basic coeficients
*****************************
Alpha, Cd
  -2.000    ,    .1805E-01
    .000    ,    .2404E-01

Alpha, CL
  -2.000    ,    .2387
    .000    ,    .4373

*****************************
Elevator terms
*****************************
Cd_Elev
Alpha, DeltaElev
            ,   -5.000    ,    5.000
  -2.000    ,    .1993E-02,   -.2958E-03
    .000    ,    .1447E-02,    .2504E-03

DeltaElev, CL_Elev
  -5.000    ,   -.5294E-01
   5.000    ,    .5294E-01

"""


def csv_error(text: str) -> OutputError:
    with pytest.raises(OutputError) as caught:
        reads_csv(text, source="x.csv")
    return caught.value


def test_small_csv_reads():
    output = reads_csv(SMALL, source="x.csv")
    static, elevator = output.cases[0].pages
    assert static.table("static")["CL"].values == (0.2387, 0.4373)
    assert elevator.matrix("induced_drag").values == ((0.001993, -0.0002958), (0.001447, 0.0002504))
    assert elevator.table("symmetric")["D(CL)"].values == (-0.05294, 0.05294)
    assert reads_csv(SMALL.replace("\n", "\r\n")) .cases == reads_csv(SMALL).cases


@pytest.mark.parametrize(("text", "line", "column", "message"), [
    ("", 1, 1, "expected a DATCOM+ csv section banner ('*****...'), found an empty file"),
    ("\n  \n\n", 1, 1, "found only blank lines"),
    ("hello world\nthis is no csv\n", 1, 1, ("expected a DATCOM+ csv section banner ('*****...'), "
                                            "found 'hello world'")),
    ("\x00\x01\x02\xff\xfe garbage", 1, 1, "expected a DATCOM+ csv section banner"),
    (" THIS SOFTWARE AND ANY ACCOMPANYING DOCUMENTATION\n IS RELEASED\n", 1, 1,
     "found 'THIS SOFTWARE AND ANY ACCOMPANYING DOCUM'"),
    ("*****\n*****\n", 2, 1, "expected a section title after the banner line, found '*****'"),
    ("*****\nBasic coeficients\nAlpha, Cd\n", 3, 1, ("expected the banner line ('*****...') closing the "
                                                    "section 'Basic coeficients', found 'Alpha, Cd'")),
    ("*****\nBasic coeficients\n*****\n", 4, 1, ("expected a table header ('X, Y') in a DATCOM+ csv, found the "
                                                "end of the file")),
    ("*****\nBasic\n*****\n  -2.0 , .5\n", 4, 1, "expected a table header ('X, Y') or a label before the rows"),
    ("*****\nBasic\n*****\nPlain flaps\n", 5, 1, ("expected a table header ('X, Y') after the label "
                                                "'Plain flaps', found the end of the file")),
    # a csv cut inside a table: the last row is not followed by the blank line DATCOM+ writes
    (SMALL[:SMALL.index("    .000    ,    .2404E-01") + 27], 7, 1,
     "expected a blank line ending the table Alpha, Cd (line 4), found the end of the file: the csv is cut"),
    # cut inside a row
    (SMALL[:SMALL.index("    .2404E-01")], 6, 14, "expected a number, found an empty field"),
    (SMALL.replace("    .2404E-01", "    .24x4E-01"), 6, 18, "expected a number, found '.24x4E-01'"),
    (SMALL.replace("    .2404E-01", "    .2404E-01, 3.0"), 6, 28, ("expected 2 fields ('x , y') in a row of "
                                                                "Alpha, Cd, found 3")),
    (SMALL.replace("    .000    ,    .1447E-02,    .2504E-03", "    .000    ,    .1447E-02"), 19, 27,
     "expected 3 fields (ALPHA and 2 deflections) in a row of Alpha, DeltaElev, found 2"),
    (SMALL.replace("            ,   -5.000", "  1.0       ,   -5.000"), 17, 1,
     "expected the row of deflections ('  , d1, d2, ...') under Alpha, DeltaElev"),
    # a table with fewer rows than the others of its page: cut or mixed
    (SMALL.replace("  -2.000    ,    .2387\n", ""), 9, 1,
     "expected 2 rows of ALPHA as in the table at line 4, found 1 in CL (line 8)"),
    (SMALL.replace("  -2.000    ,    .2387", "  -3.000    ,    .2387"), 9, 1,
     "expected ALPHA = -2 as in the table at line 4, found -3"),
    (SMALL.replace("Alpha, CL", "Alpha, Cd"), 8, 1, "expected one table of CD, found a second one"),
    (SMALL.replace("Alpha, CL\n", "Alpha, CL\n*****\n"), 9, 1, ("expected a row of the table Alpha, CL "
                                                               "(line 8) or a blank line, found '*****'")),
])
def test_error_message_and_position(text, line, column, message):
    error = csv_error(text)
    assert message in error.message, error.message
    assert (error.line, error.column) == (line, column), str(error)
    assert str(error).startswith(f"x.csv:{line}:{column}: expected ")
    assert isinstance(error, DatcomError) and isinstance(error, ValueError)


def test_read_csv_names_the_file(tmp_path):
    path = tmp_path / "broken.csv"
    path.write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR")
    with pytest.raises(OutputError) as caught:
        read_csv(path)
    assert caught.value.file == str(path) and caught.value.line == 1
    empty = tmp_path / "empty.csv"
    empty.write_text("")
    with pytest.raises(OutputError, match="empty file"):
        read_csv(empty)


@needs_corpus
@pytest.mark.parametrize("keep", [30, 210, 398, 401, 430])
def test_truncated_seneca_csv_raises(keep):
    """SenecaII.csv cut after line ``keep``: inside the Cd, CLq and Clr tables, inside the
    Flap terms banner, inside the Cd_Elev table."""
    lines = (SENECA / "SenecaII.csv").read_text(encoding="latin-1").split("\n")
    with pytest.raises(OutputError, match=r"^cut\.csv:\d+:1: expected .*, found the end of the file") as caught:
        reads_csv("\n".join(lines[:keep]) + "\n", source="cut.csv")
    assert caught.value.line == keep + 1


@needs_corpus
def test_truncated_inside_a_column_is_caught_by_the_row_count():
    """SenecaII.csv with the last 5 rows of Clr removed (lines 394-398), its blank line kept."""
    lines = (SENECA / "SenecaII.csv").read_text(encoding="latin-1").split("\n")
    assert lines[377] == "Alpha, Clr"  # line 378
    text = "\n".join(lines[:393] + lines[398:])
    error = csv_error(text)
    assert "expected 20 rows of ALPHA as in the table at line 202, found 15 in CLR (line 378)" in error.message


@needs_corpus
def test_a_csv_cut_at_a_section_boundary_is_a_warning():
    lines = (SENECA / "SenecaII.csv").read_text(encoding="latin-1").split("\n")
    output = reads_csv("\n".join(lines[:399]) + "\n", source="cut.csv")  # lines 1-399: Basic coeficients
    assert any(d.severity.value == "warning" and "the file may be cut" in d.message for d in output.diagnostics)


# ---- the .lfi of the same runs -------------------------------------------------------------------

# The lfi prints its 1-D tables with 4 significant digits like the csv, its 2-D tables with 5
# ("2.3877E-02"), and ALPHA with 2 decimals ("-8.00").
LFI_POWER_AFFECTED = POWER_AFFECTED | {"CN", "CA"}  # CN, CA are resolved from the unpowered CL


@needs_corpus
def test_seneca_lfi_agrees_with_the_out():
    lfi, out = read_lfi(SENECA / "SenecaII.lfi"), read_out(SENECA / "SenecaII.out")
    assert lfi.cases[0].caseid == out.cases[0].caseid == "TOTAL AIRCRAFT"  # SenecaII.lfi line 3
    assert [page.title for page in lfi.cases[0].pages] == [STATIC_TITLE]
    page, printed_page = lfi.cases[0].pages[0], out.cases[0].pages_titled(STATIC_TITLE)[0]
    compared = 0
    for table in page.tables:
        other = printed_page.table(table.kind)
        assert table.index.values == other.index.values
        assert set(table.columns) == set(other.columns) - {"XCP"}  # the lfi has all but XCP
        for name, column in table.columns.items():
            printed = other[name].broadcast()
            assert (column.unit, column.first_row_only) == (printed.unit, printed.first_row_only), name
            if name in LFI_POWER_AFFECTED:
                continue
            # CMA: NA in the .out from 14 deg (SenecaII.out lines 248-251), clamped in the lfi
            # (SenecaII.lfi lines 304-308) and read back as missing; the reason is not in the lfi.
            assert [m is None for m in column.missing] == [m is None for m in printed.missing], name
            for alpha, a, b in zip(table.index.values, column.values, printed.values):
                assert agree(name, a, b), f"{name} at ALPHA {alpha}: lfi {a}, out {b}"
                compared += 1
    assert compared == 20 * 9  # CD CLA CMA CYB CNB CLB, Q/QINF EPSLON D(EPSLON)/D(ALPHA); missing = missing


@pytest.mark.parametrize("name", ["SenecaII", "Citation"])
@needs_corpus
def test_lfi_and_csv_of_one_run_agree(name):
    folder = SENECA if name == "SenecaII" else CITATION
    lfi, csv = read_lfi(folder / f"{name}.lfi").cases[0], read_csv(folder / f"{name}.csv").cases[0]
    pages = {(page.title, page.configuration): page for page in lfi.pages}
    assert set(pages) == {(page.title, page.configuration) for page in csv.pages}
    for page in csv.pages:
        other = pages[(page.title, page.configuration)]
        for table in page.tables:
            twin = other.table(table.kind)
            assert twin.index.values == table.index.values
            for column_name, column in table.columns.items():
                if column_name in ("(CLA)D", "(CH)A"):  # the lfi prints them over ALPHA: skipped
                    assert column_name not in twin.columns
                    continue
                assert twin[column_name] == column, column_name
        for matrix in page.matrices:
            twin = other.matrix(matrix.kind)
            assert (twin.rows, twin.columns) == (matrix.rows, matrix.columns)
            for row_a, row_b in zip(matrix.values, twin.values):
                for a, b in zip(row_a, row_b):
                    assert abs(a - b) <= half_unit_significant(a) + half_unit_significant(b, 5) + 1e-12


@needs_corpus
def test_citation_lfi_golden_values():
    output = read_lfi(CITATION / "Citation.lfi")
    case = output.cases[0]
    assert case.caseid == "TOTAL: TOTAL: Citation II Model 550 Aircraft"  # Citation.lfi line 3
    static = case.pages_titled(STATIC_TITLE)[0].table("static")
    assert static.line == 920                       # line 920: Cd_Basic_Table
    assert static["CN"].values[0] == -1.263         # line 998:  -16.00 <tab> -1.263
    assert static["CMA"].values[11] == -0.02512     # line 1084:  12.00 <tab> -.2512E-01
    assert static["CMA"].missing[12:] == (Missing.BLANK,) * 8  # lines 1085-1092: the same, clamped
    plain = next(p for p in case.pages if p.configuration == "Plain flaps")
    assert plain.matrix("induced_drag").values[0][0] == 0.023877  # line 178: -16.00 <tab> 2.3877E-02
    aileron = next(p for p in case.pages if p.configuration == "Plain flap aileron")
    assert aileron.matrix("yawing").values[-1][-1] == -0.0038093  # lines 831-833: 24.00 ... -3.8093E-03
    elevator = next(p for p in case.pages if p.configuration == "Elevator terms")
    assert elevator.table("symmetric")["(CH)D"].values[0] == 0.01034  # line 1627: -20.00 <tab> .1034E-01
    warnings = [d for d in output.diagnostics if d.severity.value == "warning"]
    assert [d.line for d in warnings] == [1574, 1599]  # CLa_Elevator_Table, Cha_Elevator_Table


@pytest.mark.parametrize(("text", "line", "message"), [
    ("", 1, "expected a DATCOM+ lfi header ('*' comment lines), found an empty file"),
    ("hello\nworld\n", 1, "expected a DATCOM+ lfi header ('*' comment lines), found 'hello'"),
    ("*\n*  header only\n*\n\n", 5, "expected a table name ('..._Table') in a DATCOM+ lfi file, found the end"),
    ("*\nCd_Basic_Table\n   Alpha_At_Wing_deg\n\n   -8.00\t   .2278E-01\n", 6,
     "expected a blank line ending Cd_Basic_Table (line 2), found the end of the file: the lfi is cut"),
    ("*\nCd_Basic_Table\n   Alpha_At_Wing_deg\n\n   -8.00\t   .22x8E-01\n\n", 5,
     "expected a number, found '.22x8E-01'"),
    ("*\nCd_Basic_Table\n\n", 3, "expected one or two axis names under Cd_Basic_Table (line 2), found a blank line"),
    ("*\nAlpha, Cd\n", 2, "expected a table name ('..._Table') or a '*' comment, found 'Alpha, Cd'"),
    (("*\nCd_Elevator_Table\n   Alpha_At_Wing_deg\n   Elevator_Angle_deg\n\n\t -5.00\t 5.00\n\n"
     "   -8.00\t  1.0E-02\n\n"), 8, ("expected 3 numbers in a row of Cd_Elevator_Table (Alpha_At_Wing_deg and 2 "
                                  "values), found 2")),
])
def test_lfi_errors(text, line, message):
    with pytest.raises(OutputError) as caught:
        reads_lfi(text, source="x.lfi")
    assert message in caught.value.message, caught.value.message
    assert caught.value.line == line, str(caught.value)
    assert str(caught.value).startswith(f"x.lfi:{line}:")


@needs_corpus
def test_csv_is_not_an_lfi_and_lfi_is_not_a_csv():
    with pytest.raises(OutputError, match="expected a table name"):
        read_lfi(CITATION / "Citation.csv")
    with pytest.raises(OutputError, match="expected a DATCOM\\+ csv section banner"):
        read_csv(CITATION / "Citation.lfi")


@needs_corpus
@pytest.mark.parametrize("keep", [150, 176, 180, 1000])
def test_truncated_citation_lfi_raises(keep):
    lines = (CITATION / "Citation.lfi").read_text(encoding="latin-1").split("\n")
    with pytest.raises(OutputError, match="found the end of the file: the lfi is cut") as caught:
        reads_lfi("\n".join(lines[:keep]) + "\n", source="cut.lfi")
    assert caught.value.line == keep + 1


def _damaged_lines(path_name: str):
    """A strategy of DATCOM+ files from the corpus with lines deleted, repeated, garbled, swapped or cut."""
    from hypothesis import strategies as st

    lines = (CORPUS / "published" / "pydatcom_old_SenecaII_csv_lfi" / path_name).read_text(
        encoding="latin-1").split("\n") if CORPUS.is_dir() else [""]

    @st.composite
    def damaged(draw) -> str:
        return damage(draw, lines, edits=4, garble_size=80, characters=[",", ";", "NaN", "x", "", "-", "E"])

    return damaged()


def _reads_or_raises(reader, text: str) -> None:
    import time

    start = time.perf_counter()
    try:
        output = reader(text, source="damaged")
    except DatcomError as error:
        assert str(error).startswith("damaged")
    else:
        assert output.cases
    assert time.perf_counter() - start < 5  # generous: these files read in a few ms


@needs_corpus
@pytest.mark.parametrize("name, reader", [("SenecaII.csv", reads_csv), ("SenecaII.lfi", reads_lfi)])
def test_damaged_datcom_plus_files_read_or_raise_a_datcom_error(name, reader):
    from hypothesis import HealthCheck, given, settings

    @settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(_damaged_lines(name))
    def check(text):
        _reads_or_raises(reader, text)

    check()
