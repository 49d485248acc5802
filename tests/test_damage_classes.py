"""One regression test per class of damage of issue 15, each built from the smallest input that shows it.

Each damage is made to ``samples/freya.out`` (or a card, an airframe file) by a few edits of its
text; the oracle is the promise: refused with an ``OutputError`` (a ``DatcomError``) naming the
line, or flagged with a diagnostic, or read exactly as printed where it is printed.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

import datcomkit
from datcomkit.output import Missing, OutputError, reads_out
from tests.conftest import SAMPLES

FREYA = (SAMPLES / "freya.out").read_text()
LINES = FREYA.split("\n")


def _line_index(text: str, start: int = 0) -> int:
    """The 0-based index of the first line from ``start`` that starts with ``text`` (stripped of blanks)."""
    return next(i for i in range(start, len(LINES)) if LINES[i].strip().startswith(text))


def _without(index: int) -> str:
    return "\n".join(LINES[:index] + LINES[index + 1:])


def _replaced(index: int, line: str) -> str:
    return "\n".join(LINES[:index] + [line] + LINES[index + 1:])


# ---- 1. rows dropped without a word ------------------------------------------------------------

STATIC_HEADER = _line_index("0 ALPHA     CD       CL       CM")
STATIC_LAST = _line_index("20.0", STATIC_HEADER)  # the 20 deg row of the first static table
DYNAMIC_HEADER = next(i for i, line in enumerate(LINES) if "ALPHA       CLQ" in line)
DYNAMIC_LAST = _line_index("20.00", DYNAMIC_HEADER)
SYMMETRIC_HEADER = next(i for i, line in enumerate(LINES) if "DELTA     D(CL)     D(CM)" in line)
SYMMETRIC_ROW = _line_index("-9.0", SYMMETRIC_HEADER)
ROLL_HEADER = next(i for i, line in enumerate(LINES) if "DELTAL          DELTAR          (CL)ROLL" in line)
ROLL_ROW = _line_index("-9.0", ROLL_HEADER)


@pytest.mark.parametrize(("index", "message"), [
    (STATIC_LAST, r"freya.out:%d:1: the static table has 12 of the case's 13 angles of attack, and the page does "
                  r"not say why DATCOM stopped \(no 'ANALYSIS TERMINATED' line\): a row is missing"),
    (DYNAMIC_LAST, r"freya.out:%d:1: the dynamic table has 12 of the case's 13 angles of attack"),
    (SYMMETRIC_ROW, r"freya.out:\d+:1: the symmetric table has 8 of the \$SYMFLP's 9 deflections \(NDELTA\)"),
    (ROLL_ROW, r"freya.out:\d+:1: the roll table has 8 of the \$ASYFLP's 9 deflections \(NDELTA\)"),
], ids=["static", "dynamic", "flap", "aileron"])
def test_a_dropped_row_is_refused_with_its_line(index, message):
    with pytest.raises(OutputError, match=message.replace("%d", str(index))):  # the row before it: the last
        reads_out(_without(index), source="freya.out")


def test_a_table_datcom_says_it_stopped_is_read_as_printed_with_the_reason():
    """DATCOM prints "ANALYSIS TERMINATED AT ALPHA= ..." when a method stops early (ex3.out): then the short
    table is what DATCOM computed, read as printed, and the line is a diagnostic."""
    at = STATIC_LAST  # in place of the 20 deg row, as ex3.out prints it after its last row
    lines = LINES[:at] + ["0ANALYSIS TERMINATED AT ALPHA= 18.0 BECAUSE LEADING EDGE SHOCK IS DETACHED."] \
        + LINES[at + 1:]
    output = reads_out("\n".join(lines), source="freya.out")
    page, table = output.cases[0].tables("static")[0]
    assert len(table.index.values) == 12 and table.index.values[-1] == 18.0
    assert any("ANALYSIS TERMINATED AT ALPHA= 18.0" in d.message and d.line == at + 1 for d in output.diagnostics)


def test_a_stopped_table_must_end_where_datcom_says_it_stopped():
    """Found by the fuzzer in ex3.out: its last row (8.0, where DATCOM says it stopped) deleted was read."""
    lines = LINES[:STATIC_LAST - 1] + ["0ANALYSIS TERMINATED AT ALPHA= 20.0 BECAUSE LEADING EDGE SHOCK IS DETACHED."] \
        + LINES[STATIC_LAST + 1:]   # the 18 and 20 deg rows gone: the table ends at 16
    with pytest.raises(OutputError, match=r"the static table ends at ALPHA=16, but the page says DATCOM stopped at "
                                          r"ALPHA=20: a row is missing"):
        reads_out("\n".join(lines), source="freya.out")


def test_a_flap_row_out_of_the_cards_deflections_is_refused():
    row = LINES[SYMMETRIC_ROW]
    garbled = row.replace("-9.0", "-8.0", 1)
    with pytest.raises(OutputError, match=r"the symmetric table's deflection 2 is -8 but the \$SYMFLP has -9 there"):
        reads_out(_replaced(SYMMETRIC_ROW, garbled), source="freya.out")


# ---- 2. a blank cell in a matrix stays where it is ----------------------------------------------

CN_HEADER = next(i for i, line in enumerate(LINES) if line.startswith("0(DELTAL-DELTAR)="))
CN_FIRST = _line_index("-0.2", CN_HEADER)


def test_a_blank_matrix_cell_is_missing_at_its_column_and_the_rest_stay():
    row = LINES[CN_FIRST]
    cell = "-2.455E-04"
    at = row.index(cell)
    blanked = row[:at] + " " * len(cell) + row[at + len(cell):]   # the cell under DELTAL-DELTAR = -24
    output = reads_out(_replaced(CN_FIRST, blanked), source="freya.out")
    (_, matrix), = [m for m in output.cases[1].matrices("yawing")][:1]
    values, missing = matrix.values[0], matrix.missing[0]
    assert math.isnan(values[0]) and missing[0] is Missing.BLANK
    assert values[1] == -1.853e-04 and values[2] == -1.235e-04   # under -18 and -12, as printed
    assert missing[1:] == (None,) * 8


def test_ndm_as_a_matrix_row_label_is_refused():
    row = LINES[CN_FIRST]
    with pytest.raises(OutputError, match=r"the CN matrix's row 1 has NDM where its ALPHA should be"):
        reads_out(_replaced(CN_FIRST, row.replace("  -0.2", "   NDM", 1)), source="freya.out")


def test_the_compiled_model_never_sees_an_edge_value_for_a_dropped_row():
    """The damage of the issue: without its 20 deg row Freya's CL at 20 deg was 0.994 (the 18 deg value)."""
    with pytest.raises(datcomkit.DatcomError):
        datcomkit.compile(reads_out(_without(STATIC_LAST), source="freya.out"))


# ---- 3. every failure is a DatcomError; a batch goes on --------------------------------------------

@pytest.mark.parametrize(("old", "new", "message"), [
    ("0 INPUT DIMENSIONS ARE IN M , SCALE FACTOR IS 1.0000", "0 INPUT DIMENSIONS ARE IN T, SCALE FACTOR IS+",
     r"freya.out:\d+:1: expected 'INPUT DIMENSIONS ARE IN <FT\|IN\|M\|CM> , SCALE FACTOR IS <a positive number>'"),
    ("0 INPUT DIMENSIONS ARE IN M , SCALE FACTOR IS 1.0000", "0 INPUT DIMENSIONS ARE IN M , SCALE FACTOR IS 3.400+038",
     r"SCALE FACTOR IS <a positive number>', found 'INPUT DIMENSIONS ARE IN M , SCALE FACTOR IS 3.400\+038'"),
])
def test_a_damaged_dimension_line_is_an_output_error(old, new, message):
    with pytest.raises(OutputError, match=message):
        reads_out(FREYA.replace(old, new, 1), source="freya.out")


@pytest.mark.parametrize("slope", ["-.", "0.0971E+", "+"])
def test_a_damaged_section_slope_is_not_read_as_a_number(slope):
    """``LIFT-CURVE-SLOPE = -.`` is no number: the section slope table leaves that Mach out, nothing raises
    outside the family, and no prefix of the damaged word (0.0971 of 0.0971E+) is taken for it."""
    text = FREYA.replace("LIFT-CURVE-SLOPE =   0.09836", f"LIFT-CURVE-SLOPE =   {slope}", 1)
    output = reads_out(text, source="freya.out")
    values = [page.values.get("LIFT-CURVE-SLOPE") for case in output.cases for page in case.pages]
    assert 0.0971 not in values


def test_a_real_beyond_datcoms_range_on_a_card_is_a_card_error():
    with pytest.raises(datcomkit.CardError, match=r"x.dcm:1:\d+: NMACH=1E999 is beyond DATCOM's REAL range"):
        datcomkit.reads_card(" $FLTCON NMACH=1E999, MACH(1)=.04$\nNEXT CASE\n", source="x.dcm")


def test_an_airframe_file_that_is_not_utf8_or_nested_too_deeply_is_an_airframe_error(tmp_path):
    from datcomkit.derive.airframe import AirframeError, load_airframe, loads_airframe

    path = tmp_path / "latin.toml"
    path.write_bytes(b'name = "\xff"\n')
    with pytest.raises(AirframeError, match="latin.toml: not UTF-8 text"):
        load_airframe(path)
    with pytest.raises(AirframeError, match="nested too deeply"):
        loads_airframe("a = " + "[" * 100_000 + "]" * 100_000)


def test_an_unexpected_exception_fails_that_input_and_the_batch_goes_on(tmp_path, monkeypatch):
    from datcomkit import convert

    def broken(*args, **kwargs):
        raise ZeroDivisionError("a planted bug")

    monkeypatch.setattr("datcomkit.aero.compiler.compile_model", broken)
    result = convert.convert_one(str(SAMPLES / "freya.out"), ["python"], None, {})
    assert result.files == {} and "internal error: ZeroDivisionError: a planted bug (a bug of datcomkit's" in \
        result.error and result.error.startswith(str(SAMPLES / "freya.out"))


# ---- 4. non-finite numbers are missing, never values ---------------------------------------------

@pytest.mark.parametrize(("printed", "why"), [("1.0D+999", Missing.INFINITE), ("3.40D+38", Missing.UNDEFINED),
                                              ("3.400+038", Missing.UNDEFINED)])
def test_an_old_style_infinity_or_fill_value_is_a_missing_cell(printed, why):
    index = SYMMETRIC_ROW
    row = LINES[index]   # "  -9.0  -0.117 ..." with NDM later in the row: decoded cell by cell
    cell = row.split()[1]
    damaged = row.replace(cell, printed.rjust(len(cell)), 1)
    output = reads_out(_replaced(index, damaged), source="freya.out")
    _, table = output.cases[0].tables("symmetric")[0]
    assert math.isnan(table["D(CL)"].values[1]) and table["D(CL)"].missing[1] is why


# ---- 5. a run DATCOM did not finish is told --------------------------------------------------------

# before the second case's card list: the first case's pages whole, the aileron case and END OF JOB gone
CUT = "\n".join(LINES[:[i for i, line in enumerate(LINES) if "LIST OF ALL INPUT CARDS FOR THIS CASE" in line][1]])


def test_a_file_cut_between_pages_is_told_in_the_api_and_refused_by_convert(tmp_path):
    from click.testing import CliRunner

    from datcomkit.cli import main

    output = reads_out(CUT, source="cut.out")
    assert not output.finished and any("END OF JOB" in d.message for d in output.diagnostics)
    model = datcomkit.compile(output)
    assert model.warnings and "did not finish or the file is cut" in model.warnings[0]
    assert any(line.startswith("WARNING: the output ends without") for line in
               datcomkit.emit(model, "python")["cut_aero.py"].splitlines()[:6])
    path = tmp_path / "cut.out"
    path.write_text(CUT)
    refused = CliRunner().invoke(main, ["convert", str(path), "-o", str(tmp_path / "m")])
    assert refused.exit_code == 1 and "not converted: the output ends without DATCOM's '1 END OF JOB.'" in \
        refused.output and not (tmp_path / "m").exists()
    kept = CliRunner().invoke(main, ["convert", str(path), "--partial", "--to", "py", "-o", str(tmp_path / "m")])
    assert kept.exit_code == 0 and "WARNING: the output ends without" in kept.output


# ---- 6. a page printed twice with other numbers -----------------------------------------------------

def test_a_free_air_page_printed_twice_with_other_numbers_is_refused():
    start = next(i for i, line in enumerate(LINES) if "AUTOMATED STABILITY" in line and i > STATIC_HEADER - 20)
    end = next(i for i in range(STATIC_HEADER, len(LINES)) if "AUTOMATED STABILITY" in LINES[i])
    page = LINES[start:end]
    again = [line.replace("   -0.021 ", "    0.931 ", 1) if line.strip().startswith("0.0 ") else line
             for line in page]
    text = "\n".join(LINES[:end] + again + LINES[end:])
    with pytest.raises(OutputError, match=rf"the page at line {end + 1} repeats the page at line {start + 1} \(the "
                                          "same title, configuration and flight condition\\) with other numbers"):
        reads_out(text, source="freya.out")
    same = "\n".join(LINES[:end] + page + LINES[end:])   # printed twice as it was: one page
    assert reads_out(same, source="freya.out").cases[0].at("CL", alpha=0.0) == -0.021


# ---- 7. a target folder is replaced whole -------------------------------------------------------------

def test_a_failed_write_leaves_the_previous_folder_and_no_debris(tmp_path, monkeypatch):
    from datcomkit.cli_files import replace_folder

    folder = tmp_path / "freya" / "python"
    replace_folder(folder, {"freya_aero.py": "good = 1\n"})
    calls = {"n": 0}
    real = type(folder).write_text

    def failing(self, text, *args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 2:
            raise OSError(28, "No space left on device")
        return real(self, text, *args, **kwargs)

    monkeypatch.setattr(type(folder), "write_text", failing)
    with pytest.raises(OSError, match="No space left"):
        replace_folder(folder, {"freya_aero.py": "new = 1\n", "other.py": "x\n"})
    monkeypatch.undo()
    assert (folder / "freya_aero.py").read_text() == "good = 1\n" and sorted(p.name for p in folder.iterdir()) == \
        ["freya_aero.py"]
    assert sorted(p.name for p in folder.parent.iterdir()) == ["python"]   # no staging folder left behind


def test_two_runs_into_one_folder_leave_one_runs_files(tmp_path):
    import threading

    from datcomkit.cli_files import replace_folder

    folder = tmp_path / "m" / "c"

    def run(tag):
        for _ in range(30):
            replace_folder(folder, {f"{tag}_{i}.c": tag for i in range(5)})

    threads = [threading.Thread(target=run, args=(tag,)) for tag in ("a", "b")]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    names = sorted(p.name for p in folder.iterdir())
    assert names in ([f"a_{i}.c" for i in range(5)], [f"b_{i}.c" for i in range(5)])
    assert sorted(p.name for p in folder.parent.iterdir()) == ["c"]


# ---- 11. names from the user's files --------------------------------------------------------------

@pytest.mark.parametrize(("name", "expected"), [("1abc", "aircraft_1abc"), ("_x", "x"), ("Freya", "Freya"),
                                                ("a" * 240, "a" * 39 + "_")])
def test_identifiers_start_with_a_letter_and_stay_short(name, expected):
    from datcomkit.targets.base import IDENTIFIER_LENGTH, identifier

    made = identifier(name)
    assert made.startswith(expected) and made[0].isalpha() and len(made) <= IDENTIFIER_LENGTH


def test_hostile_and_long_input_names_give_safe_whole_folders(tmp_path):
    from click.testing import CliRunner

    from datcomkit.cli import main

    folder = tmp_path / "in"
    folder.mkdir()
    for stem in ("1abc", "x" * 240, "a$(touch pwned)`id`\nb"):
        (folder / f"{stem}.out").write_text(FREYA)
    result = CliRunner().invoke(main, ["convert", str(folder), "-o", str(tmp_path / "out"), "--to", "all"])
    assert result.exit_code == 0, result.output
    made = sorted(p.name for p in (tmp_path / "out").iterdir())
    assert all(set(name) <= set("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") for name in made)
    assert len(made) == 3 and all(len(name) <= 96 for name in made)
    expected = sum(len(datcomkit.emit(datcomkit.compile(folder / "1abc.out"), target))
                   for target in ("python", "c", "jsbsim", "statespace"))
    for name in made:   # every input's files, whole
        assert len([p for p in (tmp_path / "out" / name).rglob("*") if p.is_file()]) == expected == 16
    assert (tmp_path / "out" / "1abc" / "statespace" / "aircraft_1abc_statespace.m").is_file()


# ---- 8. Ctrl-C stops a parallel batch ------------------------------------------------------------------

def test_ctrl_c_stops_a_parallel_convert(tmp_path):
    """The parent terminates its workers on Ctrl-C (they ignore it): it ends within seconds, exit 1, every
    time; the earlier pool could wait for ever in its shutdown (3 of 40 trials)."""
    import shutil
    import signal
    import subprocess
    import sys
    import time

    folder = tmp_path / "many"
    folder.mkdir()
    for i in range(60):
        shutil.copy(SAMPLES / "own_transport_ft.out", folder / f"t{i}.out")
    for delay in (0.6, 1.0, 1.4):
        child = subprocess.Popen([sys.executable, "-m", "datcomkit", "convert", str(folder), "-o",
                                  str(tmp_path / "out"), "--jobs", "2"], stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL)
        time.sleep(delay)
        child.send_signal(signal.SIGINT)
        try:
            code = child.wait(timeout=30)
        except subprocess.TimeoutExpired:
            child.kill()
            child.wait()
            pytest.fail(f"convert --jobs 2 did not stop within 30 s of Ctrl-C (sent after {delay} s)")
        # 1: stopped by Ctrl-C (click's "Aborted!"); -SIGINT: interrupted while still starting up (Python ends
        # itself by the signal then); 0 only when it had finished before the signal came
        assert code in (0, 1, -signal.SIGINT)


# ---- 9. a stated size limit ------------------------------------------------------------------------------

@pytest.mark.parametrize("command", [["check"], ["show"], ["query", "CL", "--alpha", "1"], ["convert", "--to", "py"]])
def test_an_endless_input_is_refused_after_the_limit(command, tmp_path):
    """/dev/zero never ends: each command reads at most the stated 16 MiB and refuses it, exit 1, no traceback."""
    import subprocess
    import sys

    argv = [sys.executable, "-m", "datcomkit", command[0], "/dev/zero", *command[1:]]
    if command[0] == "convert":
        argv += ["-o", str(tmp_path)]
    done = subprocess.run(argv, capture_output=True, text=True, timeout=60)
    assert done.returncode == 1 and "Traceback" not in done.stderr
    # convert asks first what kind of file it is (its first 20 kB): no DATCOM landmark
    assert ("is more than 16 MiB" if command[0] != "convert" else "not a DATCOM output") in done.stderr


def test_a_large_text_is_refused_before_it_is_parsed():
    from datcomkit.sizes import MAX_INPUT_BYTES, InputTooLarge

    header = FREYA[:FREYA.index("   -0.2    0.048")]
    rows = "   -0.2    0.048   -0.032    0.0009  -0.032    0.048   -0.029\n" * (MAX_INPUT_BYTES // 60)
    with pytest.raises(InputTooLarge, match="big.out: the text is more than 16 MiB"):
        reads_out(header + rows, source="big.out")


# ---- 10. caches that hold code come only from the user's own folder --------------------------------

@pytest.mark.parametrize("mode", [0o777, 0o775])
def test_a_cache_folder_others_can_write_is_not_used(tmp_path, monkeypatch, mode):
    from datcomkit import resources

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    (tmp_path / "datcomkit").mkdir(mode=0o700)
    assert resources.cache_folder() == tmp_path / "datcomkit"
    (tmp_path / "datcomkit").chmod(mode)
    assert resources.cache_folder() is None


def test_a_cache_folder_that_is_a_link_is_not_used(tmp_path, monkeypatch):
    from datcomkit import resources

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir(mode=0o700)
    (tmp_path / "cache").mkdir()
    (tmp_path / "cache" / "datcomkit").symlink_to(elsewhere)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    assert resources.cache_folder() is None


def test_a_new_cache_folder_is_the_users_alone(tmp_path, monkeypatch):
    from datcomkit import resources

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "fresh"))
    folder = resources.cache_folder()
    assert folder is not None and folder.stat().st_mode & 0o077 == 0


# ---- 12. absurd airframe values ----------------------------------------------------------------------

@pytest.mark.parametrize(("line", "message"), [
    ("airspeed_m_s = 1e6", "airspeed_m_s 1e\\+06 is faster than 12 km/s"),
    ("airspeed_m_s = 13.59\nmach = 50.0", "mach 50.0 is above 40"),
    ("airspeed_m_s = 13.59\ndensity_kg_m3 = 1e-300", "density_kg_m3 1e-300 is no air an aircraft flies in"),
    ("airspeed_m_s = 13.59\ngamma_deg = 120.0", "gamma 120 deg is past 90 deg"),
])
def test_a_physically_impossible_flight_condition_is_refused(line, message):
    from datcomkit.derive.airframe import AirframeError, loads_airframe

    text = (SAMPLES / "freya.toml").read_text().replace("airspeed_m_s = 13.59", line)
    with pytest.raises(AirframeError, match="bad.toml: invalid airframe: flight: Value error, " + message):
        loads_airframe(text, source="bad.toml")


def test_a_flight_off_the_mach_numbers_datcom_computed_is_warned():
    from datcomkit.derive.airframe import loads_airframe

    text = (SAMPLES / "freya.toml").read_text().replace("airspeed_m_s = 13.59", "airspeed_m_s = 40.0") \
        + "\n[propulsion]\nthrust_max_N = 50\n"
    lin = datcomkit.linearize(SAMPLES / "freya.out", loads_airframe(text))
    assert lin.point.warnings == ("the flight is at Mach 0.118, but DATCOM computed the tables at Mach 0.04: the "
                                  "model holds their edge values there (run DATCOM at this Mach number)",)
    assert any(line.startswith("  WARNING: the flight is at Mach 0.118") for line in lin.lines())
    assert datcomkit.trim(SAMPLES / "freya.out", SAMPLES / "freya.toml").warnings == ()


# ---- 13. every file of a batch is accounted for; the batch acceptance ------------------------------------

def test_empty_binary_and_cut_outputs_in_a_folder_are_listed_failures(tmp_path):
    from click.testing import CliRunner

    from datcomkit.cli import main

    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "good.out").write_text(FREYA)
    (folder / "empty.out").write_text("")
    (folder / "binary.out").write_bytes(bytes(range(256)) * 40)
    (folder / "cut.out").write_text(FREYA[:len(FREYA) // 3])
    result = CliRunner().invoke(main, ["convert", str(folder), "--to", "py", "-o", str(tmp_path / "out")])
    assert result.exit_code == 1
    for name in ("empty.out", "binary.out", "cut.out"):
        assert f"error: {folder / name}" in result.output
    assert "converted 1 of 4 output(s)" in result.output
    assert [p.name for p in (tmp_path / "out").iterdir()] == ["good"]


DAMAGES = {   # one input of each class of the issue, made from freya.out
    "dropped_row.out": _without(STATIC_LAST),
    "blank_label.out": _replaced(CN_FIRST, LINES[CN_FIRST].replace("  -0.2", "   NDM", 1)),
    "scale.out": FREYA.replace("SCALE FACTOR IS 1.0000", "SCALE FACTOR IS+", 1),
    "cut.out": CUT,
    "twice.out": None,   # a page again with other numbers: made below
    "empty.out": "",
}


@pytest.mark.skipif(not (SAMPLES.parent.parent / "shared" / "corpus").is_dir(),
                    reason="the corpus (../shared/corpus) is not beside this clone: shared data, not shipped")
def test_a_batch_over_the_corpus_and_every_damage_lists_each_failure_and_writes_the_rest_whole(tmp_path):
    import shutil

    from click.testing import CliRunner

    from datcomkit.cli import main

    corpus = SAMPLES.parent.parent / "shared" / "corpus"
    folder = tmp_path / "batch"
    shutil.copytree(corpus, folder / "corpus", ignore=shutil.ignore_patterns("*.dcm", "*.txt", "*.csv", "*.lfi"))
    damaged = folder / "damaged"
    damaged.mkdir()
    start = next(i for i, line in enumerate(LINES) if "AUTOMATED STABILITY" in line and i > STATIC_HEADER - 20)
    end = next(i for i in range(STATIC_HEADER, len(LINES)) if "AUTOMATED STABILITY" in LINES[i])
    again = [line.replace("   -0.021 ", "    0.931 ", 1) for line in LINES[start:end]]
    for name, text in DAMAGES.items():
        (damaged / name).write_text(text if text is not None else "\n".join(LINES[:end] + again + LINES[end:]))
    result = CliRunner().invoke(main, ["convert", str(folder), "--to", "py,c", "-o", str(tmp_path / "out"),
                                       "--jobs", "2"])
    assert result.exit_code == 1
    errors = [line for line in result.output.splitlines() if line.startswith("error: ")]
    for name in DAMAGES:
        assert any(str(damaged / name) in line for line in errors), name
    assert not any("internal error" in line for line in errors), errors
    outputs = sorted(folder.rglob("*.out"))
    failed = {Path(line[len("error: "):].split(":", 1)[0]) for line in errors}
    good = [path for path in outputs if path not in failed]
    assert len(good) >= 85   # 89 of the 108: the rest print no static table, or DATCOM did not finish them
    for path in good:   # every good input's two targets, whole
        made = tmp_path / "out" / path.relative_to(folder).with_suffix("")
        assert sorted(p.name for p in made.iterdir()) == ["c", "python"], path
        assert len(list((made / "c").iterdir())) == 2 and len(list((made / "python").iterdir())) == 1
