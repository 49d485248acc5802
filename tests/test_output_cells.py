"""The cell decoder of DATCOM's fixed-field tables, column by column and row by row."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from datcomkit.output.cells import FixedLayout, Missing, _row_cells_by_pattern, fixed_cells, row_cells
from tests.conftest import needs_corpus

# Three fields ending in columns 7, 16 and 25: carriage control, then 6, 9 and 9 characters.
LAYOUT = FixedLayout([7, 16, 25])


def rows(*lines: str) -> str:
    return "".join(line + "\n" for line in lines)


def row(*fields: str) -> str:
    """A row as DATCOM prints it: blank carriage control, each field right-aligned."""
    return " " + "".join(f"{field:>{width}}" for field, width in zip(fields, (6, 9, 9))).rstrip()


def test_plain_numbers_in_every_style():
    columns = LAYOUT.columns(rows(row("-2.0", ".1234", "5.800-002"),
                                  row("0.0", "-0.000", "-1.0E+01")))
    assert columns[0] == ((-2.0, 0.0), (None, None))
    assert columns[1][0] == (0.1234, -0.0) and math.copysign(1, columns[1][0][1]) == -1
    assert columns[2] == ((0.058, -10.0), (None, None))


def test_a_first_row_value_over_blanks_and_a_repeated_marker():
    columns = LAYOUT.columns(rows(row("2.0", "NDM", "0.1000"), row("4.0", "NDM"), row("6.0", "NDM")))
    assert columns[1][1] == (Missing.NDM,) * 3 and all(math.isnan(v) for v in columns[1][0])
    values, missing = columns[2]
    assert values[0] == 0.1 and missing == (None, Missing.BLANK, Missing.BLANK)
    assert all(math.isnan(v) for v in values[1:])  # blank is NaN, never 0


def test_a_blank_first_row_with_a_value_below_is_cell_by_cell():
    values, missing = LAYOUT.columns(rows(row("2.0"), row("4.0", "", "0.2000")))[2]
    assert missing == (Missing.BLANK, None) and math.isnan(values[0]) and values[1] == 0.2


@pytest.mark.parametrize("field, why", [("******", Missing.OVERFLOW), ("NA", Missing.NA),
                                        ("NaN", Missing.NAN), ("Inf", Missing.INFINITE),
                                        ("3.40E+38", Missing.UNDEFINED)])
def test_markers_among_numbers(field, why):
    values, missing = LAYOUT.columns(rows(row("2.0", field), row("4.0", "1.0000")))[1]
    assert missing == (why, None) and math.isnan(values[0]) and values[1] == 1.0


@pytest.mark.parametrize("block", [
    rows(row("2.0", "1.0000", "2.0000") + "   TEXT"),  # text past the last field
    rows(row("2.0", "ALPHA1", "2.0000")),  # a field that is not a cell
    rows(row("2.0", "1.0000"), row("4.0", "1.0 2.0")),  # two numbers in one field
])
def test_lines_that_are_not_rows_of_the_layout(block):
    assert LAYOUT.columns(block) is None


def test_row_and_column_decoding_agree():
    block = rows(row("2.0", "NDM", "0.1000"), row("4.0", "1.2345"), row("6.0", "******", "-5.0-003"))
    by_column = LAYOUT.columns(block)
    by_row = [fixed_cells(line, LAYOUT.slices) for line in block.splitlines()]
    for j, (values, missing) in enumerate(by_column):
        assert missing == tuple(row[j][1] for row in by_row)
        assert [v for v, m in zip(values, missing) if m is None] == [row[j][0] for row in by_row
                                                                     if row[j][1] is None]


def test_a_column_of_exponents_without_e_is_read_in_one_pass():
    from datcomkit.output.cells import FixedLayout, to_float

    layout = FixedLayout([7, 16])
    block = "   -2.05.416-002\n    0.0-4.61+002\n    2.0    .5-01\n"
    (alphas, _), (values, missing) = layout.columns(block)
    assert values == tuple(to_float(x) for x in ("5.416-002", "-4.61+002", ".5-01")) == (0.05416, -461.0, 0.05)
    assert alphas == (-2.0, 0.0, 2.0) and missing == (None, None, None)
    # a marker among them: read cell by cell, the marker kept
    (_, _), (values, missing) = layout.columns("   -2.05.416-002\n    0.0      NDM\n")
    assert values[0] == 0.05416 and math.isnan(values[1]) and missing == (None, Missing.NDM)


def _same_cells(a, b) -> bool:
    """Equal cell lists and row flags, NaN equal to NaN and -0.0 told from 0.0."""
    (cells_a, row_a), (cells_b, row_b) = a, b
    return row_a == row_b and len(cells_a) == len(cells_b) and all(
        x[1:] == y[1:] and (x[0] == y[0] or x[0] != x[0] and y[0] != y[0])
        and math.copysign(1, x[0]) == math.copysign(1, y[0]) for x, y in zip(cells_a, cells_b))


@settings(max_examples=400, deadline=None)
@given(st.text(alphabet="0123456789.+-Ee  NDAIn*\t", max_size=60), st.integers(0, 1))
def test_a_row_of_plain_numbers_reads_as_the_cell_pattern_reads_it(line, start):
    assert _same_cells(row_cells(line, start), _row_cells_by_pattern(line, start))


# Words in the number styles of the corpus, E-less exponents (5.416-002) among them, and near misses
# (two or four exponent digits, a point after them), blank-separated or abutting.
_NUMBER_WORD = st.from_regex(r"[-+]?(?:\d{1,3}\.?\d{0,4}|\.\d{1,4})(?:[-+]\d{2,4}\.?|[Ee][-+]?\d{1,3})?",
                             fullmatch=True)


@settings(max_examples=400, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(["", " ", "  ", "     "]), _NUMBER_WORD), max_size=8), st.integers(0, 1))
def test_a_row_of_numbers_with_e_less_exponents_reads_as_the_cell_pattern_reads_it(words, start):
    line = " " + "".join(blanks + word for blanks, word in words)
    assert _same_cells(row_cells(line, start), _row_cells_by_pattern(line, start))


@needs_corpus
def test_every_corpus_row_of_plain_numbers_reads_as_the_cell_pattern_reads_it():
    from tests.test_output_reader import OUTPUTS

    from datcomkit.output.cells import _NUMBER_CHARACTERS

    rows = 0
    for path in OUTPUTS:
        for number, line in enumerate(path.read_bytes().decode("latin-1").replace("\r\n", "\n").split("\n"), 1):
            if _NUMBER_CHARACTERS.fullmatch(line, 1):  # the lines row_cells reads without the pattern
                rows += 1
                assert _same_cells(row_cells(line, 1), _row_cells_by_pattern(line, 1)), f"{path.name}:{number}"
    assert rows > 30000
