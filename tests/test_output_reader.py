"""Reading DATCOM printed outputs: every corpus file, structure, echo, diagnostics, bad input."""

from __future__ import annotations

import math
import re

import pytest

from datcomkit import read_card
from datcomkit.errors import Severity
from datcomkit.output import Missing, OutputError, read_out, reads_out
from tests.conftest import CORPUS, SAMPLES, assert_as_validated, needs_corpus


def corpus_outputs():
    if not CORPUS.is_dir():
        return []
    return sorted(p for p in CORPUS.rglob("*") if p.is_file() and (p.suffix == ".out" or p.name == "for006.dat"))


OUTPUTS = corpus_outputs()
INDEX_BLOCKS = {  # INDEX.txt's block name -> the page title it counts
    "STATIC": "CHARACTERISTICS AT ANGLE OF ATTACK AND IN SIDESLIP",
    "DYN": "DYNAMIC DERIVATIVES",
    "HILIFT": "CHARACTERISTICS OF HIGH LIFT AND CONTROL DEVICES",
}


def index_counts() -> dict[str, dict[str, int]]:
    counts: dict[str, dict[str, int]] = {}
    for line in (CORPUS / "INDEX.txt").read_text().splitlines():
        parts = [part.strip() for part in line.split("|")]
        if len(parts) == 5 and parts[1].isdigit():
            counts[parts[0]] = {k: int(v) for k, v in re.findall(r"(\w+)=(\d+)", parts[4])}
    return counts


@needs_corpus
@pytest.mark.parametrize("path", OUTPUTS, ids=lambda p: str(p.relative_to(CORPUS)))
def test_every_corpus_output_reads(path):
    output = read_out(path)
    assert output.cases
    assert_as_validated(output)  # the columns the reader builds unvalidated are what validation makes
    for case in output.cases:
        for page in case.pages:
            for table in page.tables:
                n = len(table.index)
                assert all(len(column) == n for column in table.columns.values())
                # a missing cell is NaN with a reason, a number has no reason
                for column in [table.index, *table.columns.values()]:
                    for value, missing in zip(column.values, column.missing):
                        assert math.isnan(value) == (missing is not None), (column.name, value, missing)


@needs_corpus
def test_page_counts_agree_with_the_corpus_index():
    counts = index_counts()
    checked = 0
    for name, blocks in counts.items():
        path = CORPUS / name / f"{name}.out"
        if not path.is_file():
            continue
        output = read_out(path)
        for block, title in INDEX_BLOCKS.items():
            pages = sum(1 for case in output.cases for page in case.pages if page.title == title)
            assert pages == blocks.get(block, 0), (name, block)
        checked += 1
    assert checked >= 50


@needs_corpus
def test_the_echoed_cards_equal_the_card_file():
    """Where DATCOM echoes a card (every readable corpus card), the echo reads to the same cases."""
    compared = 0
    for folder in sorted(p for p in CORPUS.iterdir() if p.is_dir() and p.name != "published"):
        card_path, out_path = folder / f"{folder.name}.dcm", folder / f"{folder.name}.out"
        if folder.name in ("DR2_test_for005", "do328jet_for005"):  # unreadable cards (see card tests)
            continue
        card = read_card(card_path)
        echoed = tuple(c for c in (case.card() for case in read_out(out_path).cases) if c is not None)
        assert echoed == card.cases, folder.name
        compared += 1
    assert compared >= 55


@needs_corpus
@pytest.mark.parametrize(("case", "severity", "text"), [
    ("ASW-20_unmodified/ASW-20_unmodified.out", Severity.ERROR, "ILLEGAL CONTROL CARD"),
    ("Citation_simple_unmodified/Citation_simple_unmodified.out", Severity.ERROR, "THIS CASE NOT RUN"),
    ("do328jet_for005/do328jet_for005.out", Severity.ERROR, "EXECUTION TERMINATING DUE TO NAMELIST ERROR"),
    ("wing01/wing01.out", Severity.ERROR, "THIS CASE ABORTED FOR THE ABOVE REASON(S)"),
    ("SenecaII/SenecaII.out", Severity.WARNING, "LOOP = 1 AND NALT IS NOT EQUAL TO NMACH"),
    ("ASW-20/ASW-20.out", Severity.WARNING, "FLAP INBOARD SPAN"),
])
def test_datcom_diagnostics_are_kept(case, severity, text):
    output = read_out(CORPUS / case)
    found = [d for d in output.diagnostics if text in d.message]
    assert found and found[0].severity is severity and found[0].line is not None
    assert not any("CONERR - INPUT ERROR CHECKING" in d.message for d in output.diagnostics)


def test_sample_freya_output_structure():
    output = read_out(SAMPLES / "freya.out")
    assert [case.caseid for case in output.cases] == ["ELEVATOR ANALYSIS, CASE 1", "AILERON ANALYSIS, CASE 1"]
    first, second = output.cases
    assert (first.dim, first.deriv, first.scale) == ("M", "RAD", 1.0)
    assert [page.title for page in first.pages] == [
        "WING SECTION DEFINITION", "WING SECTION DEFINITION",
        "CHARACTERISTICS AT ANGLE OF ATTACK AND IN SIDESLIP", "DYNAMIC DERIVATIVES",
        "CONFIGURATION AUXILIARY AND PARTIAL OUTPUT", "CONFIGURATION AUXILIARY AND PARTIAL OUTPUT",
        "CHARACTERISTICS OF HIGH LIFT AND CONTROL DEVICES"]
    assert first.configurations == ["WING-BODY CONFIGURATION"]
    device = first.pages_titled("CHARACTERISTICS OF HIGH LIFT")[0]
    assert device.configuration == "WING PLAIN TRAILING-EDGE FLAP CONFIGURATION"
    assert {t.kind for t in device.tables} == {"symmetric"} and device.matrix("induced_drag") is not None
    aileron = second.pages_titled("CHARACTERISTICS OF HIGH LIFT")[0]
    assert aileron.table("roll") is not None and aileron.matrix("yawing") is not None
    assert second.card().namelists[0].name == "ASYFLP"


def test_missing_is_never_zero():
    static = read_out(SAMPLES / "freya.out").cases[0].tables("static")[0][1]
    cyb = static["CYB"]
    assert cyb.first_row_only and cyb.missing[1] is Missing.BLANK and math.isnan(cyb.values[1])
    broadcast = cyb.broadcast()
    assert broadcast.provenance == "first row" and broadcast.values == (cyb.values[0],) * len(cyb)
    dynamic = read_out(SAMPLES / "freya.out").cases[0].tables("dynamic")[0][1]
    assert dynamic["CLAD"].missing[0] is Missing.NDM and math.isnan(dynamic["CLAD"].values[0])


_RAW_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[EeDd]?[-+]\d+)?")


def raw_rows_agree(path) -> tuple[int, int]:
    """(table rows, matrix rows) of ``path`` checked against its raw text.

    Tables (static, dynamic, downwash, flap, trim): each table's rows are the lines
    holding numbers below its header, in order; the numbers printed on such a line
    (found by a plain regex, every number style of the corpus) must be the row's
    non-missing cells, in order and exactly.  Matrices (alpha x deflection): the
    deflections are the numbers after the header's "="; each row is ALPHA then the
    cells, DATCOM's 3.40E+38 fill printed where it has no value (read as missing).
    """
    from datcomkit.output.cells import FILL, to_float

    lines = path.read_bytes().decode("latin-1").replace("\r\n", "\n").split("\n")
    tables = matrices = 0
    for case in read_out(path).cases:
        for table in [t for p in case.pages for t in p.tables]:
            if table.kind not in ("static", "dynamic", "downwash", "symmetric", "trim"):
                continue
            columns = [table.index, *table.columns.values()]
            j = table.line  # the line after the header (0-based index)
            for i in range(len(table.index)):
                while not _RAW_NUMBER.search(lines[j][1:]):
                    j += 1
                printed = [to_float(x) for x in _RAW_NUMBER.findall(lines[j][1:])]
                read = [c.values[i] for c in columns if c.missing[i] is None]
                assert printed == read, f"{path.name}:{j + 1}: printed {printed}, read {read}"
                tables += 1
                j += 1
        for matrix in [m for p in case.pages for m in p.matrices]:
            header = lines[matrix.line - 1]
            assert [to_float(x) for x in _RAW_NUMBER.findall(header.split("=", 1)[1])] == list(matrix.columns.values)
            j = matrix.line
            for i in range(len(matrix.rows)):
                while not _RAW_NUMBER.search(lines[j][1:]) or lines[j][1:].strip().startswith("ALPHA"):
                    j += 1
                printed = [v for v in map(to_float, _RAW_NUMBER.findall(lines[j][1:])) if abs(v) < FILL]
                read = [matrix.rows.values[i]] + [v for v, m in zip(matrix.values[i], matrix.missing[i]) if m is None]
                assert printed == read, f"{path.name}:{j + 1}: printed {printed}, read {read}"
                matrices += 1
                j += 1
    return tables, matrices


def test_every_number_of_the_sample_tables_is_read_as_printed():
    tables, matrices = raw_rows_agree(SAMPLES / "freya.out")
    assert tables == 48  # case 1: static 13, dynamic 13, flap 9; case 2: static 13
    assert matrices == 26  # D(CDI) and the aileron CN, 13 alphas each


@needs_corpus
def test_every_number_of_every_corpus_table_row_is_read_as_printed():
    counts = [raw_rows_agree(path) for path in OUTPUTS]
    assert sum(tables for tables, _ in counts) == 22941
    assert sum(matrices for _, matrices in counts) == 2372


def test_output_serialises_to_json():
    output = read_out(SAMPLES / "ux6.out")
    text = output.model_dump_json()
    assert '"CMQ"' in text and "NaN" in text  # CMQ prints NaN in this build


# ---- bad input -------------------------------------------------------------------------

FREYA = (SAMPLES / "freya.out").read_text()
LINES = FREYA.split("\n")


@pytest.mark.parametrize(("text", "line", "message"), [
    ("", 1, "not a DATCOM printed output"),
    ("garbage\nmore garbage\n", 1, "not a DATCOM printed output"),
    ("\x00\xff\xfe\x80\n", 1, "not a DATCOM printed output"),
    ("\n".join(LINES[:190]) + "\n", 190, "the static table has 3 of the case's 13 angles of attack and the "
                                         "file ends there: it is cut"),
    # line 189 is the ALPHA=0.0 row of the first static table (ALPHA -0.2 is on line 188)
    ("\n".join(LINES[:188] + LINES[189:]) + "\n", 189, "the static table's row 2 is ALPHA=1 but the case's "
                                                       "schedule has 0.0 there: a row is missing"),
    # cut after the NUMBER line of the first static page's conditions (MACH ... names on line 181)
    ("\n".join(LINES[:182]) + "\n", 181, "flight-condition block cut short"),
    # a line between the FLIGHT CONDITIONS rule (line 180) and the names line below it
    ("\n".join(LINES[:180] + [" stray text"] + LINES[180:]) + "\n", 181, "flight-condition header cut"),
])
def test_bad_input_raises_output_error_with_position(text, line, message):
    with pytest.raises(OutputError) as caught:
        reads_out(text, source="bad.out")
    error = caught.value
    assert (error.line, error.column) == (line, 1), str(error)
    assert message in error.message
    assert str(error).startswith(f"bad.out:{line}:1: ")


def test_a_file_cut_between_pages_reads_with_a_warning():
    output = reads_out("\n".join(LINES[:240]) + "\n", source="cut.out")
    assert output.cases[0].tables("static")
    assert any("END OF JOB" in d.message and d.severity is Severity.WARNING for d in output.diagnostics)


def test_crlf_and_lf_read_the_same():
    assert reads_out(FREYA.replace("\n", "\r\n")) == reads_out(FREYA)


@pytest.mark.parametrize(("group", "kept"), [
    (" $FLTCON NMACH=1.0, MACH(1)=.04, NALT=1., ALT(1)=150., NALPHA=13.0,\n"
     "    ALSCHD(1)=-0.2,0.0,1.0,2.0,4.0,6.0,8.0,10.0,12.0,14.0,16.0,18.0,20.0$",
     " $FLTCON NALPHA=13.0,\n    ALSCHD(1)=-0.2,0.0,1.0,2.0,4.0,6.0,8.0,10.0,12.0,14.0,16.0,18.0,20.0$"),
    # ark_for005 gives the schedule under ALSCHD's synonym ALPHA, with a trailing comma
    (" $FLTCON NMACH=1.0,MACH(1)=.1,ALT(1)=0.,NALPHA=13.0,\n   ALPHA(1)=-2.,0.,2.,5.,$",
     " $FLTCON NALPHA=13.0,\n    ALPHA(1)=-2.,0.,2.,5.$"),
    (" $FLTCON NALPHA=3.,ALSCHD(1)=3*2.0$", " $FLTCON NALPHA=3.,\n    ALSCHD(1)=3*2.0$"),  # a repeat
    (" $FLTCON WT=5.5701$", ""),  # nothing of the schedule: not read at all
])
def test_the_schedule_is_read_from_its_own_assignments(group, kept):
    from datcomkit.output.schedule import schedule_group

    assert schedule_group(group) == kept
    if kept:
        fltcon = read_card_text(kept).cases[0].namelists[0]
        assert fltcon.NALPHA is not None and fltcon.ALSCHD


def read_card_text(text: str):
    from datcomkit.card import reads_card

    return reads_card(text + "\n")


@pytest.mark.parametrize("enabled", [True, False])
def test_reading_leaves_the_garbage_collector_as_it_was(enabled):
    import gc

    was = gc.isenabled()
    try:
        (gc.enable if enabled else gc.disable)()
        reads_out(FREYA)
        assert gc.isenabled() is enabled
        with pytest.raises(OutputError):
            reads_out("garbage\n")
        assert gc.isenabled() is enabled
    finally:
        (gc.enable if was else gc.disable)()


@needs_corpus
def test_auxiliary_tables_name_their_header_line_on_pages_printed_again():
    """A page printed again (each case of a SAVE chain) is read once; its tables still name their own lines."""
    path = CORPUS / "published" / "CessnaCitationIIModel550" / "Citation.out"
    lines = path.read_bytes().decode("latin-1").replace("\r\n", "\n").split("\n")
    tables = [table for case in read_out(path).cases for page in case.pages for table in page.tables
              if table.kind == "auxiliary"]
    assert len(tables) == 30 and len({table.line for table in tables}) == 30
    assert len({tuple(table.index.values) + tuple(table.columns) for table in tables}) < 30  # repeats
    for table in tables:
        assert lines[table.line - 1].split()[:1] == ["ALPHA"], f"{path.name}:{table.line}"


def test_a_matrix_row_is_read_after_its_carriage_control():
    """Column 1 is carriage control, never a cell: a row printed double-spaced ('0') reads as one printed single."""
    lines = FREYA.split("\n")
    row = next(i for i, line in enumerate(lines) if line.startswith("     0.0        3.68E-03"))
    lines[row] = "0" + lines[row][1:]
    spaced = reads_out("\n".join(lines)).cases[0].matrices("induced_drag")[0][1]
    plain = reads_out(FREYA).cases[0].matrices("induced_drag")[0][1]
    assert spaced.rows == plain.rows and spaced.values == plain.values


class _Forgetful(dict):
    """A dict that keeps nothing: every lookup of a cache misses."""

    def __setitem__(self, key, value) -> None:
        pass


def read_without_caches(text: str, source: str):
    """``reads_out(text, source)`` with every per-file cache of the reader forgetting what it is given."""
    from datcomkit.output.reader import OutputBuilder, normalized, parse_output_text

    text = normalized(text)
    builder = OutputBuilder(text, source)
    for name in OutputBuilder.CACHES:
        assert isinstance(getattr(builder, name), dict)
        setattr(builder, name, _Forgetful())
    return builder.build(parse_output_text(text))


@pytest.mark.parametrize("name", ["freya.out", "ux6.out"])
def test_the_samples_read_to_models_as_validation_makes_them(name):
    assert_as_validated(read_out(SAMPLES / name))


@pytest.mark.parametrize(("fields", "wrong"), [
    ({"values": [0.1, 0.2]}, "a list where validation makes a tuple"),
    ({"values": (1, 0.2)}, "values[0]: a int where validation makes a float"),
    ({"missing": (None, "blank")}, "missing[1]: a str where validation makes a Missing"),
])
@pytest.mark.filterwarnings("ignore:Pydantic serializer warnings")  # the dump of a wrong type warns too
def test_a_model_built_unvalidated_with_a_wrong_type_is_caught(fields, wrong):
    from datcomkit.output import Column, Table

    column = Column.trusted(**({"name": "CL", "unit": "-", "values": (0.1, math.nan),
                                "missing": (None, Missing.BLANK), "first_row_only": False,
                                "provenance": "printed"} | fields))
    index = Column(name="ALPHA", unit="deg", values=(0.0, 2.0), missing=(None, None))
    with pytest.raises(AssertionError, match=re.escape(wrong)):
        assert_as_validated(Table(kind="static", index=index, columns={"CL": column}, line=1))


def test_models_built_unvalidated_share_no_change_of_their_fields_set():
    from datcomkit.output import Column

    fields = {"name": "CL", "unit": "-", "values": (0.1,), "missing": (None,), "first_row_only": False,
              "provenance": "printed"}
    one, other = Column.trusted(**fields), Column.trusted(**fields)
    assert one.model_fields_set == set(Column.model_fields)
    copied = one.model_copy(update={"unit": "deg"})
    copied.model_fields_set.add("not a field")  # a copy's own set: the originals' stays as it was
    assert other.model_fields_set == one.model_fields_set == set(Column.model_fields)
    with pytest.raises(ValueError):
        one.unit = "deg"  # frozen: an instance never changes itself


@pytest.mark.parametrize("path", [SAMPLES / "freya.out", SAMPLES / "ux6.out",
                                  *(p for p in OUTPUTS if "Citation" in p.name or "own_transport" in p.name)],
                         ids=lambda p: p.name if p.is_relative_to(SAMPLES) else str(p.relative_to(CORPUS)))
def test_the_per_file_caches_never_change_what_is_read(path):
    text = path.read_bytes().decode("latin-1").replace("\r\n", "\n")
    assert read_without_caches(text, path.name).model_dump_json() == reads_out(text, path.name).model_dump_json()
