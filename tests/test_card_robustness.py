"""Damaged cards: the card reader reads them or raises a DatcomError with a position, quickly."""

from __future__ import annotations

import time

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from datcomkit.card import reads_card
from datcomkit.errors import DatcomError
from tests.conftest import SAMPLES
from tests.damage import damage

LINES = (SAMPLES / "freya.dcm").read_text().split("\n") + (SAMPLES / "ux6.dcm").read_text().split("\n")
PUNCTUATION = ["$", "=", ",", "(", ")", "*", "!", "\t", "1", "E", ".", " "]


@st.composite
def damaged(draw) -> str:  # namelist punctuation in place of one character, too
    return damage(draw, LINES, edits=5, garble_size=100, characters=PUNCTUATION)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(damaged())
def test_damaged_card_reads_or_raises_a_positioned_error(text):
    start = time.perf_counter()
    try:
        card = reads_card(text, source="damaged.dcm")
        card.effective()  # SAVE merging of whatever was read
    except DatcomError as error:
        assert str(error).startswith("damaged.dcm:")
        assert error.line is not None and error.line >= 1
    assert time.perf_counter() - start < 5  # generous: reading these cards takes ~2 ms
