"""Damaged cards: the card reader reads them or raises a DatcomError with a position, quickly."""

from __future__ import annotations

import time

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from datcomkit.card import reads_card
from datcomkit.errors import DatcomError
from tests.conftest import SAMPLES

LINES = (SAMPLES / "freya.dcm").read_text().split("\n") + (SAMPLES / "ux6.dcm").read_text().split("\n")
PUNCTUATION = ["$", "=", ",", "(", ")", "*", "!", "\t", "1", "E", ".", " "]


@st.composite
def damaged(draw) -> str:
    lines = list(LINES)
    for _ in range(draw(st.integers(1, 5))):
        if len(lines) < 2:
            break
        action = draw(st.sampled_from(["delete", "duplicate", "garble", "cut", "swap", "character"]))
        i = draw(st.integers(0, len(lines) - 1))
        if action == "delete":
            del lines[i]
        elif action == "duplicate":
            lines.insert(i, lines[i])
        elif action == "garble":
            lines[i] = draw(st.text(alphabet=st.characters(max_codepoint=255), max_size=100))
        elif action == "cut":
            lines = lines[: max(i, 1)]
        elif action == "character":  # one character of a card replaced by namelist punctuation
            k = draw(st.integers(0, max(len(lines[i]) - 1, 0)))
            lines[i] = lines[i][:k] + draw(st.sampled_from(PUNCTUATION)) + lines[i][k + 1:]
        else:
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
    return "\n".join(lines)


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
