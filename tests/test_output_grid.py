"""A case's coefficients on its alpha x Mach x altitude grid, and interpolating queries."""

from __future__ import annotations

import math

import numpy as np
import pytest

from datcomkit.output import read_out
from datcomkit.output.query import QueryError
from tests.conftest import CORPUS, SAMPLES, needs_corpus


@pytest.fixture(scope="module")
def freya_case():
    return read_out(SAMPLES / "freya.out").cases[0]


def test_query_at_a_printed_row_returns_the_printed_value(freya_case):
    assert freya_case.at("CL", alpha=14) == 0.808          # freya.out:197
    assert freya_case.at("CLQ", alpha=14) == 1.622         # first row only, broadcast (freya.out:215)


def test_linear_between_rows(freya_case):
    # CL 0.808 at 14, 0.908 at 16 (freya.out:197-198); interpolation is linear in alpha
    assert freya_case.at("CL", alpha=15) == pytest.approx(0.858, rel=1e-12)


def test_outside_the_grid_is_an_error_unless_clamped(freya_case):
    with pytest.raises(QueryError, match=r"alpha=25 is outside the CL grid \(-0.2 to 20\)"):
        freya_case.at("CL", alpha=25)
    assert freya_case.at("CL", alpha=25, clamp=True) == 1.061   # the alpha=20 row, freya.out:200


def test_missing_cells_are_not_bridged(freya_case):
    assert math.isnan(freya_case.grid("CLAD").at(alpha=0.5))   # NDM in the dynamic table
    assert not freya_case.grid("CYB", broadcast=False).array()[1, 0, 0] == freya_case.at("CYB", alpha=0)


def test_device_tables_over_delta(freya_case):
    assert freya_case.at("D(CL)", delta=-12) == -0.156           # freya.out:313
    assert freya_case.at("D(CDI)", alpha=-0.2, delta=-12) == 4.03e-3  # freya.out:328
    grid = freya_case.grid("D(CDI)")
    assert list(grid.axes) == ["alpha", "delta", "mach", "alt"] and grid.array().shape == (13, 9, 1, 1)


def test_unknown_axis_and_coefficient(freya_case):
    with pytest.raises(QueryError, match="has no axis beta"):
        freya_case.at("CL", alpha=1, beta=2)
    with pytest.raises(QueryError, match="prints no CZ"):
        freya_case.grid("CZ")


@needs_corpus
def test_loop_1_pairs_fill_the_diagonal_only():
    case = read_out(CORPUS / "own_transport_ft/own_transport_ft.out").cases[0]
    grid = case.grid("CD")
    assert grid.axes["mach"] == (0.2, 0.45, 0.7) and grid.axes["alt"] == (0.0, 10000.0, 25000.0)
    plane = grid.array()[0]
    assert not math.isnan(plane[0, 0]) and math.isnan(plane[0, 1])   # (0.2, 10000 ft) was not run
    assert math.isnan(case.at("CD", alpha=0, mach=0.3, alt=0))


@needs_corpus
def test_loop_3_full_grid_and_build_configurations():
    case = read_out(CORPUS / "own_bizjet_deg_m/own_bizjet_deg_m.out").cases[0]
    with pytest.raises(QueryError, match="several configurations"):
        case.grid("CD")
    grid = case.grid("CD", configuration="WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL CONFIGURATION")
    assert grid.axes["mach"] == (0.3, 0.6) and grid.axes["alt"] == (1000.0, 9000.0)
    assert not np.isnan(grid.array()).any()
    corners = [grid.at(alpha=0, mach=m, alt=a) for m in (0.3, 0.6) for a in (1000.0, 9000.0)]
    assert grid.at(alpha=0, mach=0.45, alt=5000.0) == pytest.approx(sum(corners) / 4, rel=1e-12)


@needs_corpus
def test_pages_at_a_ground_height_are_not_on_the_grid():
    # Citation.out runs $GRNDEF: the free-air page (GROUND HEIGHT= FREE AIR, Mach .400) and eight
    # pages at a ground height, whose Mach DATCOM prints as ******.  The grid is the free-air page.
    case = read_out(CORPUS / "published" / "CessnaCitationIIModel550" / "Citation.out").cases[2]
    grid = case.grid("CL")
    assert grid.axes["mach"] == (0.4,) and len(grid.axes["alt"]) == 1
    assert case.at("CL", alpha=2.0) == 0.373  # Citation.out:3930


def test_a_coordinate_that_is_not_finite_is_a_query_error(freya_case):
    for value in (math.nan, math.inf):
        with pytest.raises(QueryError, match="is not a finite number"):
            freya_case.at("CL", alpha=value, clamp=True)
        with pytest.raises(QueryError, match="is not a finite number"):
            freya_case.tables("static")[0][1].at("CL", value, clamp=True)
