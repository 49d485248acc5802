"""Writing cards: DATCOM-safe text, a golden file, and what a writer must refuse."""

from __future__ import annotations

import pytest

from datcomkit import Card, Case, DatcomError, read_card, reads_card, write_card
from datcomkit.card.namelists import BODY, FLTCON, SYNTHS
from datcomkit.card.writer import group_lines
from tests.conftest import REPO, SAMPLES

GOLDEN = REPO / "tests" / "golden" / "freya_written.dcm"


def test_freya_card_is_written_as_the_golden_file():
    """Regenerate with: datcomkit's write_card(read_card('samples/freya.dcm')) when the layout changes."""
    assert write_card(read_card(SAMPLES / "freya.dcm")) == GOLDEN.read_text()


def test_golden_file_reads_back_to_the_sample():
    assert reads_card(GOLDEN.read_text()) == read_card(SAMPLES / "freya.dcm")


def test_long_arrays_wrap_inside_80_columns_and_never_after_equals():
    body = BODY(NX=20, X=tuple(1234.56789 + i for i in range(20)))
    lines = group_lines(body)
    assert lines[0] == " $BODY NX=20.0,"
    assert all(len(line) <= 80 for line in lines)
    assert all(not line.rstrip().endswith("=") for line in lines)
    assert all(line.startswith(" ") and not line.startswith(" $") for line in lines[1:])
    assert lines[-1].endswith("$")


def test_arrays_with_holes_are_written_as_subscripted_runs():
    assert group_lines(FLTCON(MACH=(0.2, None, 0.8, 0.9))) == [" $FLTCON MACH(1)=0.2,", "   MACH(3)=0.8,0.9$"]


def test_values_are_written_as_datcom_reals_and_logicals():
    (line,) = group_lines(SYNTHS(XCG=1e-30, XW=3.4e38, ZW=-0.0, VERTUP=False, SCALE=2.0))
    assert line == " $SYNTHS XCG=1.0E-30, XW=3.4E+38, ZW=-0.0, VERTUP=.FALSE., SCALE=2.0$"


def test_empty_group():
    assert group_lines(SYNTHS()) == [" $SYNTHS $"]


def test_control_cards_and_case_layout():
    card = Card(cases=(Case(caseid="T", dim="M", deriv="RAD", damp=True, trim=True, save=True,
                            dump=("CASE", "A", "DYN"), namelists=(SYNTHS(XCG=1.0),)),
                       Case(caseid="", namelists=(SYNTHS(XCG=2.0),))))
    assert write_card(card) == ("DIM M\nDERIV RAD\nDAMP\nTRIM\nDUMP CASE\nDUMP A DYN\nCASEID T\n"
                                " $SYNTHS XCG=1.0$\nSAVE\nNEXT CASE\nCASEID\n $SYNTHS XCG=2.0$\n"
                                "NEXT CASE\n")


def test_a_title_datcom_cannot_hold_is_refused():
    card = Card(cases=(Case(caseid="X" * 75),))
    with pytest.raises(DatcomError, match="CASEID title longer than 74 characters"):
        write_card(card)


def test_title_of_74_characters_fills_columns_7_to_80():
    card = Card(cases=(Case(caseid="X" * 74, namelists=(SYNTHS(XCG=1.0),)),))
    text = write_card(card)
    assert text.splitlines()[0] == "CASEID" + "X" * 74
    assert reads_card(text) == card


def test_the_last_next_case_is_written_as_the_file_had_it():
    """A NEXT CASE after a last case with SAVE makes DATCOM run the saved data once more (OpenPost_rocket's
    card ends "SAVE" with no NEXT CASE: written with one, DATCOM printed one case too many)."""
    ends_open = reads_card(" $FLTCON NMACH=1.0,MACH(1)=0.3$\nSAVE\n")
    assert ends_open.ends_with_next_case is False
    assert not write_card(ends_open).rstrip().endswith("NEXT CASE")
    closed = reads_card(" $FLTCON NMACH=1.0,MACH(1)=0.3$\nSAVE\nNEXT CASE\n")
    assert closed.ends_with_next_case is True and write_card(closed).rstrip().endswith("NEXT CASE")
    built = Card(cases=(Case(save=True),))  # built in Python: no NEXT CASE after a SAVE
    assert not write_card(built).rstrip().endswith("NEXT CASE")
    assert write_card(Card(cases=(Case(damp=True),))).rstrip().endswith("NEXT CASE")


def test_cards_made_of_one_write_alike_with_its_groups_shared():
    """SharedGroups formats the card's own groups once; a group a point changed is formatted itself."""
    from datcomkit.card.writer import SharedGroups, write_card as write
    from datcomkit.sweep_spec import card_at, from_api, resolve

    card = read_card(SAMPLES / "freya.dcm")
    varies = resolve([from_api("SYNTHS.XCG", [0.15, 0.2]), from_api("WGPLNF.TWISTA", [-3.0])], card)
    shared = SharedGroups(card)
    for values in ([0.15, -3.0], [0.2, -3.0]):
        point = card_at(card, varies, values)
        assert write(point, lines=shared) == write_card(point)
        assert f" $SYNTHS XCG={values[0]:g}," in write(point, lines=shared)
    assert write(card, lines=shared) == write_card(card)
