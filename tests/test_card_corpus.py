"""Every input card of the DATCOM corpus: read, write, read again.

The corpus (``../shared/corpus``, ours and ``published/``) is shared project data, not part of
the repository: without it these tests skip with a reason.  A card DATCOM ran must read
without error and survive the round trip; the cards DATCOM rejected either read (as the
DATCOM+ dialect allows) with diagnostics saying what DATCOM objected to, or fail with an
error at the place asserted here.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from datcomkit import CardError, Severity, read_card, reads_card, write_card
from tests.conftest import CORPUS, assert_groups_as_validated, corpus_cards, corpus_id, needs_corpus

pytestmark = needs_corpus

CARDS = corpus_cards()

# Cards that cannot be read, with the place and the reason.
UNREADABLE = {
    # '.TRUE.0' (a GUI-written card); DATCOM flags it too (syntax error F)
    "DR2_test_for005/DR2_test_for005.dcm": (6, 23, "expected '$' ending the namelist, ',', a variable name "
                                                   "or the end of the line, found '0'"),
    # the misspelt DHDAHI stops DATCOM: EXECUTION TERMINATING DUE TO NAMELIST ERROR
    "do328jet_for005/do328jet_for005.dcm": (49, 10, "$WGPLNF has no variable DHDAHI (did you mean DHDADI?)"),
}

# DATCOM's output flags that mean it rejected the card or did not run a case.
REJECTION_FLAGS = ("** ERROR **", "ILLEGAL", "CASE NOT RUN", "CASE ABORTED", "TERMINATING")


def outputs_of(card: Path) -> list[Path]:
    return sorted(p for p in card.parent.iterdir() if p.suffix == ".out" or p.name == "for006.dat")


def datcom_ran(card: Path) -> bool | None:
    """True when the card's output shows no rejection flag; None when the folder has no output."""
    outputs = outputs_of(card)
    if not outputs:
        return None
    text = "".join(p.read_text(errors="replace") for p in outputs)
    return not any(flag in text for flag in REJECTION_FLAGS)


def test_the_corpus_is_there():
    assert len(CARDS) >= 90, f"expected the corpus's ~98 cards under {CORPUS}"


@pytest.mark.parametrize("path", CARDS, ids=corpus_id)
def test_card_reads_and_round_trips(path):
    expected = UNREADABLE.get(corpus_id(path))
    if expected is not None:
        line, column, message = expected
        with pytest.raises(CardError) as caught:
            read_card(path)
        error = caught.value
        assert (error.line, error.column) == (line, column) and message in error.message, str(error)
        return
    card = read_card(path)
    assert card.cases, "a card that reads has at least one case"
    assert_groups_as_validated(card)
    text = write_card(card)
    assert all(len(line) <= 80 for line in text.splitlines())
    again = reads_card(text)
    assert again == card
    assert write_card(again) == text  # the writer is a fixed point


@pytest.mark.parametrize("path", [p for p in CARDS if datcom_ran(p)], ids=corpus_id)
def test_cards_datcom_ran_have_no_rejection_diagnostics(path):
    """What DATCOM ran, datcomkit must not call a rejected card (errors are for rejections)."""
    if corpus_id(path) in UNREADABLE:
        pytest.skip(UNREADABLE[corpus_id(path)][2])
    card = read_card(path)
    assert not card.errors, [str(d) for d in card.errors]


def test_an_unterminated_namelist_is_read_as_datcom_did():
    """The published SysID card ends inside $SYMFLP; DATCOM ran it and read the open group.

    Its output's last case is a TAIL PLAIN TRAILING-EDGE FLAP CONFIGURATION (FTYPE=1) with an
    empty deflection table: the group, without NDELTA and DELTA, replaced the saved ASYFLP.
    """
    folder = CORPUS / "published/SysID-Major-Assignment"
    out = (folder / "datcom.out").read_text()
    assert "TAIL PLAIN TRAILING-EDGE FLAP CONFIGURATION" in out.split("$SYMFLP")[-1]
    card = read_card(folder / "for005.dat")
    effective = card.effective()[-1]
    assert "ASYFLP" not in effective and effective["SYMFLP"].FTYPE == 1
    assert effective["SYMFLP"].NDELTA is None
    (d,) = [d for d in card.warnings if "not closed" in d.message]
    assert (d.line, d.column) == (79, 2) and "$SYMFLP" in d.message


@pytest.mark.parametrize(("case", "expected"), [
    # DATCOM+ comment lines: read as DATCOM+ does, noted for the 1996 program
    ("ASW-20_unmodified/ASW-20_unmodified.dcm", [(Severity.NOTE, 1, 1, "10 comment line(s)")]),
    ("Citation_simple_unmodified/Citation_simple_unmodified.dcm", [
        (Severity.NOTE, 1, 1, "14 comment line(s)"),
        (Severity.NOTE, 55, 15, "3 '!' comment(s)"),
        (Severity.NOTE, 55, 14, "tab character")]),
    # fragments without flight conditions: DATCOM aborts the case
    ("wing01/wing01.dcm", [(Severity.ERROR, 1, 2, "no $FLTCON"),
                           (Severity.ERROR, 1, 2, "$WGPLNF has no section data")]),
    ("wing02/wing02.dcm", [(Severity.ERROR, 1, 2, "no $FLTCON"),
                           (Severity.ERROR, 6, 2, "$WGPLNF has no section data")]),
    ("wing03/wing03.dcm", [(Severity.ERROR, 1, 2, "no $FLTCON"),
                           (Severity.ERROR, 3, 2, "$WGPLNF has no section data")]),
    ("OpenDatcom_for005/OpenDatcom_for005.dcm", [
        (Severity.ERROR, 2, 2, "$FLTCON gives neither MACH nor VINF"),
        (Severity.ERROR, 1, 1, "no $SYNTHS")]),
    ("OpenDatcom_ProjTest_for005/OpenDatcom_ProjTest_for005.dcm", [
        (Severity.ERROR, 2, 2, "$FLTCON gives neither MACH nor VINF"),
        (Severity.ERROR, 1, 1, "no $SYNTHS")]),
    ("OpenDatcom_TableData_for005/OpenDatcom_TableData_for005.dcm", [
        (Severity.ERROR, 2, 2, "$FLTCON gives neither MACH nor VINF"),
        (Severity.ERROR, 1, 1, "no $SYNTHS")]),
])
def test_rejected_cards_read_with_the_reason_datcom_gave(case, expected):
    path = CORPUS / case
    assert datcom_ran(path) is False
    card = read_card(path)
    found = {(d.severity, d.line, d.column) for d in card.diagnostics}
    for severity, line, column, message in expected:
        assert any(d.severity is severity and (d.line, d.column) == (line, column) and message in d.message
                   for d in card.diagnostics), (message, found)


def test_warnings_name_real_mismatches():
    """Golden diagnostics: the UX-6 card's ZL, and LOOP=1 with NALT != NMACH where DATCOM said so."""
    ux6 = read_card(CORPUS / "ux6/ux6.dcm")
    assert any("ZL has 20 values but NX=19" in d.message and d.line == 17 for d in ux6.warnings)
    seneca = read_card(CORPUS / "SenecaII/SenecaII.dcm")
    assert any("NMACH=1 and NALT=3" in d.message for d in seneca.warnings)
    assert "LOOP = 1 AND NALT IS NOT EQUAL TO NMACH" in (CORPUS / "SenecaII/SenecaII.out").read_text()
