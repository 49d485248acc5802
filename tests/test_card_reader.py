"""Reading DATCOM card syntax: one feature per test, on small hand-written cards."""

from __future__ import annotations

import pytest

from datcomkit import AngleUnit, CardError, LengthUnit, Severity, read_card, reads_card
from datcomkit.card.namelists import EXPR, FLTCON
from tests.conftest import SAMPLES, assert_groups_as_validated

MINIMAL = " $FLTCON NMACH=1.0, MACH(1)=0.2$\n"


def first(text: str):
    return reads_card(text).cases[0]


def test_scalars_and_arrays_with_start_index():
    case = first(" $FLTCON NMACH=2.0, MACH(1)=0.2,0.6, NALPHA=3., ALSCHD(1)=-2.0,0.0,2.0$\n")
    fltcon = case.namelists[0]
    assert isinstance(fltcon, FLTCON)
    assert fltcon.NMACH == 2 and isinstance(fltcon.NMACH, int)
    assert fltcon.MACH == (0.2, 0.6)
    assert fltcon.ALSCHD == (-2.0, 0.0, 2.0)
    assert fltcon.ALT is None  # not given: None, never 0


def test_subscript_starts_later_and_leaves_holes():
    fltcon = first(" $FLTCON NMACH=4.0, MACH(3)=0.8,0.9, MACH(1)=0.2$\n").namelists[0]
    assert fltcon.MACH == (0.2, None, 0.8, 0.9)


def test_array_without_subscript_fills_from_element_one():
    fltcon = first(" $FLTCON NALPHA=2.0, ALSCHD=1.0,2.0, NMACH=1.0, MACH=0.3$\n").namelists[0]
    assert fltcon.ALSCHD == (1.0, 2.0) and fltcon.MACH == (0.3,)


def test_group_continued_over_lines_with_and_without_trailing_commas():
    text = (" $FLTCON NMACH=1.0,\n"
            "   MACH(1)=0.2\n"          # the end of a line ends a value, as in DATCOM
            "   NALPHA=4.0, ALSCHD(1)=1.0,2.0,\n"
            "        3.0,\n"
            "        4.0,$\n")
    fltcon = first(text).namelists[0]
    assert fltcon.MACH == (0.2,) and fltcon.ALSCHD == (1.0, 2.0, 3.0, 4.0)


def test_fortran_number_forms():
    body = first(" $BODY NX=5., X(1)=1.,.5,-.2,1.E-3,17.86E6$\n").namelists[0]
    assert body.NX == 5
    assert body.X == (1.0, 0.5, -0.2, 1e-3, 17.86e6)


def test_d_exponent_is_read_and_reported():
    card = reads_card(" $OPTINS SREF=1.0D2$\n")
    assert card.cases[0].namelists[0].SREF == 100.0
    (d,) = [d for d in card.diagnostics if "D exponent" in d.message]
    assert d.severity is Severity.ERROR and (d.line, d.column) == (1, 15)


def test_integer_without_decimal_point_is_read_and_noted():
    card = reads_card(" $FLTCON NMACH=1.0, MACH(1)=0.2, WT=20770$\n")
    assert card.cases[0].namelists[0].WT == 20770.0
    assert any(d.severity is Severity.NOTE and "WT=20770" in d.message for d in card.diagnostics)


def test_repeat_count():
    vtschr = first(" $VTSCHR CLALPA(1)=2*0.141, TOVC=.09$\n").namelists[0]
    assert vtschr.CLALPA == (0.141, 0.141)


def test_logicals_long_and_short():
    synths = first(" $SYNTHS VERTUP=.FALSE.$\n $FLTCON HYPERS=.T.$\n")
    assert synths.namelists[0].VERTUP is False
    assert synths.namelists[1].HYPERS is True


def test_whole_number_variables_are_rounded_like_datcom_with_a_warning():
    card = reads_card(" $BODY NX=2.0, X(1)=0.,1., BTAIL=11.40$\n")
    assert card.cases[0].namelists[0].BTAIL == 11
    assert any("BTAIL=11.40 is not a whole number" in d.message and d.severity is Severity.WARNING
               for d in card.diagnostics)


def test_synonym_is_stored_under_the_canonical_name():
    fltcon = first(" $FLTCON NALPHA=2.0, ALPHA(1)=1.0,2.0$\n").namelists[0]
    assert fltcon.ALSCHD == (1.0, 2.0) and fltcon.ALPHA is None


def test_later_assignment_in_a_group_overrides_element_by_element():
    fltcon = first(" $FLTCON ALSCHD(1)=1.0,2.0,3.0, ALSCHD(2)=9.0$\n").namelists[0]
    assert fltcon.ALSCHD == (1.0, 9.0, 3.0)


def test_end_terminator_and_several_groups_on_one_line():
    card = reads_card(" $OPTINS SREF=1.0$END\n $OPTINS CBARR=2.0$ $SYNTHS XCG=1.0$\n")
    names = [group.name for group in card.cases[0].namelists]
    assert names == ["OPTINS", "OPTINS", "SYNTHS"]
    (d,) = [d for d in card.diagnostics if "first namelist of a card" in d.message]
    assert (d.line, d.column) == (2, 21)


def test_empty_group():
    assert first(" $BODY $\n").namelists[0].given() == {}


def test_expr_groups_keep_their_mach_index():
    group = first(" $EXPR02 CLWB(1)=.09,.204$\n").namelists[0]
    assert isinstance(group, EXPR) and group.name == "EXPR02" and group.mach_index == 2
    assert group.CLWB == (0.09, 0.204)


@pytest.mark.parametrize(("text", "field", "value"), [
    ("DIM FT", "dim", LengthUnit.FT), ("DIM IN", "dim", LengthUnit.IN),
    ("DIM M", "dim", LengthUnit.M), ("DIM CM", "dim", LengthUnit.CM),
    ("DERIV DEG", "deriv", AngleUnit.DEG), ("DERIV RAD", "deriv", AngleUnit.RAD),
    ("DAMP", "damp", True), ("PART", "part", True), ("BUILD", "build", True),
    ("TRIM", "trim", True), ("PLOT", "plot", True), ("NAMELIST", "namelist", True),
    ("PRINT EXTRAP", "print_extrap", True), ("SAVE", "save", True),
    ("CASEID WING-BODY, EXAMPLE PROBLEM 4", "caseid", "WING-BODY, EXAMPLE PROBLEM 4"),
    ("CASEID", "caseid", ""),
])
def test_control_cards(text, field, value):
    case = first(text + "\n" + MINIMAL)
    assert getattr(case, field) == value


def test_dump_cards():
    card = reads_card("DUMP CASE\nDUMP A, DYN FCM\nDUMP NOSUCH\n" + MINIMAL)
    assert card.cases[0].dump == ("CASE", "A", "DYN", "FCM")
    assert any("NOSUCH" in d.message for d in card.diagnostics)


def test_text_after_a_control_card_is_ignored_with_a_warning():
    card = reads_card("DERIV RAD LATDER\n" + MINIMAL)
    assert card.cases[0].deriv is AngleUnit.RAD
    (d,) = [d for d in card.diagnostics if "LATDER" in d.message]
    assert (d.line, d.column, d.severity) == (1, 11, Severity.WARNING)


def test_dim_code_out_of_column_is_a_datcom_error():
    card = reads_card("DIM  M\n" + MINIMAL)
    assert card.cases[0].dim is LengthUnit.M
    (d,) = [d for d in card.errors if "column 5" in d.message]
    assert (d.line, d.column) == (1, 6)


@pytest.mark.parametrize(("text", "surface", "family", "designation"), [
    ("NACA-W-4-0009", "W", "4", "0009"),
    ("NACA W 5 23014", "W", "5", "23014"),
    ("NACA-H-4-0012-25", "H", "4", "0012-25"),
    ("NACA-V-6-631-012", "V", "6", "631-012"),
    ("NACA-W-6-65A004", "W", "6", "65A004"),
    ("NACA-W-6-64A204 A=0.8", "W", "6", "64A204 A=0.8"),
    ("NACA-F-1-16-212", "F", "1", "16-212"),
    ("NACA-H-S-1-50.0-2.5", "H", "S", "1-50.0-2.5"),
    ("NACA-W-S-3-30.0-2.5-20.0", "W", "S", "3-30.0-2.5-20.0"),
    ("NACA H 4 0010\t! Citation is 0010 at root", "H", "4", "0010"),
])
def test_naca_cards(text, surface, family, designation):
    (airfoil,) = first(text + "\n" + MINIMAL).airfoils
    assert (airfoil.surface, airfoil.family, airfoil.designation) == (surface, family, designation)


def test_datcom_plus_comments_tabs_blank_lines_and_crlf():
    text = ("* a DATCOM+ comment line\r\n"
            "# another one\r\n"
            "\r\n"
            "DIM M   ! the unit system\r\n"
            " $FLTCON NMACH=1.0,\t! one Mach number\r\n"
            "*         WT=4500.0,  a comment inside a group\r\n"
            "\r\n"
            "\tMACH(1)=0.2$\r\n")
    card = reads_card(text)
    case = card.cases[0]
    assert case.dim is LengthUnit.M and case.namelists[0].MACH == (0.2,)
    notes = [d for d in card.diagnostics if d.severity is Severity.NOTE]
    assert any("3 comment line(s)" in d.message and d.line == 1 for d in notes)
    assert any("2 '!' comment(s)" in d.message and (d.line, d.column) == (4, 9) for d in notes)
    assert any("tab character" in d.message and (d.line, d.column) == (5, 20) for d in notes)


def test_cases_split_at_next_case():
    card = reads_card("CASEID ONE\n" + MINIMAL + "NEXT CASE\nCASEID TWO\n" + MINIMAL + "NEXT CASE\n\n")
    assert [case.caseid for case in card.cases] == ["ONE", "TWO"]


def test_last_case_needs_no_next_case():
    card = reads_card(MINIMAL + "NEXT CASE\nCASEID LAST\n" + MINIMAL)
    assert len(card.cases) == 2 and card.cases[1].caseid == "LAST"


def test_an_empty_card_has_no_cases():
    assert reads_card("").cases == () and reads_card("* only a comment\n\n").cases == ()
    warning = reads_card("\n\n", source="empty.dcm").diagnostics[-1]
    assert warning.severity is Severity.WARNING and str(warning).startswith("empty.dcm:1:1: warning: the card "
                                                                           "holds no case")


def test_text_beyond_column_80_is_reported():
    card = reads_card(" $OPTINS SREF=1.0," + " " * 70 + "CBARR=2.0$\n")
    (d,) = [d for d in card.diagnostics if "column 80" in d.message]
    assert (d.line, d.column) == (1, 81)


def test_namelist_dollar_not_in_column_2_is_reported():
    card = reads_card("  $OPTINS SREF=1.0$\n")
    (d,) = [d for d in card.diagnostics if "column 2" in d.message]
    assert (d.line, d.column, d.severity) == (1, 3, Severity.WARNING)


def test_caseid_beyond_column_80_is_cut_as_datcom_does():
    card = reads_card("CASEID " + "X" * 80 + "\n" + MINIMAL)
    assert card.cases[0].caseid == "X" * 73
    (d,) = [d for d in card.diagnostics if "column 80" in d.message]
    assert "CASEID text beyond column 80" in d.message and (d.line, d.column) == (1, 81)


def test_source_and_diagnostics_take_no_part_in_equality():
    a = reads_card("* comment\n" + MINIMAL, source="a.dcm")
    b = reads_card(MINIMAL, source="b.dcm")
    assert a == b and a.diagnostics != b.diagnostics and hash(a) == hash(b)
    assert a.diagnostics[0].file == "a.dcm"


def test_namelist_dollar_in_column_1_is_a_datcom_error():
    card = reads_card("$OPTINS SREF=1.0$\n")
    (d,) = [d for d in card.diagnostics if "column 1" in d.message]
    assert (d.line, d.column, d.severity) == (1, 1, Severity.ERROR)


def test_unterminated_namelist_before_the_next_namelist_is_closed_as_datcom_does():
    card = reads_card(" $OPTINS SREF=1.0\n $SYNTHS XCG=1.0$\n")
    assert [g.name for g in card.cases[0].namelists] == ["OPTINS", "SYNTHS"]
    (d,) = [d for d in card.warnings if "not closed" in d.message]
    assert (d.line, d.column) == (1, 2) and "MISSING NAMELIST TERMINATION ADDED" in d.message


@pytest.mark.parametrize("after", ["CASEID X\n", "NEXT CASE\n", ""])
def test_unterminated_namelist_before_a_control_card_or_the_end_is_read_up_to_there(after):
    card = reads_card(" $SYNTHS XCG=1.0$\n $OPTINS SREF=1.0,\n" + after)
    assert [g.name for g in card.cases[0].namelists] == ["SYNTHS", "OPTINS"]
    (d,) = [d for d in card.warnings if "not closed" in d.message]
    assert (d.line, d.column) == (2, 2) and "DATCOM reads it up to there" in d.message


@pytest.mark.parametrize("name", ["freya.dcm", "ux6.dcm", "own_transport_ft.dcm"])
def test_the_samples_groups_are_what_validation_makes(name):
    """The reader builds groups unvalidated after its own checks: each equals its validated twin, type by type."""
    assert_groups_as_validated(read_card(SAMPLES / name))


def test_a_groups_counts_are_checked_in_reader_table_order():
    """Two counts out of range: the first in DATCOM's reader table is the one reported (as validation did)."""
    with pytest.raises(CardError, match=r"\$FLTCON: NMACH may be at most 20 in DATCOM"):
        reads_card(" $FLTCON NALPHA=21.0, NMACH=30.0$\n")
    with pytest.raises(CardError, match=r"\$BODY: NX may not be below 0"):
        reads_card(" $BODY NX=-2.0$\n")
