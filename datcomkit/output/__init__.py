"""DATCOM printed outputs (``.out``, for006): read them into typed, unit-aware tables."""

from __future__ import annotations

from pathlib import Path

from .cells import Missing
from .memo import PageMemo
from .model import Column, DatcomOutput, FlightCondition, Matrix, OutputCase, Page, Table
from .reader import OutputBuilder, OutputError, normalized, parse_output_text
from ..sizes import check_text, read_bytes

__all__ = ["Column", "DatcomOutput", "FlightCondition", "Matrix", "Missing", "OutputCase",
           "OutputError", "Page", "PageMemo", "Table", "read_out", "reads_out"]


def reads_out(text: str, source: str | None = None, *, memo: PageMemo | None = None) -> DatcomOutput:
    """Read the text of a DATCOM printed output; ``source`` names it in errors and diagnostics.

    ``memo`` keeps the pages read for the next outputs of a card's variations (see :mod:`.memo`).
    """
    check_text(text, "DATCOM printed output", source)
    text = normalized(text)
    try:
        return OutputBuilder(text, source, memo).build(parse_output_text(text, memo))
    except OutputError as error:
        raise error.with_file(source) if source and not error.file else error


def read_out(path: str | Path) -> DatcomOutput:
    """Read the DATCOM printed output (``.out``, ``for006.dat``) at ``path``."""
    path = Path(path)
    text = read_bytes(path, "DATCOM printed output").decode("latin-1")
    return reads_out(text, source=str(path))
