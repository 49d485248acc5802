"""Running DATCOM (issue 17, part 1): the real program on the corpus's cards, and fakes of the other builds.

The real DATCOM is built once per test run (the ``datcom_executable`` fixture of conftest.py); the
tests that need it skip where ../shared or gfortran is missing.  The fakes are small shell scripts
that behave as the other builds do (the PDAS build reads the card's name on standard input and
writes for006.dat; DATCOM+ writes CARD.out) or as a failing one does (a crash, a hang, an output cut
short); they run everywhere.
"""

from __future__ import annotations

import os
import pickle
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

import datcomkit
from datcomkit.cli import main
from datcomkit.errors import RunError, Severity
from datcomkit.runner import (CARD_STEM, DEFAULT_TIMEOUT, Executable, RunResult, card_file_name, classified, execute,
                              find_executable, run_text, run_unread)
from tests.conftest import CORPUS, SAMPLES

FREYA = SAMPLES / "freya.out"  # what the real DATCOM prints for samples/freya.dcm, byte for byte


def build_a_cases() -> list[Path]:
    """The corpus folders whose output Build A (the public source, as build.sh builds it) made."""
    if not CORPUS.is_dir():
        return []
    return sorted(folder for folder in CORPUS.iterdir()
                  if (folder / "SOURCE.txt").is_file() and "made by Build A" in (folder / "SOURCE.txt").read_text())


# Cards whose printed output, read, equals that of the same card read and written again by write_card.
# Not all do: DATCOM's own number reading rounds some texts of one value differently ("0.70" and "0.7"
# differ in the last printed digit of a few coefficients), so a card whose numbers the writer spells
# otherwise gives tables equal to a digit (own_transport_ft, ex1, ex5, sprob, OpenPost_rocket, ...).  The
# last three end in SAVE without a NEXT CASE, which the writer keeps (with one DATCOM runs a case more).
ROUND_TRIP = ["ASW-20", "B-737", "Citation", "Navion", "SysID_wingbody_aileron", "ex2", "ex3", "ex6", "freya",
              "own_fighter_supersonic_ft", "own_wing_alone_m", "ux6", "myself_Glider_qiao1", "myself_Citation_myself",
              "myself_Thin_supersonic"]


def fake(folder: Path, name: str, body: str) -> Path:
    """An executable shell script ``folder/name`` running ``body``."""
    path = folder / name
    path.write_text("#!/bin/sh\n" + body)
    path.chmod(0o755)
    return path


def tables(output) -> list:
    """Every page of every case, without line numbers and file names: what a card's echo does not change."""
    def strip(value):
        if isinstance(value, dict):
            return {key: strip(item) for key, item in value.items() if key not in ("line", "file", "source")}
        if isinstance(value, (list, tuple)):
            return [strip(item) for item in value]
        return value

    return strip([[page.model_dump() for page in case.pages] for case in output.cases])


def cli(*args: str):
    return CliRunner().invoke(main, list(args))


# ---- the real DATCOM -----------------------------------------------------------------------------


def test_the_corpus_has_enough_build_a_cards():
    if not CORPUS.is_dir():
        pytest.skip(f"the DATCOM corpus ({CORPUS}) is not beside this clone")
    assert len(build_a_cases()) >= 10


@pytest.mark.parametrize("folder", build_a_cases(), ids=lambda folder: folder.name)
def test_a_corpus_card_runs_to_its_output_byte_for_byte(folder, datcom_executable):
    card, printed = folder / f"{folder.name}.dcm", folder / f"{folder.name}.out"
    result = run_text(card.read_bytes().decode("latin-1"), find_executable(datcom_executable), name=folder.name)
    assert result.output_text is not None and result.output_text.encode("latin-1") == printed.read_bytes()
    assert result.returncode == 0 and result.style == "argument" and 0 < result.seconds < DEFAULT_TIMEOUT
    expected = datcomkit.read_out(printed)
    errors = [d for d in expected.diagnostics if d.severity is Severity.ERROR]
    status = "unfinished" if not expected.finished else "rejected" if errors else "ok"
    assert result.status == status, result.message
    if status == "unfinished":  # do328jet_for005: DATCOM stops at a namelist error and says why
        with pytest.raises(RunError, match="did not finish its output.*NAMELIST") as raised:
            datcomkit.run(card, datcom=datcom_executable)
        assert raised.value.file == str(card)
        return
    output = datcomkit.run(card, datcom=datcom_executable)  # read equal to reading the corpus's file
    assert output.source == f"<DATCOM output of {card}>"
    assert output == datcomkit.reads_out(printed.read_bytes().decode("latin-1"), source=output.source)
    if status == "rejected":  # the output is returned: its error diagnostics say why
        assert any(d.severity is Severity.ERROR for d in output.diagnostics)


def test_the_command_line_runs_corpus_cards_byte_for_byte(tmp_path, datcom_executable):
    def ran_clean(folder: Path) -> bool:
        output = datcomkit.read_out(folder / f"{folder.name}.out")
        return output.finished and not any(d.severity is Severity.ERROR for d in output.diagnostics)

    cases = [folder for folder in build_a_cases() if ran_clean(folder)]
    assert len(cases) >= 10
    cards = [str(folder / f"{folder.name}.dcm") for folder in cases]
    result = cli("run", *cards, "--datcom", str(datcom_executable), "-o", str(tmp_path / "out"))
    assert result.exit_code == 0, result.output
    for folder in cases:
        written = tmp_path / "out" / f"{folder.name}.out"
        assert written.read_bytes() == (folder / f"{folder.name}.out").read_bytes(), folder.name
        assert f"wrote {written} (DATCOM ran " in result.output
    assert f"ran {len(cases)} of {len(cases)} card(s)" in result.stderr


@pytest.mark.parametrize("name", ROUND_TRIP)
def test_a_card_written_by_write_card_gives_equal_tables(name, datcom_executable):
    folder = CORPUS / name if (CORPUS / name).is_dir() else None
    if folder is None and name not in ("freya", "ux6"):
        pytest.skip(f"the DATCOM corpus ({CORPUS}) is not beside this clone")
    card_path, printed = ((folder / f"{name}.dcm", folder / f"{name}.out") if folder is not None
                          else (SAMPLES / f"{name}.dcm", SAMPLES / f"{name}.out"))
    card = datcomkit.read_card(card_path)
    output = datcomkit.run(card, datcom=datcom_executable)
    assert output.source == "<DATCOM output of <Card>>"
    assert tables(output) == tables(datcomkit.read_out(printed))
    assert datcomkit.run(datcomkit.write_card(card), datcom=datcom_executable).source == \
        "<DATCOM output of <card text>>"


def test_a_rejected_card_returns_its_output_and_a_card_with_no_case_is_an_error(datcom_executable):
    output = datcomkit.run(" $FLTCON NMACH=1.0, MACH(1)=0.3$\nFOOBAR\n", datcom=datcom_executable)
    assert output.finished
    assert [d.message for d in output.diagnostics if d.severity is Severity.ERROR] == \
        ["DATCOM: FOOBAR ** ILLEGAL CONTROL CARD", "DATCOM: ERROR(S),THIS CASE NOT RUN"]
    result = run_text(" $FLTCON NMACH=1.0, MACH(1)=0.3$\nFOOBAR\n", find_executable(datcom_executable))
    assert result.status == "rejected" and "FOOBAR ** ILLEGAL CONTROL CARD" in result.message
    assert run_text("", find_executable(datcom_executable)).status == "rejected"
    unread = run_unread(" $FLTCON NMACH=1.0, MACH(1)=0.3$\nFOOBAR\n", find_executable(datcom_executable))
    assert unread.status == "ok" and unread.message == ""  # a clean exit: its output decides, once read
    read, output = classified(unread, "<run>")
    assert (read.status, read.message, read.output_text) == (result.status, result.message, unread.output_text)
    assert output is not None and output.diagnostics[0].file == "<run>"
    crashed = RunResult("crashed", unread.output_text, "exit status 3", 3, 0.1, "argument")
    assert classified(crashed) == (crashed, None)  # a crash's output is not read: the crash is the status
    with pytest.raises(RunError, match=r"^<card text>: DATCOM rejected the card: it ran no case"):
        datcomkit.run("\n", datcom=datcom_executable)


def test_the_command_line_writes_a_rejected_card_prints_why_and_exits_1(tmp_path, datcom_executable):
    card = tmp_path / "bad.dcm"
    card.write_text(" $FLTCON NMACH=1.0, MACH(1)=0.3$\nFOOBAR\n")
    result = cli("run", str(card), "--datcom", str(datcom_executable), "-o", str(tmp_path / "out"))
    assert result.exit_code == 1
    written = tmp_path / "out" / "bad.out"
    assert written.is_file() and f"{written}:" in result.stdout and "ILLEGAL CONTROL CARD" in result.stdout
    assert result.stderr == (f"error: {card}: DATCOM rejected the card: output line 40: FOOBAR ** ILLEGAL CONTROL "
                             "CARD; output line 47: ERROR(S),THIS CASE NOT RUN\n")


def test_the_command_line_converts_the_output_it_ran(tmp_path, datcom_executable):
    result = cli("run", str(SAMPLES / "freya.dcm"), "--datcom", str(datcom_executable), "-o", str(tmp_path),
                 "--to", "py", "-a", str(SAMPLES / "freya.toml"))
    assert result.exit_code == 0, result.output
    assert (tmp_path / "freya.out").read_bytes() == FREYA.read_bytes()
    assert "aileron from case 2" in result.output
    assert f"wrote {tmp_path / 'freya' / 'python'}/ (1 files)" in result.output
    assert (tmp_path / "freya" / "python" / "freya_aero.py").is_file()


# ---- the calling styles, detected or chosen --------------------------------------------------------


def test_a_pdas_style_build_gets_the_card_name_on_standard_input(tmp_path):
    seen = tmp_path / "seen.dcm"
    exe = fake(tmp_path, "pdas", f'read name\ncp "$name" "{seen}" && cp "{FREYA}" for006.dat\n')
    card = SAMPLES / "freya.dcm"
    for style in (None, "stdin"):
        output = datcomkit.run(card, datcom=exe, style=style)
        assert seen.read_bytes() == card.read_bytes()  # the card file, unchanged, under the name given
        assert output == datcomkit.reads_out(FREYA.read_text(encoding="latin-1"), source=output.source)
        result = run_text(card.read_text(), find_executable(exe, style))
        assert result.status == "ok" and result.style == "stdin"
    detected = find_executable(fake(tmp_path, "pdas_b", f'read name\ncp "{FREYA}" datcom.out\n'))
    assert run_text(card.read_text(), detected).style == "stdin"  # Build B's datcom.out


def test_the_stdin_style_passes_no_argument_and_the_others_pass_the_card_name(tmp_path):
    exe = fake(tmp_path, "args", f'[ $# -eq 0 ] || exit 7\ncp "{FREYA}" for006.dat\n')
    assert run_text("x\n", find_executable(exe, "stdin")).status == "ok"
    result = run_text("x\n", find_executable(exe))
    assert result.status == "crashed" and result.returncode == 7


def test_a_datcomplus_style_build_is_detected_by_the_output_it_names_after_the_card(tmp_path):
    exe = fake(tmp_path, "datcomplus", f'[ -f "$1" ] && cp "{FREYA}" "${{1%.dcm}}.out"\n')
    result = run_text(FREYA.read_text(), find_executable(exe), name="freya")
    assert result.status == "ok" and result.style == "datcomplus"
    assert datcomkit.run(SAMPLES / "freya.dcm", datcom=exe, style="datcomplus").cases
    with pytest.raises(RunError, match=r"freya\.dcm: DATCOM crashed: it exited 0 but wrote no printed output "
                                       r"\(looked for output\.dat\)"):
        datcomkit.run(SAMPLES / "freya.dcm", datcom=exe, style="argument")


def test_the_card_file_name_is_short_and_plain():
    assert card_file_name("freya") == "freya.dcm"
    assert card_file_name("a b/c$(rm)") == "a_b_c_rm.dcm"
    assert len(card_file_name("x" * 100)) == CARD_STEM + 4 == 32
    assert card_file_name("datcom") == "card.dcm" and card_file_name("...") == "card.dcm"


# ---- failures: each a RunError naming the card, and one line at the command line ------------------


FAILURES = {  # fake body, the status, the words of the error
    "crash": ("exit 139\n", "crashed", r"DATCOM crashed: exit status 139 \(128 \+ 11: SIGSEGV"),
    "signal": ("echo 'Segmentation fault here' >&2\nkill -SEGV $$\n", "crashed",
               r"DATCOM crashed: killed by signal SIGSEGV; it said: Segmentation fault here"),
    "no output": ("exit 0\n", "crashed", r"DATCOM crashed: it exited 0 but wrote no printed output \(looked for "
                                         r"output\.dat, for006\.dat, datcom\.out, \w+\.out\)"),
    "unfinished": (f'head -n 100 "{FREYA}" > output.dat\n', "unfinished",
                   r"DATCOM did not finish its output: no '1 END OF JOB\.'"),
    "hang": ("sleep 30\n", "timed_out", r"DATCOM timed out: still running after 0\.5 s"),
}


@pytest.mark.parametrize("kind", sorted(FAILURES))
def test_a_failed_run_is_a_run_error_naming_the_card(kind, tmp_path):
    body, status, words = FAILURES[kind]
    exe = fake(tmp_path, "datcom", body)
    card = SAMPLES / "freya.dcm"
    result = run_text(card.read_text(), find_executable(exe), timeout=0.5, name="freya")
    assert result.status == status
    assert pickle.loads(pickle.dumps(result)) == result  # it crosses process pools
    with pytest.raises(RunError, match=words) as raised:
        datcomkit.run(card, datcom=exe, timeout=0.5)
    assert raised.value.file == str(card) and str(raised.value).startswith(f"{card}: DATCOM ")
    with pytest.raises(RunError, match=r"^<Card>: " + words):
        datcomkit.run(datcomkit.read_card(card), datcom=str(exe), timeout=0.5)
    shown = cli("run", str(card), "--datcom", str(exe), "--timeout", "0.5", "-o", str(tmp_path / "out"))
    assert shown.exit_code == 1 and shown.stdout == ""
    assert shown.stderr.count("\n") == 1 and shown.stderr.startswith(f"error: {card}: DATCOM ")
    assert "Traceback" not in shown.output and not (tmp_path / "out" / "freya.out").exists()


@pytest.mark.parametrize("wait", ["pidfd", "timer"])
def test_a_timeout_kills_the_whole_process_group(wait, tmp_path, monkeypatch):
    """On Linux the run's pidfd is waited on; elsewhere (no os.pidfd_open) a timer thread kills the group."""
    if wait == "timer":
        monkeypatch.delattr(os, "pidfd_open", raising=False)
    elif not hasattr(os, "pidfd_open"):
        pytest.skip("os.pidfd_open is Linux's (Python 3.9+)")
    pid_file = tmp_path / "child.pid"
    exe = fake(tmp_path, "datcom", f'sleep 60 &\necho $! > "{pid_file}"\nwait\n')
    started = time.perf_counter()
    result = run_text("x\n", find_executable(exe), timeout=0.5)
    assert result.status == "timed_out" and result.returncode is None and time.perf_counter() - started < 10
    child = int(pid_file.read_text())
    for _ in range(100):  # killed: gone, or a zombie until its new parent reaps it
        stat = Path(f"/proc/{child}/stat")
        if not stat.exists() or stat.read_text().split(")")[-1].split()[0] == "Z":
            break
        time.sleep(0.05)
    else:
        pytest.fail(f"the child {child} of the timed-out run is still running")


def test_a_run_waited_for_by_the_timer_ends_as_by_the_pidfd(tmp_path, monkeypatch):
    exe = fake(tmp_path, "datcom", f'cp "{FREYA}" output.dat\n')
    by_pidfd = run_text("x\n", find_executable(exe))
    monkeypatch.delattr(os, "pidfd_open", raising=False)
    by_timer = run_text("x\n", find_executable(exe))
    assert by_timer.status == by_pidfd.status == "ok" and by_timer.returncode == 0
    assert by_timer.output_text == by_pidfd.output_text


def test_each_run_has_a_fresh_folder_removed_afterwards(tmp_path):
    log = tmp_path / "folders"
    exe = fake(tmp_path, "datcom", f'pwd >> "{log}"\nls >> "{log}"\ncp "{FREYA}" output.dat\n')
    run_text("x\n", find_executable(exe))
    run_text("x\n", find_executable(exe))
    first, listing1, second, listing2 = log.read_text().split()
    assert first != second and listing1 == listing2 == "card.dcm"  # the card alone, under a short name
    assert not os.path.exists(first) and not os.path.exists(second)


# ---- finding the executable ------------------------------------------------------------------------


def test_the_executable_is_the_one_given_else_the_environment_else_the_path(tmp_path, monkeypatch):
    given, named, on_path = (fake(tmp_path, name, "exit 0\n") for name in ("given", "named", "datcom"))
    monkeypatch.setenv("DATCOMKIT_DATCOM", str(named))
    monkeypatch.setenv("PATH", str(tmp_path))
    assert find_executable(given).path == given
    assert find_executable().path == named
    monkeypatch.delenv("DATCOMKIT_DATCOM")
    found = find_executable(style="stdin")
    assert found == Executable(path=on_path, style="stdin", digest=found.digest) and len(found.digest) == 64
    on_path.write_text("#!/bin/sh\nexit 1\n")
    assert find_executable().digest != found.digest  # a changed program is another one, for caches


def test_no_executable_anywhere_names_the_three_places(tmp_path, monkeypatch):
    monkeypatch.delenv("DATCOMKIT_DATCOM", raising=False)
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(RunError) as raised:
        datcomkit.run(SAMPLES / "freya.dcm")
    message = str(raised.value)
    assert "--datcom EXE" in message and "$DATCOMKIT_DATCOM is not set" in message and "`datcom` on the PATH" in message
    shown = cli("run", str(SAMPLES / "freya.dcm"))
    assert shown.exit_code == 1 and shown.stderr == f"error: {message}\n"


def test_an_executable_that_is_not_one_is_refused(tmp_path, monkeypatch):
    with pytest.raises(RunError, match=r"missing: no such file \(given as the DATCOM executable"):
        find_executable(tmp_path / "missing")
    with pytest.raises(RunError, match="not a regular file"):
        find_executable(tmp_path)
    plain = tmp_path / "plain"
    plain.write_text("exit 0\n")
    with pytest.raises(RunError, match="not executable"):
        find_executable(plain)
    monkeypatch.setenv("DATCOMKIT_DATCOM", str(tmp_path / "gone"))
    with pytest.raises(RunError, match=r"gone: no such file \(named by \$DATCOMKIT_DATCOM"):
        find_executable()
    with pytest.raises(RunError, match="calling style 'pdas': choose argument, stdin, datcomplus"):
        find_executable(fake(tmp_path, "datcom", "exit 0\n"), "pdas")


def test_an_executable_that_vanished_is_our_error_not_a_status(tmp_path):
    exe = find_executable(fake(tmp_path, "datcom", "exit 0\n"))
    exe.path.unlink()
    with pytest.raises(RunError, match=r"datcom: cannot be run: No such file"):
        run_text("x\n", exe)


def test_card_text_datcom_cannot_read_is_an_error_at_its_place(tmp_path):
    exe = find_executable(fake(tmp_path, "datcom", "exit 0\n"))
    with pytest.raises(RunError, match=r"^<card text>:2:9: '→' is not a character DATCOM reads"):
        run_text(" $FLTCON\n MACH(1)→0.3$\n", exe)


# ---- the command line's own checks ------------------------------------------------------------------


def test_the_command_line_refuses_an_output_and_a_repeated_name(tmp_path):
    exe = fake(tmp_path, "datcom", f'cp "{FREYA}" output.dat\n')
    shown = cli("run", str(FREYA), "--datcom", str(exe), "-o", str(tmp_path))
    assert shown.exit_code == 1 and shown.stderr == f"error: {FREYA}: a DATCOM printed output, not an input card: " \
                                                     "run takes the cards DATCOM reads\n"
    (tmp_path / "a").mkdir()
    (tmp_path / "a" / "freya.dcm").write_bytes((SAMPLES / "freya.dcm").read_bytes())
    twice = cli("run", str(SAMPLES / "freya.dcm"), str(tmp_path / "a" / "freya.dcm"), "--datcom", str(exe))
    assert twice.exit_code == 2 and "two cards would write freya.out" in twice.output
    assert cli("run", str(SAMPLES / "freya.dcm"), "-a", str(SAMPLES / "freya.toml")).exit_code == 2
    assert cli("run", str(SAMPLES / "freya.dcm"), "--style", "pdas").exit_code == 2


def test_the_command_line_goes_on_after_a_failed_card(tmp_path):
    exe = fake(tmp_path, "datcom", f'[ "$1" = ux6.dcm ] && exit 1\ncp "{FREYA}" output.dat\n')
    shown = cli("run", str(SAMPLES / "ux6.dcm"), str(SAMPLES / "freya.dcm"), "--datcom", str(exe), "-o",
                str(tmp_path / "out"))
    assert shown.exit_code == 1 and (tmp_path / "out" / "freya.out").read_bytes() == FREYA.read_bytes()
    assert f"error: {SAMPLES / 'ux6.dcm'}: DATCOM crashed: exit status 1" in shown.stderr
    assert "ran 1 of 2 card(s)" in shown.stderr


def test_the_help_states_the_default_timeout():
    assert DEFAULT_TIMEOUT == 60
    assert "[default: 60, 500 times the slowest card of the corpus]" in " ".join(cli("run", "--help").output.split())


def test_execute_names_the_output_as_asked(tmp_path):
    exe = find_executable(fake(tmp_path, "datcom", f'cp "{FREYA}" output.dat\n'))
    ran = execute(SAMPLES / "freya.dcm", exe, source="runs/freya.out")
    assert ran.card == str(SAMPLES / "freya.dcm") and ran.checked().source == "runs/freya.out"


def test_a_value_of_many_digits_is_written_so_that_datcom_reads_it(datcom_executable):
    """DATCOM misreads a mantissa of more than ~10 digits without a word (XCG=0.164999999999 ran with the
    moment reference at 0.002): the writer rounds such a value to the 9 digits its REAL holds."""
    card = datcomkit.read_card(SAMPLES / "freya.dcm")
    first = card.cases[0]
    synths = next(group for group in first.namelists if group.name == "SYNTHS")
    xcg = 0.175 - 0.01  # 0.16499999999999998: arithmetic, not a typed number
    assert repr(xcg) == "0.16499999999999998"
    namelists = tuple(synths.model_copy(update={"XCG": xcg}) if group is synths else group
                      for group in first.namelists)
    card = card.model_copy(update={"cases": (first.model_copy(update={"namelists": namelists}), *card.cases[1:])})
    text = datcomkit.write_card(card)
    assert "XCG=0.165" in text
    output = datcomkit.run(text, datcom=datcom_executable)
    assert {page.condition.xmrc for page, _ in output.cases[0].tables("static")} == {0.165}
