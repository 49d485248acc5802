"""Sweeps (issue 17, parts 2-4): the --vary grammar, which case and element a spec sets, the dataset of a
real-DATCOM sweep (the neutral point where Cma crosses zero, consistent with `stability`), the statuses
of failing runs, the cache (resume, reruns of changed cards only), the Dask executor, the files.

The real DATCOM is the ``datcom_executable`` fixture of conftest.py (skips without ../shared or
gfortran); the fakes are shell scripts that print samples/freya.out (what the real DATCOM prints for
samples/freya.dcm) or fail as a point of a sweep may: they run everywhere.
"""

from __future__ import annotations

import csv
import io
import itertools
import math
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

import datcomkit
from datcomkit.cli import main
from datcomkit.errors import DatcomError, RunError
from datcomkit.sweep_data import STATUSES, to_csv, to_netcdf
from datcomkit.sweep_run import cache_key, run_sweep
from datcomkit.sweep_spec import DIGITS, card_at, from_api, note, parse, resolve
from tests.conftest import CORPUS, SAMPLES

xr = pytest.importorskip("xarray")

FREYA_CARD = SAMPLES / "freya.dcm"
FREYA_OUT = SAMPLES / "freya.out"  # the real DATCOM's output of freya.dcm, byte for byte
XCG = "0.15:0.21:11"  # 6 mm apart around Freya's neutral point (0.18 m at alpha 0)
TWIST = "-4.5:0:10"  # holds the card's own -1.0
BIG = {"SYNTHS.XCG": XCG, "WGPLNF.TWISTA": TWIST}  # 110 points


@pytest.fixture(scope="module")
def freya():
    return datcomkit.read_card(FREYA_CARD)


def fake(folder: Path, name: str, body: str) -> Path:
    """An executable shell script ``folder/name`` running ``body`` (the card's file name is $1)."""
    path = folder / name
    path.write_text("#!/bin/sh\n" + body)
    path.chmod(0o755)
    return path


def counting(folder: Path, name: str = "datcom") -> tuple[Path, Path]:
    """A fake DATCOM printing freya.out that appends a line to a log per run: (executable, log)."""
    log = folder / f"{name}.log"
    return fake(folder, name, f'echo run >> "{log}"\ncp "{FREYA_OUT}" output.dat\n'), log


def runs(log: Path) -> int:
    return len(log.read_text().splitlines()) if log.exists() else 0


# ---- the grammar --------------------------------------------------------------------------------------------

def test_a_range_is_n_values_inclusive_rounded_to_what_datcom_reads():
    vary = parse("synths.xcg=0.15:0.21:13")
    assert (vary.namelist, vary.variable, vary.index, vary.case, vary.name) == ("SYNTHS", "XCG", None, None,
                                                                               "SYNTHS_XCG")
    assert len(vary.values) == 13 and vary.values[0] == 0.15 and vary.values[-1] == 0.21
    # numpy.linspace gives 0.16499999999999998, which DATCOM's reader takes for 0 (its fraction digits overflow
    # a 32-bit integer): the values are rounded to DIGITS significant digits, and written as such
    assert vary.values[3] == 0.165 and all(len(repr(v).replace("0.", "", 1)) <= DIGITS for v in vary.values)


def test_a_list_an_element_a_case_and_a_synonym():
    assert parse("WGPLNF.TWISTA=-2, -1,0").values == (-2.0, -1.0, 0.0)
    element = parse("FLTCON.ALPHA(3)=1,1.5")  # ALPHA is ALSCHD's synonym: the same storage
    assert (element.variable, element.index, element.name) == ("ALSCHD", 3, "FLTCON_ALSCHD_3")
    assert parse("2:SYNTHS.XCG=0.1").name == "SYNTHS_XCG_case2"
    assert parse("FLTCON.NALPHA=12,13").values == (12.0, 13.0)
    assert from_api("SYNTHS.XCG", [0.1, 0.2]).values == (0.1, 0.2)
    assert from_api("SYNTHS.XCG", "0.1:0.2:3").values == (0.1, 0.15, 0.2)


@pytest.mark.parametrize("text, words", [
    ("SYNTHS.XCG", "give [CASE:]NAMELIST.VAR[(I)]=START:STOP:N"),
    ("SYNTHS.XCG=1:2", "a range is START:STOP:N"),
    ("SYNTHS.XCG=1:2:1.5", "N of START:STOP:N is the number of values"),
    ("SYNTHS.XCG=1:2:1", "a whole number of at least 2"),
    ("FOO.X=1", "no namelist $FOO"),
    ("SYNTHS.FOO=1", "$SYNTHS has no variable FOO (its variables: XCG, XW"),
    ("FLTCON.ALSCHD=1", "FLTCON.ALSCHD is an array of 20: name its element, e.g. FLTCON.ALSCHD(1)"),
    ("SYNTHS.XCG(2)=1", "SYNTHS.XCG is not an array: leave out (2)"),
    ("FLTCON.ALSCHD(21)=1", "FLTCON.ALSCHD has elements 1 to 20 (DATCOM counts from 1)"),
    ("FLTCON.ALSCHD(0)=1", "FLTCON.ALSCHD has elements 1 to 20"),
    ("SYNTHS.XCG=0.1,0.1", "0.1 given twice"),
    ("SYNTHS.XCG=a", "'a' is not a number"),
    ("SYNTHS.XCG=inf", "the values must be finite"),
    ("FLTCON.NALPHA=1.5", "NALPHA is a whole number from 0 to 20, not 1.5"),
    ("SYMFLP.FTYPE=9", "FTYPE is one of 1, 2, 3, 4, 5, 6, 7, 8, not 9"),
    ("FLTCON.HYPERS=1", "HYPERS is a LOGICAL"),
    ("0:SYNTHS.XCG=1", "cases are counted from 1"),
])
def test_a_bad_spec_says_what_is_wrong_in_the_command_line_words(text, words):
    with pytest.raises(DatcomError) as error:
        parse(text)
    assert str(error.value).startswith(f"--vary {text!r}: ") and words in str(error.value)


@pytest.mark.parametrize("specs, words", [
    (["3:SYNTHS.XCG=1"], "the card has 2 case(s)"),
    (["TVTPAN.BVP=1"], "no case of the card gives $TVTPAN: say which case takes it, e.g. 1:TVTPAN.BVP=..."),
    (["SYNTHS.XCG=1", "1:SYNTHS.XCG=2"], "both set SYNTHS.XCG of case 1"),
    (["SYNTHS.XCG=1", "SYNTHS.XCG=2"], "both set SYNTHS.XCG of case 1"),
    ([], "nothing to sweep"),
])
def test_a_spec_the_card_cannot_take_is_refused(freya, specs, words):
    with pytest.raises(DatcomError, match=None) as error:
        resolve([parse(s) for s in specs], freya)
    assert words in str(error.value)


def test_more_points_than_the_limit_are_refused(freya):
    with pytest.raises(DatcomError, match="at most 100000 in one sweep"):
        resolve([parse("SYNTHS.XCG=0:1:1000"), parse("WGPLNF.TWISTA=0:1:101")], freya)


# ---- which case, which group, which element --------------------------------------------------------------------

def test_by_default_the_cases_that_give_the_namelist_are_set_and_save_carries_it(freya):
    vary, = resolve([parse("SYNTHS.XCG=0.2")], freya)
    assert vary.cases == (1,)  # case 2 gives no $SYNTHS: case 1's SAVE carries it there
    point = datcomkit.reads_card(datcomkit.write_card(card_at(freya, [vary], [0.2])))
    assert [case["SYNTHS"].XCG for case in point.effective()] == [0.2, 0.2]
    assert point.cases[1].groups("SYNTHS") == ()


def test_a_named_case_alone_is_set_a_group_added_when_it_has_none(freya):
    vary, = resolve([parse("2:SYNTHS.XCG=0.2")], freya)
    point = datcomkit.reads_card(datcomkit.write_card(card_at(freya, [vary], [0.2])))
    first, second = point.effective()
    assert (first["SYNTHS"].XCG, second["SYNTHS"].XCG) == (0.175, 0.2)
    assert second["SYNTHS"].XW == -0.015  # the rest of $SYNTHS still carried from case 1
    assert [group.given() for group in point.cases[1].groups("SYNTHS")] == [{"XCG": 0.2}]


def test_an_element_is_set_in_the_group_that_gives_the_array_the_rest_kept(freya):
    vary, = resolve([parse("FLTCON.ALSCHD(3)=1.5")], freya)
    point = card_at(freya, [vary], [1.5])
    weight, conditions = point.cases[0].groups("FLTCON")  # freya gives $FLTCON twice: WT, then the rest
    assert weight.ALSCHD is None and conditions.ALSCHD[:4] == (-0.2, 0.0, 1.5, 2.0)
    assert len(conditions.ALSCHD) == 13
    added, = resolve([parse("FLTCON.TINF(2)=300")], freya)
    assert card_at(freya, [added], [300.0]).cases[0].groups("FLTCON")[1].TINF == (None, 300.0)


def test_a_flight_condition_is_explained_and_other_variables_are_not(freya):
    assert "mach axis" in note(parse("FLTCON.MACH(1)=0.1,0.2")) and "LOOP=1 pairs MACH(i) with ALT(i)" in note(
        parse("FLTCON.MACH(1)=0.1,0.2"))
    assert "alpha axis" in note(parse("FLTCON.ALSCHD(3)=1,2"))
    assert note(parse("SYNTHS.XCG=0.1")) is None


# ---- a real sweep -------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def big(datcom_executable, tmp_path_factory):
    """The 110-point Freya sweep, XCG x wing twist, in 2 processes, with its cache folder."""
    cache = tmp_path_factory.mktemp("cache")
    return run_sweep(FREYA_CARD, BIG, datcom=datcom_executable, jobs=2, cache=cache), cache


def half_unit(value: np.ndarray) -> np.ndarray:
    """Half a unit of the 4th significant digit: how far a number DATCOM prints as x.xxxE+yy may be off."""
    return 0.5 * 10.0 ** (np.floor(np.log10(np.abs(value))) - 3)


def test_the_neutral_point_is_where_cma_crosses_zero(big):
    result, _ = big
    ds = result.dataset
    assert result.statuses == {"ok": 110, "rejected": 0, "crashed": 0, "timed_out": 0, "unfinished": 0}
    assert ds.sizes["SYNTHS_XCG"] == 11 and ds.sizes["WGPLNF_TWISTA"] == 10 and ds["message"].values.tolist() == [
        [""] * 10] * 11
    wing_body = ds.isel(config=0, mach=0, altitude=0)
    assert str(wing_body["configuration"].values) == "WING-BODY CONFIGURATION"
    x = ds["SYNTHS_XCG"].values
    np.testing.assert_array_equal(wing_body["x_cg"].values, np.repeat(x[:, None], 10, axis=1))
    for j, twist in enumerate(ds["WGPLNF_TWISTA"].values):
        cma, cla, x_np = (wing_body[name].values[:, j] for name in ("Cma", "CLa", "x_np"))
        k = int(np.flatnonzero(np.diff(np.sign(cma)))[0])  # Cma changes sign between XCG[k] and XCG[k+1]
        crossing = x[k] - cma[k] * (x[k + 1] - x[k]) / (cma[k + 1] - cma[k])
        # x_np of a point is XCG - CMA/CLA*cbar, good to cbar*(dCMA/CLA + |CMA| dCLA/CLA^2) as DATCOM prints CMA and
        # CLA to 4 significant digits, and the crossing to dCMA over Cma's slope in XCG.  The neutral point moves
        # a little with the CG in DATCOM's moment transfer (4.8e-6 m over these 6 mm at most): the crossing, between
        # the two points, lies between their neutral points, within those print errors.
        cbar = 0.393
        bound = cbar * (half_unit(cma) / cla + np.abs(cma) * half_unit(cla) / cla ** 2)
        slope = (cma[k + 1] - cma[k]) / (x[k + 1] - x[k])
        tolerance = bound[k:k + 2].max() + half_unit(cma[k:k + 2]).max() / slope
        assert min(x_np[k:k + 2]) - tolerance <= crossing <= max(x_np[k:k + 2]) + tolerance, twist
        assert abs(x_np[k + 1] - x_np[k]) < 1e-5  # 0.003 % of the chord: the neutral point is the aircraft's
        # ... at every CG of the sweep: over these 6 cm DATCOM's transfer moves it by 5e-5 m at most (a point whose
        # XCG DATCOM misread, as it reads 0.16799999999999998, is 0.17 m off)
        assert np.ptp(x_np) < 1e-4
        assert 0.175 < crossing < 0.185  # Freya's neutral point: 1.3 % of the chord aft of its CG at alpha 0
        np.testing.assert_allclose(wing_body["static_margin"].values[:, j], (x_np - x) / cbar, rtol=0, atol=1e-15)
    # washing the wing out (more negative twist) moves the neutral point aft, as DATCOM's twist term does
    assert np.all(np.diff(wing_body["x_np"].values[5]) < 0)


def test_the_neutral_point_agrees_with_stability_of_the_single_run(big, datcom_executable, freya):
    """Consistent = the same reference chord and the same alpha: `stability` takes Cma as the slope of the
    CM column over the alpha segment around its trim (freya.toml: 3.68 deg, the 2-4 deg segment), so the sweep's
    CM column gives, over XCG, the same slope, and its zero crossing is stability's neutral point."""
    from datcomkit.runner import execute

    single = execute(datcomkit.write_card(freya), datcomkit.runner.find_executable(datcom_executable)).output
    verdict = datcomkit.stability(single, SAMPLES / "freya.toml")
    alpha = math.degrees(verdict.point.alpha)
    assert 2.0 < alpha < 4.0 and verdict.cbar == 0.393
    ds = big[0].dataset.sel(WGPLNF_TWISTA=-1.0).isel(config=0, mach=0, altitude=0)  # the card's own twist
    cm, cl = ds["CM"].sel(alpha=[2.0, 4.0]).values, ds["CL"].sel(alpha=[2.0, 4.0]).values
    segment = math.radians(2.0)
    cma, cla = (cm[:, 1] - cm[:, 0]) / segment, (cl[:, 1] - cl[:, 0]) / segment
    x = ds["SYNTHS_XCG"].values
    k = int(np.flatnonzero(np.diff(np.sign(cma)))[0])
    crossing = x[k] - cma[k] * (x[k + 1] - x[k]) / (cma[k + 1] - cma[k])
    # Tolerance: CM is printed with 4 decimals (+-5e-5): a slope over the 2 deg segment is good to 1e-4/segment
    # [1/rad], a neutral point to that * cbar / CLa, in stability's single run as in each of the two points
    tolerance = 2 * 1e-4 / segment * verdict.cbar / cla[k]
    assert abs(crossing - verdict.neutral_point_x) <= tolerance
    assert verdict.CLa == pytest.approx(cla[k], rel=1e-9)  # the same CL column: the same lift slope
    # DATCOM's CMA column (the dataset's x_np) is its own derivative, not the CM column's 2-deg chord: at the
    # trim alpha its neutral point is 2.3 mm (0.6 % of the chord) aft of stability's; within 1 % of the chord.
    # The same sweep at that alpha: every card is the big sweep's (same text), so all come from its cache.
    again = run_sweep(FREYA_CARD, {"SYNTHS.XCG": XCG}, datcom=datcom_executable, cache=big[1], alpha_ref=alpha)
    assert again.ran == 0 and again.cached == 11
    x_np = again.dataset["x_np"].isel(config=0, mach=0, altitude=0).values
    assert np.all(np.abs(x_np - verdict.neutral_point_x) <= 0.01 * verdict.cbar)


def test_a_local_dask_cluster_gives_the_process_pools_dataset(big, datcom_executable):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") \
            as cluster, distributed.Client(cluster) as client:
        dask = run_sweep(FREYA_CARD, BIG, datcom=datcom_executable, executor=client)
        with pytest.raises(RunError, match=r"on worker host .*: no such file \(given as the DATCOM executable"):
            run_sweep(FREYA_CARD, {"SYNTHS.XCG": "0.15,0.16"}, datcom="/no/such/datcom", executor=client)
    assert dask.ran == 110 and dask.statuses["ok"] == 110
    xr.testing.assert_identical(dask.dataset.drop_vars("seconds"), big[0].dataset.drop_vars("seconds"))


def test_the_dataset_is_that_of_from_records_over_every_record(datcom_executable, freya):
    """The dataset is built from a few records and filled at once: it equals from_records over all of them,
    here with points of different alpha schedules (FLTCON.ALSCHD(3)) and two cases of different tables."""
    from datcomkit.output.dataset import from_records
    from datcomkit.output.tidy import records
    from datcomkit.runner import execute, find_executable

    specs = {"SYNTHS.XCG": "0.16,0.18", "FLTCON.ALSCHD(3)": "0.5,1.5"}
    result = run_sweep(freya, specs, datcom=datcom_executable)
    varies = resolve([from_api(k, v) for k, v in specs.items()], freya)
    executable = find_executable(datcom_executable)
    groups = [(values, list(records(execute(datcomkit.write_card(card_at(freya, varies, values)), executable).output)))
              for values in itertools.product(*(v.values for v in varies))]
    full = from_records(groups, leading=[(v.name, list(v.values)) for v in varies], source="sweep of freya.dcm")
    mine = result.dataset
    assert mine.sizes["alpha"] == 14  # 13 angles, the third (1.0) replaced by 0.5 and by 1.5
    shared = mine[list(full.data_vars)].copy()  # without the sweep's own variables and attributes:
    shared.attrs = dict(full.attrs)
    for name in full.coords:
        shared[name].attrs = dict(full[name].attrs)
    xr.testing.assert_identical(shared, full)
    assert mine.attrs["title"] == full.attrs["title"] and "alpha axis" in mine.attrs["sweep_notes"]


def _assembled(freya, first, second) -> tuple:
    """(the dataset assemble makes of two points of these Cells, the one from_records makes of their every record,
    the swept dimension's name): the two points at SYNTHS.XCG 0.16 and 0.18 of Freya."""
    from datcomkit.output.dataset import from_records
    from datcomkit.output.tidy import Record
    from datcomkit.runner import RunResult
    from datcomkit.sweep_data import assemble
    from datcomkit.sweep_run import PointResult, _references

    varies = resolve([from_api("SYNTHS.XCG", "0.16,0.18")], freya)
    ok = RunResult("ok", None, "", 0, 0.01, "argument")
    results = [PointResult(0, ok, first, {}, True), PointResult(1, ok, second, {}, True)]
    points = [card_at(freya, varies, values) for values in itertools.product(*(v.values for v in varies))]
    mine = assemble(freya, varies, results, [_references(c) for c in points])

    def records(these) -> list[Record]:
        out = []
        for i, k in enumerate(these.kind.tolist()):
            kind, (mach, altitude, alpha, delta, asym), value = these.kinds[k], these.places[i].tolist(), these.value[i]
            out.append(Record(kind.case, kind.caseid, kind.configuration, mach, altitude, kind.altitude_unit, alpha,
                              delta, asym, kind.variable, kind.datcom_name, kind.kind, kind.unit, value,
                              int(these.flag[i])))
        return out

    swept = varies[0].name
    full = from_records([((0.16,), records(first)), ((0.18,), records(second))], leading=[(swept, [0.16, 0.18])],
                        source="sweep of freya.dcm")
    return mine, full, swept


def _assert_same(mine, full) -> None:
    """``mine`` holds ``full``: its variables, coordinates and attributes (without the sweep's own)."""
    shared = mine[list(full.data_vars)].copy()
    shared.attrs = dict(full.attrs)
    for name in full.coords:
        shared[name].attrs = dict(full[name].attrs)
    xr.testing.assert_identical(shared, full)


def test_a_place_printed_twice_keeps_the_first_printed_as_from_records(freya):
    """A point whose cells hold each place twice (the second with other values and flags) fills the dataset
    with the first, as from_records over every record does (real DATCOM stops on a schedule with an angle
    given twice, so the cells are doubled here by hand)."""
    from datcomkit.output import read_out
    from datcomkit.sweep_data import Cells

    cells = Cells.of(read_out(FREYA_OUT))
    doubled = Cells(cells.kinds, np.concatenate([cells.kind, cells.kind]), np.concatenate([cells.places, cells.places]),
                    np.concatenate([cells.value, cells.value + 1.0]),
                    np.concatenate([cells.flag, np.full_like(cells.flag, 1)]))
    mine, full, swept = _assembled(freya, doubled, cells)
    _assert_same(mine, full)
    first, second = mine["CL"].isel({swept: 0}), mine["CL"].isel({swept: 1})
    assert np.nanmax(np.abs(first - second).values) == 0.0  # the doubled point's first printed, not its +1


def test_cases_of_different_dim_have_their_altitudes_in_metres_as_from_records(freya):
    """A card whose cases print altitudes in different units (DIM M, DIM FT): the dataset's altitude axis is in
    metres and every cell placed on it, as from_records places them (Freya's aileron case made DIM FT by hand)."""
    from datcomkit.output import read_out
    from datcomkit.sweep_data import Cells

    cells = Cells.of(read_out(FREYA_OUT))
    feet = [kind.case == 2 for kind in cells.kinds]
    assert any(feet) and not all(feet)
    places = cells.places.copy()
    in_feet = np.asarray(feet)[cells.kind]
    places[in_feet, 1] /= 0.3048
    mixed = Cells(tuple(k._replace(altitude_unit="FT") if f else k for k, f in zip(cells.kinds, feet)),
                  cells.kind, places, cells.value, cells.flag)
    mine, full, _ = _assembled(freya, mixed, mixed)
    _assert_same(mine, full)
    assert mine["altitude"].attrs["units"] == "m" and mine.sizes["altitude"] == 1


# ---- statuses ---------------------------------------------------------------------------------------------------

def failing(folder: Path) -> Path:
    """A fake DATCOM failing by the card's XCG: 0.17 crashes, 0.18 hangs, 0.19 stops mid-output, 0.2 is rejected."""
    text = FREYA_OUT.read_text(encoding="latin-1")
    rejected, cut = folder / "rejected.out", folder / "cut.out"
    at = text.index("1          THE FOLLOWING IS A LIST")
    rejected.write_text(text[:at] + " ILLEGAL CONTROL CARD  ZORK\n" + text[at:], encoding="latin-1")
    cut.write_text(text[:len(text) // 2], encoding="latin-1")
    return fake(folder, "datcom", f"""case $(grep -o 'XCG=[0-9.]*' "$1") in
XCG=0.17) echo "Floating point exception" >&2; exit 3 ;;
XCG=0.18) sleep 30 ;;
XCG=0.19) cp "{cut}" output.dat ;;
XCG=0.2) cp "{rejected}" output.dat ;;
*) cp "{FREYA_OUT}" output.dat ;;
esac
""")


def test_every_point_s_status_and_message_is_in_the_dataset_and_its_files(tmp_path, freya):
    result = run_sweep(freya, {"SYNTHS.XCG": "0.16,0.17,0.18,0.19,0.2"}, datcom=failing(tmp_path), style="argument",
                       timeout=0.5, jobs=2)
    ds = result.dataset
    status = [STATUSES[code] for code in ds["status"].values]
    assert status == ["ok", "crashed", "timed_out", "unfinished", "rejected"]
    message = ds["message"].values
    assert message[0] == "" and "exit status 3" in message[1] and "Floating point exception" in message[1]
    assert "still running after 0.5 s" in message[2] and "END OF JOB" in message[3]
    assert "ILLEGAL CONTROL CARD ZORK" in message[4]
    assert ds["status"].attrs["flag_meanings"] == "ok rejected crashed timed_out unfinished"
    assert result.statuses == {"ok": 1, "rejected": 1, "crashed": 1, "timed_out": 1, "unfinished": 1}
    cm = ds["CM"].isel(config=0, mach=0, altitude=0, alpha=0).values
    assert np.isfinite(cm[[0, 4]]).all() and np.isnan(cm[[1, 2]]).all()  # a crash and a timeout print nothing
    assert (ds["CM_flag"].isel(SYNTHS_XCG=[1, 2]).values == 8).all()  # not computed
    read = xr.open_dataset(io.BytesIO(to_netcdf(ds)), engine="scipy")
    assert read["message"].values.tolist() == message.tolist() and read["status"].values.tolist() == [0, 2, 3, 4, 1]
    rows = list(csv.DictReader(io.StringIO(to_csv(ds))))
    assert [r["status"] for r in rows if r["SYNTHS_XCG"] == "0.17"] == ["crashed"]  # one row: nothing else
    assert {r["status"] for r in rows if r["SYNTHS_XCG"] == "0.16"} == {"ok"}


def parts_equal(a, b) -> bool:
    if a is None or b is None:
        return a is b
    return (a.kinds == b.kinds and a.block.dtype == b.block.dtype
            and np.array_equal(a.block, b.block) and np.array_equal(a.places, b.places, equal_nan=True)
            and np.array_equal(a.value, b.value, equal_nan=True)
            and a.flag.dtype == b.flag.dtype and np.array_equal(a.flag, b.flag))


def test_points_laid_out_alike_share_their_places_and_pickle_them_once():
    """Cells.sharing: a point laid out as the one before it takes that point's kinds, kind and places (the same
    objects, so a job's results pickle them once) and keeps its own values and flags; a point laid out otherwise
    (here one cell's alpha moved) keeps its own."""
    import pickle

    from datcomkit.output import read_out
    from datcomkit.sweep_data import Cells

    first = Cells.of(read_out(FREYA_OUT))
    second = Cells.of(read_out(FREYA_OUT))
    second = Cells(second.kinds, second.kind, second.places, second.value + 1.0, second.flag)
    shared = second.sharing(first)
    assert shared.places is first.places and shared.kind is first.kind and shared.kinds is first.kinds
    assert shared.value is second.value and shared.flag is second.flag
    assert first.sharing(None) is first
    moved = first.places.copy()
    moved[np.flatnonzero(~np.isnan(moved[:, 2]))[0], 2] += 0.5
    other = Cells(first.kinds, first.kind, moved, first.value, first.flag)
    assert other.sharing(first) is other
    alone = len(pickle.dumps([first, second]))
    assert len(pickle.dumps([first, shared])) < alone - first.places.nbytes  # the places once, not twice


def test_a_tables_cells_taken_at_once_are_those_of_its_blocks():
    """The sweep flattens a table over alpha or delta all columns at once (sweep_data._Part.of_printed): the
    same cells as the tidy blocks every export uses, over every included table of the samples and the corpus."""
    from datcomkit.output import Table, read_out
    from datcomkit.output.tidy import included, printed_blocks
    from datcomkit.sweep_data import _Part

    files = sorted(SAMPLES.glob("*.out")) + (sorted(CORPUS.rglob("*.out")) if CORPUS.is_dir() else [])
    tables = 0
    for path in files:
        try:
            output = read_out(path)
        except DatcomError:
            continue  # the corpus's damaged files: read by their own tests
        for case, page, printed in included(output):
            tables += isinstance(printed, Table)
            assert parts_equal(_Part.of_printed(case, page, printed), _Part.of(printed_blocks(case, page, printed))), \
                (path, printed.kind, printed.line)
    assert tables > (1000 if CORPUS.is_dir() else 25)  # the samples alone: 29


# ---- the cache ----------------------------------------------------------------------------------------------------

def test_a_rerun_runs_nothing_and_gives_the_same_dataset(tmp_path, freya):
    exe, log = counting(tmp_path)
    cache = tmp_path / "cache"
    vary = {"SYNTHS.XCG": "0.16,0.17,0.18", "WGPLNF.TWISTA": "-2,-1"}
    first = run_sweep(freya, vary, datcom=exe, cache=cache)
    assert runs(log) == 6 and (first.ran, first.cached) == (6, 0) and len(list(cache.glob("*.point"))) == 6
    again = run_sweep(freya, vary, datcom=exe, cache=cache, jobs=2)
    assert runs(log) == 6 and (again.ran, again.cached) == (0, 6)
    xr.testing.assert_identical(first.dataset, again.dataset)
    assert not list(cache.glob(".*"))  # no temporary file left


def test_the_cache_is_written_alike_by_this_process_its_pool_and_an_executors_workers(tmp_path, freya):
    """Here and in the sweep's own pool the worker writes each entry as it reads the point; an executor's workers
    send the outputs back and the sweep writes them: the same entries either way."""
    import json
    from concurrent.futures import ProcessPoolExecutor

    exe, log = counting(tmp_path)
    vary = {"SYNTHS.XCG": "0.16,0.17,0.18", "WGPLNF.TWISTA": "-2,-1"}

    def entries(folder: Path) -> dict[str, tuple[dict, bytes]]:
        out = {}
        for path in folder.glob("*.point"):
            head, output = path.read_bytes().split(b"\n", 1)
            header = json.loads(head)
            del header["seconds"]  # each run's own
            out[path.name] = (header, output)
        return out

    run_sweep(freya, vary, datcom=exe, cache=tmp_path / "here")
    run_sweep(freya, vary, datcom=exe, cache=tmp_path / "pool", jobs=2)
    with ProcessPoolExecutor(2) as pool:
        run_sweep(freya, vary, datcom=exe, cache=tmp_path / "executor", executor=pool)
    here = entries(tmp_path / "here")
    assert len(here) == 6 and runs(log) == 18
    assert entries(tmp_path / "pool") == here and entries(tmp_path / "executor") == here


def test_a_changed_card_or_executable_reruns_only_what_changed(tmp_path, freya):
    exe, log = counting(tmp_path)
    cache = tmp_path / "cache"
    run_sweep(freya, {"SYNTHS.XCG": "0.16,0.17,0.18", "WGPLNF.TWISTA": "-2,-1"}, datcom=exe, cache=cache)
    changed = run_sweep(freya, {"SYNTHS.XCG": "0.16,0.17,0.19", "WGPLNF.TWISTA": "-2,-1"}, datcom=exe, cache=cache)
    assert runs(log) == 8 and (changed.ran, changed.cached) == (2, 4)
    other = freya.model_copy(update={"cases": (freya.cases[0].model_copy(update={"caseid": "OTHER"}),
                                               *freya.cases[1:])})
    assert run_sweep(other, {"SYNTHS.XCG": "0.16"}, datcom=exe, cache=cache).ran == 1  # another card text
    exe.write_text(exe.read_text() + "# rebuilt\n")  # another program: other digest, every point again
    assert run_sweep(freya, {"SYNTHS.XCG": "0.16"}, datcom=exe, cache=cache).ran == 1 and runs(log) == 10


def test_an_interrupted_sweep_keeps_its_finished_points(tmp_path, freya):
    from datcomkit.sweep_run import CHUNK, job_ends

    exe, log = counting(tmp_path)
    cache = tmp_path / "cache"
    spec = {"SYNTHS.XCG": f"0.15:0.2:{2 * CHUNK + 5}"}
    first, _ = job_ends(2 * CHUNK + 5, 1)  # two jobs in this process

    def interrupt(done: int, total: int, cached: int) -> None:
        if done:  # the first job's points are done and cached
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(freya, spec, datcom=exe, cache=cache, progress=interrupt)
    assert runs(log) == first and len(list(cache.glob("*.point"))) == first
    resumed = run_sweep(freya, spec, datcom=exe, cache=cache)
    assert (resumed.ran, resumed.cached) == (2 * CHUNK + 5 - first, first) and runs(log) == 2 * CHUNK + 5


def test_a_sweep_is_cut_into_jobs_no_worker_waits_on():
    """Jobs of about CHUNK points, as many as a multiple of the pool's workers, none two points apart in size."""
    from datcomkit.sweep_run import CHUNK, job_ends

    for points, workers in itertools.product((1, 2, 3, 7, 16, 33, 100, 110, 1000), (1, 2, 3, 8)):
        ends = job_ends(points, workers)
        sizes = np.diff([0, *ends])
        assert ends[-1] == points and sizes.min() >= 1 and sizes.max() - sizes.min() <= 1, (points, workers)
        assert len(ends) % workers == 0 or len(ends) == points  # fewer points than workers: one each
        assert points < workers * CHUNK or abs(sizes.mean() - CHUNK) <= CHUNK / 2 + 1, (points, workers, sizes)
    assert np.diff([0, *job_ends(100, None)]).tolist() == [CHUNK] * 6 + [100 - 6 * CHUNK]  # an executor's


def test_a_timeout_is_run_again_with_a_longer_timeout_and_a_broken_entry_is_no_entry(tmp_path, freya):
    exe = failing(tmp_path)
    cache = tmp_path / "cache"
    vary = {"SYNTHS.XCG": "0.16,0.18"}
    assert run_sweep(freya, vary, datcom=exe, cache=cache, timeout=0.3).statuses["timed_out"] == 1
    assert run_sweep(freya, vary, datcom=exe, cache=cache, timeout=0.3).ran == 0
    assert run_sweep(freya, vary, datcom=exe, cache=cache, timeout=0.6).ran == 1  # longer: the hang again
    entry = next(cache.glob("*.point"))
    entry.write_text(entry.read_text()[:100])  # cut, as a full disk might leave a file written elsewhere
    assert run_sweep(freya, vary, datcom=exe, cache=cache, timeout=0.6).ran == 1


def test_an_entry_is_a_json_line_then_the_output_byte_for_byte_and_a_cut_one_runs_again(tmp_path, freya):
    import json

    exe, log = counting(tmp_path)
    cache = tmp_path / "cache"
    run_sweep(freya, {"SYNTHS.XCG": "0.16"}, datcom=exe, cache=cache)
    entry = next(cache.glob("*.point"))
    head, output = entry.read_bytes().split(b"\n", 1)
    header = json.loads(head)
    assert output == FREYA_OUT.read_bytes() and header["output_bytes"] == len(output)
    assert (header["format"], header["version"], header["status"]) == ("datcomkit sweep point", 2, "ok")
    assert header["card"] == datcomkit.write_card(card_at(freya, resolve([parse("SYNTHS.XCG=0.16")], freya), (0.16,)))
    entry.write_bytes(entry.read_bytes()[:-1])  # the output cut short by one byte: no entry
    assert run_sweep(freya, {"SYNTHS.XCG": "0.16"}, datcom=exe, cache=cache).ran == 1 and runs(log) == 2
    entry.write_bytes(entry.read_bytes().replace(b'"version": 2', b'"version": 1'))  # another format: no entry
    assert run_sweep(freya, {"SYNTHS.XCG": "0.16"}, datcom=exe, cache=cache).ran == 1 and runs(log) == 3


def test_the_cache_key_is_the_card_text_and_the_executable_digest():
    assert cache_key("card", "a" * 64) != cache_key("card", "b" * 64) != cache_key("card ", "b" * 64)
    assert len(cache_key("card", "a" * 64)) == 64


def test_no_executable_anywhere_stops_the_sweep_and_a_worker_names_its_host(freya, monkeypatch, tmp_path):
    from concurrent.futures import ProcessPoolExecutor

    monkeypatch.delenv("DATCOMKIT_DATCOM", raising=False)
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(RunError, match="^no DATCOM executable: none given"):
        run_sweep(freya, {"SYNTHS.XCG": "0.16"})
    with ProcessPoolExecutor(1) as pool, pytest.raises(RunError, match="^on worker host .*: no DATCOM executable"):
        run_sweep(freya, {"SYNTHS.XCG": "0.16"}, executor=pool)


# ---- the command line --------------------------------------------------------------------------------------

def test_the_command_line_writes_the_dataset_and_the_csv_and_resumes(tmp_path):
    exe, log = counting(tmp_path)
    out = tmp_path / "sweep"
    args = ["sweep", str(FREYA_CARD), "--vary", "SYNTHS.XCG=0.16:0.18:3", "--vary", "WGPLNF.TWISTA=-2,-1", "-o",
            str(out), "--datcom", str(exe), "--jobs", "2"]
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 0, result.output
    assert "6 points (6 ok): 6 run, 0 from the cache" in result.stdout
    # the fake prints freya.out for every card: the same margin, the neutral point moving with the CG
    assert "neutral point x_np 0.16542 to 0.18542 m (at alpha 0 deg), static margin 0.01379 to 0.01379" in \
        result.stdout
    assert "sweep: 6 points of" in result.stderr and "running 6 in 2 processes" in result.stderr
    assert "sweep: 6/6 points (100 %)" in result.stderr
    ds = xr.open_dataset(out / "sweep.nc", engine="scipy")
    assert ds["SYNTHS_XCG"].attrs["sweep_spec"] == "SYNTHS.XCG=0.16:0.18:3" and ds["SYNTHS_XCG"].attrs["units"] == "m"
    rows = list(csv.DictReader(io.StringIO((out / "sweep.csv").read_text())))
    assert list(rows[0])[:4] == ["SYNTHS_XCG", "WGPLNF_TWISTA", "status", "message"]
    again = CliRunner().invoke(main, args)
    assert "6 points (6 ok): 0 run, 6 from the cache" in again.stdout and runs(log) == 6
    plots = CliRunner().invoke(main, ["plot", str(out / "sweep.nc"), "-o", str(tmp_path / "png"), "--dpi", "30"])
    assert plots.exit_code == 0 and (tmp_path / "png" / "Cma_SYNTHS_XCG_config1.png").read_bytes()[:4] == b"\x89PNG"
    cm = CliRunner().invoke(main, ["plot", str(out / "sweep.nc"), "-o", str(tmp_path / "png"), "--dpi", "30",
                                   "--against", "WGPLNF_TWISTA", "--coefficient", "CM", "--alpha", "4"])
    assert cm.exit_code == 0 and "CM_WGPLNF_TWISTA_config1.png" in cm.output


@pytest.mark.parametrize("extra, code, words", [
    (["--vary", "SYNTHS.XCG=1:2"], 2, "--vary 'SYNTHS.XCG=1:2': a range is START:STOP:N"),
    (["--vary", "3:SYNTHS.XCG=1"], 1, "the card has 2 case(s)"),
    (["--vary", "SYNTHS.XCG=1", "--executor", "dask"], 2, "--executor dask needs --scheduler ADDRESS"),
    (["--vary", "SYNTHS.XCG=1", "--scheduler", "tcp://x:1"], 2, "--scheduler is for --executor dask"),
])
def test_the_command_line_refuses_bad_specs_and_options(tmp_path, extra, code, words):
    exe, _ = counting(tmp_path)
    result = CliRunner().invoke(main, ["sweep", str(FREYA_CARD), "-o", str(tmp_path / "o"), "--datcom", str(exe),
                                       *extra])
    assert result.exit_code == code and words in result.output


def test_the_command_line_refuses_an_output_and_a_plot_of_nothing(tmp_path):
    result = CliRunner().invoke(main, ["sweep", str(FREYA_OUT), "--vary", "SYNTHS.XCG=1", "-o", str(tmp_path)])
    assert result.exit_code == 1 and "a DATCOM output, not an input card" in result.output
    bad = CliRunner().invoke(main, ["plot", str(FREYA_OUT), "--coefficient", "Cma"])
    assert bad.exit_code == 2 and "are for a sweep's dataset (sweep.nc)" in bad.output


def test_the_summary_says_where_each_spec_was_set_and_the_first_failure_of_each_kind(tmp_path, freya):
    result = run_sweep(freya, {"SYNTHS.XCG": "0.16,0.17,0.18,0.19,0.2"}, datcom=failing(tmp_path), style="argument",
                       timeout=0.5, jobs=1)
    lines = result.lines()
    assert "SYNTHS.XCG: 5 values 0.16 to 0.2, set in case 1 (the case(s) whose own cards give $SYNTHS; SAVE " \
           "carries it on)" in lines
    crashed = next(line for line in lines if line.startswith("crashed:"))
    assert crashed.startswith("crashed: 1 point(s), the first at SYNTHS_XCG 0.17: exit status 3")
    assert any(line.startswith("timed out: 1 point(s), the first at SYNTHS_XCG 0.18: still running") for line in lines)


def test_the_first_of_each_distinct_row_is_found_as_over_every_row():
    """sweep_data._first of a 2-D array sorts only the rows where a run of equal rows starts: the same indices
    as np.unique over every row (NaN equal to NaN), on random arrays of few distinct values."""
    from datcomkit.sweep_data import _first

    rng = np.random.default_rng(17)
    for _ in range(300):
        rows = rng.integers(0, 3, size=(int(rng.integers(1, 60)), 3)).astype(float)
        rows[rng.random(rows.shape) < 0.1] = np.nan
        want = np.unique(np.where(np.isnan(rows), np.inf, rows), axis=0, return_index=True)[1]
        assert np.array_equal(_first(rows), want)
